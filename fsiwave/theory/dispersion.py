"""Linear dispersion of surface gravity waves in water of finite depth: omega^2 = g k tanh(k h).

Conventions: SI units, angular frequency ``omega`` in rad/s, wavenumber ``k`` in rad/m, depth ``h`` in m
(``h = numpy.inf`` is deep water, omega^2 = g k). All functions are vectorised over numpy broadcasting.
"""

from __future__ import annotations

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.theory._validation import broadcast, real_array, scalar_or_array


# Newton from the Fenton-McKee guess (max error ~1.5 %) reaches round-off in 3-4 steps.
_MAX_NEWTON_STEPS = 12


def _check_g(g) -> np.ndarray:
    return real_array("g", g, positive=True)


def dispersion_omega(k, h, g=GRAVITY):
    """Angular frequency omega (rad/s) of a linear gravity wave of wavenumber ``k`` (rad/m, > 0) in depth ``h``
    (m, > 0; ``inf`` for deep water): omega = sqrt(g k tanh(k h)). Broadcasts over array inputs."""
    k = real_array("k", k, positive=True)
    h = real_array("h", h, positive=True, allow_inf=True)
    g = _check_g(g)
    k, h = broadcast(k=k, h=h)
    return scalar_or_array(np.sqrt(g * k * np.tanh(k * h)))


def dispersion_k(omega, h, g=GRAVITY):
    """Wavenumber k (rad/m) solving omega^2 = g k tanh(k h) for angular frequency ``omega`` (rad/s, > 0) and
    depth ``h`` (m, > 0; ``inf`` for deep water). Vectorised Newton iteration on x tanh x = omega^2 h / g
    (x = k h) from the Fenton & McKee (1990) explicit guess; the relative residual is at round-off level
    (< 1e-13) from h/lambda = 1e-4 to beyond deep water."""
    omega = real_array("omega", omega, positive=True)
    h = real_array("h", h, positive=True, allow_inf=True)
    g = _check_g(g)
    omega, h = broadcast(omega=omega, h=h)
    k_deep = omega**2 / g
    deep = np.isinf(h) | (k_deep * h > 40.0)  # tanh(40) == 1 to double precision
    h_finite = np.where(deep, 1.0, h)
    y = k_deep * h_finite
    x = y / np.tanh(y**0.75) ** (2.0 / 3.0)
    for _ in range(_MAX_NEWTON_STEPS):
        t = np.tanh(x)
        e2 = np.exp(-2.0 * x)
        sech2 = 4.0 * e2 / (1.0 + e2) ** 2  # 1 - tanh^2 without cancellation at large x
        step = (x * t - y) / (t + x * sech2)
        x = x - step
        # Newton converges quadratically: once the step is below 1e-9 x the iterate is at round-off.
        if np.all(np.abs(step) <= 1e-9 * x):
            break
    k = np.where(deep, k_deep, x / h_finite)
    return scalar_or_array(k)


def wavelength_from_period(period, h, g=GRAVITY):
    """Wavelength (m) of the linear wave of period ``period`` (s) in depth ``h`` (m)."""
    period = real_array("period", period, positive=True)
    return scalar_or_array(2.0 * np.pi / np.asarray(dispersion_k(2.0 * np.pi / period, h, g)))


def phase_speed(k, h, g=GRAVITY):
    """Phase speed omega/k (m/s) of a linear wave of wavenumber ``k`` (rad/m) in depth ``h`` (m)."""
    return scalar_or_array(np.asarray(dispersion_omega(k, h, g)) / np.asarray(k, dtype=float))


def group_speed(k, h, g=GRAVITY):
    """Group speed d(omega)/dk (m/s) = c/2 (1 + 2kh / sinh 2kh) of a linear wave of wavenumber ``k`` (rad/m)
    in depth ``h`` (m; ``inf`` gives c/2)."""
    c = np.asarray(phase_speed(k, h, g))
    kh = np.asarray(k, dtype=float) * np.asarray(h, dtype=float)
    with np.errstate(over="ignore"):
        ratio = np.where(kh > 350.0, 0.0, 2.0 * kh / np.sinh(np.minimum(2.0 * kh, 700.0)))
    return scalar_or_array(0.5 * c * (1.0 + ratio))


def evanescent_wavenumbers(omega, h, n_modes, g=GRAVITY):
    """The first ``n_modes`` evanescent wavenumbers k_n (rad/m, n = 1..n_modes) solving
    omega^2 = -g k_n tan(k_n h), one in each interval k_n h in ((n - 1/2) pi, n pi). ``omega`` (rad/s) and
    ``h`` (m, finite) broadcast; the result has the broadcast shape plus a trailing axis of length n_modes.
    Solved by Newton on eps = arctan(y / (n pi - eps)) with k_n h = n pi - eps, y = omega^2 h / g, whose
    derivative lies in [1 - 1/pi, 1], so it converges from any start."""
    omega = real_array("omega", omega, positive=True)
    h = real_array("h", h, positive=True)
    g = _check_g(g)
    if not isinstance(n_modes, (int, np.integer)) or n_modes < 0:
        raise ValueError(f"n_modes must be a non-negative integer, got {n_modes!r}")
    omega, h = broadcast(omega=omega, h=h)
    y = (omega**2 * h / g)[..., None]
    n_pi = np.pi * np.arange(1, n_modes + 1, dtype=float)
    eps = np.arctan(y / n_pi) * np.ones_like(n_pi)
    for _ in range(_MAX_NEWTON_STEPS * 2):
        a = n_pi - eps
        residual = eps - np.arctan(y / a)
        slope = 1.0 - y / (a * a + y * y)
        step = residual / slope
        eps = eps - step
        if np.all(np.abs(step) <= 1e-16 * n_pi):
            break
    return (n_pi - eps) / h[..., None]
