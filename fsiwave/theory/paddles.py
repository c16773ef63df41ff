"""Biesel wavemaker theory for piston and flap paddles, with the evanescent near field.

A paddle at x = 0 moves the water in x > 0 with horizontal displacement X(y, t) = (S/2) f(y) cos(omega t),
S being the full stroke at the still-water level (f(0) = 1): f = 1 for a piston, and for a flap hinged at
height l above the bottom f = (y + h - l) / (h - l) above the hinge and 0 below it (a fixed wall there).
The linear solution is a progressive mode plus evanescent modes,
    phi = Re{[A_0 cosh k_0(y+h) e^{i k_0 x} + sum_n A_n cos k_n(y+h) e^{-k_n x}] e^{-i omega t}},
with omega^2 = g k_0 tanh(k_0 h) = -g k_n tan(k_n h); orthogonality of the depth modes on [-h, 0] gives each
coefficient from the paddle velocity. The far-field height H = 2|eta| gives the transfer function
    H/S = 4 sinh(kh) * k I_0 / (sinh 2kh + 2kh),   I_0 = int_{-h}^0 f(y) cosh k(y+h) dy.
"""

from __future__ import annotations

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.theory._validation import broadcast, real_array, scalar_or_array
from fsiwave.theory.dispersion import dispersion_k, evanescent_wavenumbers

# The default number of evanescent modes is max(NEAR_FIELD_MODES_MIN, NEAR_FIELD_MODES_PER_KH * k0 h): enough
# for |eta_N(x) - eta(x)| < 1e-4 |eta_progressive| at every x >= 0 (the paddle face x = 0 converges slowest,
# and the number needed there grows linearly with kh: 50 at kh = 3, 200 at kh = 10, 400 at kh = 20);
# checked in tests/test_theory_paddles.py for kh from 0.05 to 30.
NEAR_FIELD_MODES_MIN = 50
NEAR_FIELD_MODES_PER_KH = 25


def _check_hinge(hinge_height) -> np.ndarray:
    hinge = real_array("hinge_height", hinge_height)
    if np.any(hinge < 0) or np.any(hinge >= 1):
        raise ValueError("hinge_height is the hinge's height above the bottom as a fraction of the depth and must "
                         f"lie in [0, 1), got {hinge_height!r}")
    return hinge


def piston_height_to_stroke(kh):
    """Biesel transfer function H/S of a piston wavemaker at dimensionless depth ``kh`` (> 0):
    H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh), with H the far-field wave height and S the full stroke (both m).
    Tends to kh in shallow water and 2 in deep water."""
    kh = real_array("kh", kh, positive=True)
    # Divide through by e^{2kh} so that large kh cannot overflow.
    e = np.exp(-2.0 * kh)
    num = 4.0 * (0.5 * (1.0 - e)) ** 2  # 4 sinh^2(kh) e^{-2kh}
    den = 0.5 * (1.0 - e * e) + 2.0 * kh * e
    return scalar_or_array(num / den)


def flap_height_to_stroke(kh, hinge_height=0.0):
    """Biesel transfer function H/S of a flap wavemaker at dimensionless depth ``kh`` (> 0), hinged at
    ``hinge_height`` above the bottom given as a FRACTION of the water depth (0 = bottom-hinged, must be < 1;
    convert metres with hinge_metres / h). S is the full stroke at the still-water level, H the far-field
    wave height. Bottom-hinged: H/S = 4 sinh kh (kh sinh kh - cosh kh + 1) / (kh (sinh 2kh + 2kh)), tending to
    kh/2 in shallow and 2 in deep water. At a fixed stroke at the surface a raised hinge gives a smaller
    profile everywhere, hence a smaller H/S."""
    kh = real_array("kh", kh, positive=True)
    hinge = _check_hinge(hinge_height)
    kh, hinge = broadcast(kh=kh, hinge_height=hinge)
    proj_scaled = _projection_cosh_scaled(kh, hinge)  # k I_0 e^{-kh}
    sinh_scaled = 0.5 * (1.0 - np.exp(-2.0 * kh))
    den_scaled = 0.5 * (1.0 - np.exp(-4.0 * kh)) + 2.0 * kh * np.exp(-2.0 * kh)
    return scalar_or_array(4.0 * sinh_scaled * proj_scaled / den_scaled)


def _projection_cosh_scaled(kh, hinge):
    """k I_0 e^{-kh} with I_0 = int_{-h}^0 f cosh k(y+h) dy, for the flap profile with hinge fraction ``hinge``
    (``None`` = piston); overflow-free for large kh and cancellation-free (Taylor series) for small kh."""
    kh = np.asarray(kh, dtype=float)
    if hinge is None:
        return 0.5 * (1.0 - np.exp(-2.0 * kh))
    hinge = np.asarray(hinge, dtype=float)
    kl = kh * hinge
    span = kh - kl
    with np.errstate(invalid="ignore", divide="ignore"):
        # [span sinh kh - cosh kh + cosh kl] e^{-kh} / span
        direct = (span * 0.5 * (1.0 - np.exp(-2.0 * kh)) - 0.5 * (1.0 + np.exp(-2.0 * kh))
                  + 0.5 * (np.exp(kl - kh) + np.exp(-kl - kh))) / span
        series = _flap_bracket_series(kh, kl) * np.exp(-kh) / span
    return np.where(kh < 1.0, series, direct)


