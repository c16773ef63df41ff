"""Linear heave free decay of a 2D rectangular section, from the 2D potential-flow solver's coefficients.

The natural frequency solves ω² (m + A33(ω)) = C33 with the added mass A33 and damping B33 of the
section in the same depth from :mod:`fsiwave.theory.bem2d`; the damped decay period is that of the complex
root of -ω²(m + A33) - iωB33 + C33 = 0 with the coefficients at the damped frequency. The section floats
freely (mass ρ B T per metre).
"""

from __future__ import annotations

import math

from fsiwave.constants import GRAVITY, WATER_DENSITY

__all__ = ["heave_decay_estimate"]


def heave_decay_estimate(beam: float, draft: float, height: float, depth: float) -> dict:
    """Undamped natural period, damped decay period and damping ratio of a ``beam`` x ``height`` box floating
    at ``draft`` in water ``depth`` deep (m), heave only. Returns omega_n (rad/s), period_n (s),
    added_mass_ratio_n (A33/m at ω_n), damping_n (B33 at ω_n, kg/(m s)), omega_d, period_d, zeta and
    added_mass_ratio_d (at ω_d)."""
    from fsiwave.theory.bem2d import rectangle, section_rao

    poly = rectangle(beam, draft)
    mass = WATER_DENSITY * beam * draft
    stiffness = WATER_DENSITY * GRAVITY * beam
    inertia = mass * (beam ** 2 + height ** 2) / 12

    def coefficients(omega):
        r = section_rao(poly, omega, depth, mass, (0.0, 0.0), inertia)
        return float(r.added_mass[1, 1]), float(r.damping[1, 1])

    omega = math.sqrt(stiffness / (2 * mass))
    for _ in range(30):
        a33, b33 = coefficients(omega)
        new = math.sqrt(stiffness / (mass + a33))
        if abs(new - omega) < 1e-10 * omega:
            break
        omega = new
    omega_n, a_n, b_n = omega, a33, b33
    # damped root: s = -ζω_n ± iω_d of (m + A) s² + B s + C = 0, coefficients at ω_d
    omega_d = omega_n
    for _ in range(30):
        a33, b33 = coefficients(omega_d)
        total = mass + a33
        zeta = b33 / (2 * math.sqrt(stiffness * total))
        new = math.sqrt(stiffness / total) * math.sqrt(1 - zeta ** 2)
        if abs(new - omega_d) < 1e-10 * omega_d:
            break
        omega_d = new
    return {"omega_n": omega_n, "period_n": 2 * math.pi / omega_n, "added_mass_ratio_n": a_n / mass,
            "damping_n": b_n, "omega_d": omega_d, "period_d": 2 * math.pi / omega_d, "zeta": zeta,
            "added_mass_ratio_d": a33 / mass}
