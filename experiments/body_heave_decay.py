"""Full check: heave free decay of a 2D box released 20 % too deep, against linear theory.

Box 0.32 m x 0.2 m, draft 0.1 m, G at mid-height, heave free (pitch held), periodic tank 3.0 m
long (radiated waves return after about 3 s) and 0.4 m deep, dx = 0.02 m.  Linear estimate: the
natural frequency of ω² (m + A33(ω)) = C33 with the added mass A33 and damping B33 of the same
section in the same depth from the 2D Rankine-panel solver fsiwave.theory.bem2d (checked there
against published rectangle data), and the damped free-decay period from the complex root of
-ω²(m + A33) - iωB33 + C33 = 0.  Target: SPH period within 5 % of the linear estimate, amplitude
decaying.  Writes experiments/results/body_heave_decay*.json.
Usage: python experiments/body_heave_decay.py [--dx DX] [--h-factor H] [--slip free-slip]
[t_end [alpha [tank_length]]]
"""

import json
import math
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from body_tank import G, RHO0, box_polygon, run, still_tank  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_heave_decay.json"
BEAM, HEIGHT, DRAFT, DEPTH = 0.32, 0.2, 0.1, 0.4


def linear_estimate():
    """Undamped natural period, damped decay period and damping ratio from bem2d added mass and damping."""
    from fsiwave.theory.bem2d import rectangle, section_rao

    poly = rectangle(BEAM, DRAFT)
    mass = RHO0 * BEAM * DRAFT
    stiffness = RHO0 * G * BEAM
    inertia = mass * (BEAM ** 2 + HEIGHT ** 2) / 12

    def coefficients(omega):
        r = section_rao(poly, omega, DEPTH, mass, (0.0, 0.0), inertia)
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


def linear_time_domain(offset, t_end, dt=1e-3, omegas=None):
    """Linear potential-flow free decay from the Cummins equation with bem2d coefficients.

    (m + A∞) ẍ + ∫ K(t - τ) ẋ(τ) dτ + C x = 0, K(t) = (2/π) ∫ B33(ω) cos(ωt) dω, x(0) = ``offset``
    (m), released from rest; A∞ is A33 at the highest frequency of the grid.  Returns (t, x).
    """
    from fsiwave.theory.bem2d import rectangle, section_rao

    poly = rectangle(BEAM, DRAFT)
    mass = RHO0 * BEAM * DRAFT
    stiffness = RHO0 * G * BEAM
    inertia = mass * (BEAM ** 2 + HEIGHT ** 2) / 12
    omegas = np.concatenate([np.linspace(0.3, 12.0, 40), np.linspace(12.5, 30.0, 15)]) if omegas is None else omegas
    r = section_rao(poly, omegas, DEPTH, mass, (0.0, 0.0), inertia)
    a33 = r.added_mass[:, 1, 1]
    b33 = r.damping[:, 1, 1]
    a_inf = float(a33[-1])
    times = np.arange(0.0, t_end + dt, dt)
    kernel = (2 / np.pi) * np.trapezoid(b33[None, :] * np.cos(np.outer(times, omegas)), omegas, axis=1)
    x = np.zeros_like(times)
    v = np.zeros_like(times)
    x[0] = offset
    total = mass + a_inf
    for n in range(len(times) - 1):
        memory = np.trapezoid(kernel[:n + 1][::-1] * v[:n + 1], dx=dt) if n else 0.0
        acc = (-stiffness * x[n] - memory) / total
        v[n + 1] = v[n] + dt * acc
        x[n + 1] = x[n] + dt * v[n + 1]
    return times, x, a_inf / mass


def measured_period(t, y):
    """Mean period (s) from successive zero crossings (both directions) of y(t), and the crossing times."""
    s = np.sign(y)
    idx = np.flatnonzero(s[:-1] * s[1:] < 0)
    times = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    return 2.0 * np.mean(np.diff(times)), times


def main(t_end=2.5, alpha=0.02, length=3.0, dx=0.02, h_factor=None, suffix="", slip="no-slip"):
    ref = linear_estimate()
    offset = -0.2 * DRAFT
    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=dx, length=length, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, HEIGHT / 2), dofs=("heave",), heave_offset=offset,
                                         alpha=alpha, h_factor=h_factor, slip=slip)
    start = time.time()
    t, motion, force, solver = run(particles, params, body, t_end, every=5)
    wall = time.time() - start
    y = motion[:, 1] - body.hydrostatics.cog_position[1]
    period, crossings = measured_period(t, y)
    first_periods = crossings[:5]
    period_early = 2.0 * np.mean(np.diff(first_periods)) if len(first_periods) >= 3 else float("nan")
    peaks = [float(np.max(np.abs(y[(t >= a) & (t < b)]))) for a, b in zip(crossings[:-1], crossings[1:])]
    t_lin, x_lin, a_inf_ratio = linear_time_domain(offset, t_end)
    lin_period, lin_crossings = measured_period(t_lin, x_lin)
    lin_peaks = [float(np.max(np.abs(x_lin[(t_lin >= a) & (t_lin < b)])))
                 for a, b in zip(lin_crossings[:-1], lin_crossings[1:])]
    ref["cummins_crossings"] = lin_crossings.tolist()
    ref["cummins_half_cycle_peaks"] = lin_peaks
    ref["added_mass_inf_ratio"] = a_inf_ratio
    result = {"reference": ref, "t_end": t_end, "alpha": alpha, "dx": dx, "h_factor": params.h_factor, "slip": slip, "tank_length": length, "particles": int(particles.n),
              "steps": int(solver.n_steps), "wall_seconds": wall, "initial_offset": offset,
              "period_sph_all_crossings": float(period), "period_sph_first_two": float(period_early),
              "crossings": crossings.tolist(), "half_cycle_peaks": peaks,
              "error_vs_damped": float(period_early / ref["period_d"] - 1),
              "error_vs_undamped": float(period_early / ref["period_n"] - 1),
              "heave_series": [[float(a), float(b)] for a, b in zip(t[::4], y[::4])]}
    OUT.parent.mkdir(exist_ok=True)
    out = OUT if alpha == 0.02 and length == 3.0 else OUT.with_name(f"body_heave_decay_a{alpha:g}_L{length:g}.json")
    if suffix:
        out = out.with_name(out.stem + suffix + ".json")
    out.write_text(json.dumps(result, indent=1))
    print(f"linear: T_n = {ref['period_n']:.4f} s (A33/m = {ref['added_mass_ratio_n']:.3f}), damped T_d = "
          f"{ref['period_d']:.4f} s (zeta = {ref['zeta']:.3f})")
    print(f"SPH: period (first two cycles) {period_early:.4f} s -> {100 * result['error_vs_damped']:+.2f} % vs T_d, "
          f"{100 * result['error_vs_undamped']:+.2f} % vs T_n; half-cycle peaks {np.round(peaks, 5).tolist()}")
    print(f"linear time domain (Cummins): zero crossings {np.round(lin_crossings[:4], 3).tolist()} s, half-cycle peaks "
          f"{np.round(lin_peaks[:3], 5).tolist()} m; SPH crossings {np.round(crossings[:4], 3).tolist()} s")
    print(f"{particles.n} particles, {solver.n_steps} steps, {wall:.0f} s")
    return result


if __name__ == "__main__":
    from body_tank import options, slip_option

    (dx, h_factor, suffix), args = options(sys.argv[1:])
    slip, slip_suffix, args = slip_option(args)
    main(*(float(a) for a in args[:3]), dx=dx, h_factor=h_factor, suffix=suffix + slip_suffix, slip=slip)