def _flap_bracket_series(kh, kl):
    """(kh - kl) sinh kh - cosh kh + cosh kl for |kh| < 1 without cancellation: the sum over n >= 1 of
    (kh - kl) kh^{2n-1}/(2n-1)! - (kh^{2n} - kl^{2n})/(2n)!, whose terms each carry the factor (kh - kl)."""
    a = np.asarray(kh, dtype=float)
    b = np.asarray(kl, dtype=float)
    total = np.zeros(np.broadcast(a, b).shape)
    f_odd = 1.0
    for n in range(1, 13):
        f_odd = f_odd if n == 1 else f_odd * (2 * n - 2) * (2 * n - 1)
        f_even = f_odd * (2 * n)
        # a^{2n} - b^{2n} = (a - b) * sum_{j<2n} a^{2n-1-j} b^j; keep the factor (a - b) explicit
        geometric = sum(a ** (2 * n - 1 - j) * b**j for j in range(2 * n))
        total = total + (a - b) * (a ** (2 * n - 1) / f_odd - geometric / f_even)
    return total


def _projection_cos(knh, hinge):
    """k_n int_{-h}^0 f(y) cos(k_n (y+h)) dy for the evanescent modes (given as k_n h) of a piston
    (``hinge`` None) or a flap hinged at the fraction ``hinge`` of the depth."""
    if hinge is None:
        return np.sin(knh)
    xl = knh * hinge
    span = knh - xl
    # int_{xl}^{x} (s - xl)/span cos s ds = [(s - xl) sin s + cos s]_{xl}^{x} / span
    return (span * np.sin(knh) + np.cos(knh) - np.cos(xl)) / span


def paddle_near_field(x, h, omega, stroke, paddle="piston", hinge_height=0.0, n_modes=None,
                      g=GRAVITY):
    """Complex surface-elevation amplitude eta(x) (m) in front of a paddle wavemaker, eta(x, t) =
    Re(eta(x) e^{-i omega t}), at distances ``x`` (m, >= 0) from the paddle in depth ``h`` (m) for angular
    frequency ``omega`` (rad/s) and full stroke ``stroke`` (m) at the still-water level; ``paddle`` is
    "piston" or "flap" (hinged ``hinge_height`` x h above the bottom, a fraction in [0, 1)). The series sums the
    progressive mode and ``n_modes`` evanescent modes k_n (omega^2 = -g k_n tan k_n h). Far from the paddle
    |eta| tends to H/2 of the Biesel transfer function. The default (None) takes max(50, 25 k0 h) modes, which
    converges to better than 1e-4 of the progressive amplitude at every x >= 0 (x = 0, where the series
    converges like n^-2, is the slowest point; at x >= h/10 a fifth of that suffices)."""
    x = real_array("x", x, nonnegative=True)
    h = float(real_array("h", h, positive=True))
    omega = float(real_array("omega", omega, positive=True))
    stroke = float(real_array("stroke", stroke, nonnegative=True))
    if paddle not in ("piston", "flap"):
        raise ValueError(f"paddle must be 'piston' or 'flap', got {paddle!r}")
    hinge = None if paddle == "piston" else float(_check_hinge(hinge_height))
    k0 = float(dispersion_k(omega, h, g))
    if n_modes is None:
        n_modes = int(np.ceil(max(NEAR_FIELD_MODES_MIN, NEAR_FIELD_MODES_PER_KH * k0 * h)))
    if not isinstance(n_modes, (int, np.integer)) or n_modes < 0:
        raise ValueError(f"n_modes must be a non-negative integer, got {n_modes!r}")
    kn = np.asarray(evanescent_wavenumbers(omega, h, int(n_modes), g))
    half_stroke = 0.5 * stroke
    # Paddle velocity amplitude (e^{-i omega t}): -i omega (S/2) f(y). Mode n coefficient:
    # A_n (d/dx of mode at x=0) N_n = -i omega (S/2) int f Z_n dy, N_n = int Z_n^2 dy.
    k0h = k0 * h
    # eta_0 = (i omega/g) A_0 cosh(k0 h) = -i tanh(k0h) (S/2) 4 k0 I_0 cosh(k0h) / (sinh 2k0h + 2k0h),
    # evaluated with every hyperbolic function scaled by its growing exponential.
    proj0_scaled = _projection_cosh_scaled(k0h, hinge)
    cosh_scaled = 0.5 * (1.0 + np.exp(-2.0 * k0h))
    den_scaled = 0.5 * (1.0 - np.exp(-4.0 * k0h)) + 2.0 * k0h * np.exp(-2.0 * k0h)
    eta0 = -1j * np.tanh(k0h) * half_stroke * 4.0 * proj0_scaled * cosh_scaled / den_scaled
    knh = kn * h
    proj_n = _projection_cos(knh, hinge) / kn
    norm_n = (np.sin(2 * knh) + 2 * knh) / (4 * kn)
    a_n = -1j * omega * half_stroke * proj_n / (-kn * norm_n)
    eta_n = (1j * omega / g) * a_n * np.cos(knh)
    xs = x[..., None]
    eta = eta0 * np.exp(1j * k0 * x) + np.sum(eta_n * np.exp(-kn * xs), axis=-1)
    return scalar_or_array(eta)
