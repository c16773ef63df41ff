"""The decay of a wave's amplitude along a paddle tank, from fitted probe amplitudes.

A free wave in the SPH tank loses amplitude as it travels (the scheme's viscosity): :func:`decay_fit` fits
a(x) = a0 e^{-δx} to the probe amplitudes, and extrapolates the generated amplitude a0 to the paddle;
:func:`decaying_separation` separates an incident and a reflected wave that both decay in their direction
of travel, where :func:`fsiwave.analysis.reflection.separate_amplitudes` assumes waves of constant amplitude.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["decay_fit", "decaying_separation"]


def decay_fit(x, amplitude, x_min: float, x_max: float) -> tuple[float, float]:
    """Least-squares fit of log a(x) = log a0 - δ x over the probes ``x_min`` <= x <= ``x_max`` (m) with a
    finite positive ``amplitude`` (m): (a0 in m, δ in 1/m)."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    sel = (x >= x_min) & (x <= x_max) & np.isfinite(a) & (a > 0)
    if np.count_nonzero(sel) < 2:
        raise ValueError(f"decay_fit: fewer than two probes with an amplitude between {x_min:g} and {x_max:g} m")
    slope, intercept = np.polyfit(x[sel], np.log(a[sel]), 1)
    return float(math.exp(intercept)), float(-slope)


def decaying_separation(x, amplitudes, k: float, deltas=np.linspace(0.0, 1.5, 301)) -> tuple[float, float, float]:
    """Incident/reflected separation that allows for the scheme's decay: least squares of the complex probe
    ``amplitudes`` (m) at ``x`` (m) by η(x) = A_I e^{(ik - δ)(x - x0)} + A_R e^{(-ik + δ)(x - x0)} (x0 the first
    probe, ``k`` in rad/m), δ (1/m) chosen on the grid ``deltas`` to minimise the misfit. Returns
    (|A_R| / |A_I|, δ in 1/m, rms misfit / |A_I|)."""
    x = np.asarray(x, dtype=float)
    x = x - x[0]
    z = np.asarray(amplitudes, dtype=complex)
    best = None
    for delta in deltas:
        m = np.stack([np.exp((1j * k - delta) * x), np.exp((-1j * k + delta) * x)], axis=1)
        coef, *_ = np.linalg.lstsq(m, z, rcond=None)
        res = np.linalg.norm(m @ coef - z) / (abs(coef[0]) * np.sqrt(x.size))
        if best is None or res < best[2]:
            best = (float(abs(coef[1]) / abs(coef[0])), float(delta), float(res))
    return best
