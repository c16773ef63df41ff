"""Fits of a pedal tank's records beyond the steady amplitude at ω: the forced wave and a free wave at another
frequency, a decaying free wave, and the velocity amplitudes of a column of probes.

Phase convention as in :mod:`fsiwave.analysis.harmonics`: a complex amplitude A stands for Re(A e^{-iωt}).
"""

from __future__ import annotations

import numpy as np

from fsiwave.analysis.harmonics import fit_last_periods

__all__ = ["forced_and_free", "fit_decaying_wave", "velocity_amplitudes"]


def forced_and_free(t, eta, omega, omega0_guess, t_start, scan=0.25, n_scan=501):
    """The forced response at ω and a free wave at the tank's own ω₀, separated over t ≥ ``t_start`` (s).

    The records ``eta`` (n_t, n_p) (m) at times ``t`` (s) are fitted by least squares with
    mean + Re(A e^{-iωt}) + Re(B e^{-iω₀t}), ω₀ scanned over ``n_scan`` values within ±``scan`` of
    ``omega0_guess`` (rad/s; values within 5 % of ``omega`` skipped, where the two cannot be told apart) for the
    smallest residual, one ω₀ for all probes. A single fit at ω (what a run reports) holds the beat of the
    two; this one says how much of it is the free wave, and measures ω₀. Returns (|A| per probe in m,
    |B| per probe in m, ω₀ in rad/s).
    """
    t, eta = np.asarray(t, dtype=float), np.asarray(eta, dtype=float)
    sel = t >= t_start
    ts, ys = t[sel], eta[sel]
    best = None
    for w0 in np.linspace(1.0 - scan, 1.0 + scan, n_scan) * omega0_guess:
        if abs(w0 - omega) < 0.05 * omega:
            continue
        design = np.stack([np.ones_like(ts), np.cos(omega * ts), np.sin(omega * ts), np.cos(w0 * ts),
                           np.sin(w0 * ts)], axis=1)
        coef, *_ = np.linalg.lstsq(design, ys, rcond=None)
        misfit = float(np.sum((ys - design @ coef) ** 2))
        if best is None or misfit < best[0]:
            best = (misfit, w0, coef)
    if best is None:
        raise ValueError(f"forced_and_free: every ω₀ of the scan lies within 5 % of ω = {omega:g} rad/s")
    _, w0, coef = best
    return np.hypot(coef[1], coef[2]), np.hypot(coef[3], coef[4]), float(w0)


def fit_decaying_wave(t, eta, omega_guess):
    """A free wave decaying in time: mean + e^{-γt}(A cos ωt + B sin ωt) fitted by nonlinear least squares to
    every probe column of ``eta`` (n_t, n_p) (m) at times ``t`` (s), one (ω, γ) for all probes, starting
    from ``omega_guess`` (rad/s) and γ = 0. Returns (ω in rad/s, γ in 1/s, amplitudes √(A² + B²) per probe
    in m, at t = 0)."""
    from scipy.optimize import least_squares

    t, eta = np.asarray(t, dtype=float), np.asarray(eta, dtype=float)
    if eta.ndim == 1:
        eta = eta[:, None]

    def residual(q):
        w, g = q[0], q[1]
        m, a, b = q[2::3], q[3::3], q[4::3]
        decay = np.exp(-g * t)[:, None]
        model = m + decay * (a * np.cos(w * t)[:, None] + b * np.sin(w * t)[:, None])
        return (eta - model).ravel()

    # the amplitudes start from a linear fit at the guessed frequency
    design = np.stack([np.ones_like(t), np.cos(omega_guess * t), np.sin(omega_guess * t)], axis=1)
    coef, *_ = np.linalg.lstsq(design, eta, rcond=None)
    q0 = np.concatenate([[omega_guess, 0.0], coef.T.ravel()])
    sol = least_squares(residual, q0, x_scale="jac")
    return float(sol.x[0]), float(sol.x[1]), np.hypot(sol.x[3::3], sol.x[4::3])


def velocity_amplitudes(t, vel, omega, periods):
    """Complex amplitudes of u and v at each point of a probe column, and the mean of u, fitted at ``omega``
    (rad/s) over the last ``periods`` periods of the velocity record ``vel`` (n_t, n_y, ≥ 2) (m/s) at
    times ``t`` (s). A point that is dry at some time in the record (NaN, e.g. above a trough) gets NaN.
    Returns (u (n_y,) complex m/s, v (n_y,) complex m/s, mean u (n_y,) m/s)."""
    vel = np.asarray(vel, dtype=float)
    wet = np.all(np.isfinite(vel[:, :, :2]), axis=(0, 2))
    u = np.full(wet.shape, np.nan, dtype=complex)
    v = np.full(wet.shape, np.nan, dtype=complex)
    u_mean = np.full(wet.shape, np.nan)
    if np.any(wet):
        fu = fit_last_periods(t, vel[:, wet, 0], omega, periods)
        fv = fit_last_periods(t, vel[:, wet, 1], omega, periods)
        u[wet], v[wet], u_mean[wet] = fu.complex_amplitude, fv.complex_amplitude, fu.mean
    return u, v, u_mean
