"""Least-squares harmonic fits of probe and body-motion histories.

Phase convention (shared with the whole project, harmonic quantities are complex amplitudes of
exp(i(kx - ωt))): a fitted signal is

    s(t) ≈ Re(A e^{-iωt}) + mean + drift·(t - t_reference)   [+ higher harmonics Re(A_n e^{-inωt})]

so that with A = a + i b, Re(A e^{-iωt}) = a cos ωt + b sin ωt = |A| cos(ωt - arg A).  The amplitude is |A|
and the phase is arg A (radians, in (-π, π]).  A crest passes at ωt = arg A (mod 2π).  The phase is
referred to the absolute time origin t = 0 (not to the window start), so fits of different signals over
different windows can be compared directly.  The drift is referred to the window centre t_reference, so
``mean`` is the mean level in the middle of the window.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HarmonicFit", "fit_harmonic", "fit_last_periods", "zero_crossing_period"]


@dataclass(frozen=True)
class HarmonicFit:
    """Result of :func:`fit_harmonic`; scalars for a 1-D signal, arrays of shape (n_probes,) for 2-D.

    Attributes: ``complex_amplitude`` A (signal units) of the fundamental; ``amplitude`` = |A|;
    ``phase`` = arg A (rad); ``mean`` (signal units, at ``t_reference``); ``drift`` (signal units per
    second, 0 unless fitted); ``residual`` = rms misfit / amplitude (dimensionless); ``steady`` = the
    fundamental amplitudes fitted separately on the first and second halves of the window agree within
    the tolerance; ``n_periods`` = window length in periods; ``harmonics`` = complex amplitudes of
    harmonics 1..n, shape (n,) or (n, n_probes); ``omega`` (rad/s); ``t_start``, ``t_end``,
    ``t_reference`` (s).
    """

    complex_amplitude: np.ndarray | complex
    amplitude: np.ndarray | float
    phase: np.ndarray | float
    mean: np.ndarray | float
    drift: np.ndarray | float
    residual: np.ndarray | float
    steady: np.ndarray | bool
    n_periods: float
    harmonics: np.ndarray
    omega: float
    t_start: float
    t_end: float
    t_reference: float

    def evaluate(self, t):
        """The fitted model at times ``t`` (s), shape (n_t,) or (n_t, n_probes) like the fitted signal."""
        t = np.asarray(t, dtype=float)
        n = np.arange(1, self.harmonics.shape[0] + 1)
        phasor = np.exp(-1j * self.omega * np.multiply.outer(t, n))  # (n_t, n_h)
        if np.ndim(self.amplitude) == 0:
            osc = (phasor @ self.harmonics).real
            return osc + self.mean + self.drift * (t - self.t_reference)
        osc = (phasor @ self.harmonics).real
        return osc + self.mean[None, :] + self.drift[None, :] * (t - self.t_reference)[:, None]


def _check_inputs(t, signal, omega):
    t = np.asarray(t, dtype=float)
    signal = np.asarray(signal, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"t must be one-dimensional, got shape {t.shape}")
    if signal.ndim not in (1, 2) or signal.shape[0] != t.shape[0]:
        raise ValueError(f"signal must have shape (n_t,) or (n_t, n_probes) with n_t = {t.shape[0]}, "
                         f"got {signal.shape}")
    if not np.isfinite(omega) or omega <= 0:
        raise ValueError(f"omega must be a positive finite angular frequency (rad/s), got {omega}")
    if not np.all(np.isfinite(t)):
        raise ValueError("t contains NaN or infinite values")
    if not np.all(np.isfinite(signal)):
        raise ValueError("signal contains NaN or infinite values")
    return t, signal


def _check_uniform(t, max_dt_jitter):
    dt = np.diff(t)
    if np.any(dt <= 0):
        raise ValueError("t must be strictly increasing")
    dt_mean = (t[-1] - t[0]) / (t.size - 1)
    jitter = np.max(np.abs(dt - dt_mean)) / dt_mean
    if jitter > max_dt_jitter:
        raise ValueError(f"t is not uniformly sampled: sample spacing varies by {jitter:.3g} of its mean "
                         f"(max_dt_jitter = {max_dt_jitter}); resample the signal first")


def _solve(t, y, omega, drift, harmonics, t_reference):
    cols = [np.ones_like(t)]
    if drift:
        cols.append(t - t_reference)
    for n in range(1, harmonics + 1):
        cols.append(np.cos(n * omega * t))
        cols.append(np.sin(n * omega * t))
    design = np.stack(cols, axis=1)
    coef, *_ = np.linalg.lstsq(design, y, rcond=None)
    misfit = y - design @ coef
    off = 2 if drift else 1
    harm = coef[off::2] + 1j * coef[off + 1::2]
    return coef[0], (coef[1] if drift else np.zeros_like(coef[0])), harm, misfit


def fit_harmonic(t, signal, omega, t_start=None, t_end=None, drift=False, harmonics=1,
                 steady_tolerance=0.05, max_dt_jitter=0.01) -> HarmonicFit:
    """Least-squares fit of mean (+ linear drift) + harmonics of ω to ``signal`` over [t_start, t_end].

    ``t`` (s, shape (n_t,), uniformly sampled within ``max_dt_jitter`` relative spacing error), ``signal``
    (any unit, shape (n_t,) or (n_t, n_probes): the fit is vectorised over probes), ``omega`` (rad/s).
    The model is s ≈ Re(Σ_n A_n e^{-inωt}) + mean + drift·(t - t_mid) (see the module docstring for the
    phase convention); ``harmonics`` = number of harmonics n = 1..harmonics fitted together (the reported
    amplitude/phase are the fundamental's). ``steady`` compares the fundamental amplitude fitted on each
    half of the window: |A_first - A_second| <= steady_tolerance·|A| (False when the window is shorter
    than 2 periods, where the halves cannot be judged). Raises ValueError for windows shorter than one
    period, fewer samples than unknowns, non-uniform, non-increasing or non-finite input.
    """
    t, signal = _check_inputs(t, signal, omega)
    if int(harmonics) != harmonics or harmonics < 1:
        raise ValueError(f"harmonics must be a positive integer, got {harmonics}")
    harmonics = int(harmonics)
    t0 = t[0] if t_start is None else float(t_start)
    t1 = t[-1] if t_end is None else float(t_end)
    if t1 <= t0:
        raise ValueError(f"t_end ({t1}) must be later than t_start ({t0})")
    sel = (t >= t0 - 1e-12 * max(1.0, abs(t0))) & (t <= t1 + 1e-12 * max(1.0, abs(t1)))
    tw, yw = t[sel], signal[sel]
    period = 2 * np.pi / omega
    if tw.size < 2:
        raise ValueError(f"the window [t_start, t_end] = [{t0}, {t1}] holds fewer than 2 samples")
    _check_uniform(tw, max_dt_jitter)
    n_periods = (tw[-1] - tw[0] + (tw[-1] - tw[0]) / (tw.size - 1)) / period
    if n_periods < 1.0 - 1e-9:
        raise ValueError(f"the fit window covers {n_periods:.3g} periods of omega = {omega} rad/s; "
                         "at least one full period is needed (widen t_start/t_end)")
    n_unknowns = 1 + int(drift) + 2 * harmonics
    if tw.size < 2 * n_unknowns:
        raise ValueError(f"the fit window holds {tw.size} samples, fewer than twice the {n_unknowns} "
                         "unknowns; sample the signal more finely")
    if harmonics * omega * (tw[1] - tw[0]) >= np.pi:
        raise ValueError(f"sampling interval {tw[1] - tw[0]:.3g} s is above the Nyquist limit of "
                         f"harmonic {harmonics} of omega = {omega} rad/s")

    t_ref = 0.5 * (tw[0] + tw[-1])
    mean, drift_coef, harm, misfit = _solve(tw, yw, omega, drift, harmonics, t_ref)
    amp_c = harm[0]
    amp = np.abs(amp_c)
    rms = np.sqrt(np.mean(misfit ** 2, axis=0))
    with np.errstate(divide="ignore", invalid="ignore"):
        residual = np.where(amp > 0, rms / np.where(amp > 0, amp, 1.0), np.inf)

    if n_periods >= 2.0:
        half = tw.size // 2
        parts = [(tw[:half], yw[:half]), (tw[half:], yw[half:])]
        halves = [_solve(tp, yp, omega, drift, harmonics, 0.5 * (tp[0] + tp[-1]))[2][0] for tp, yp in parts]
        steady = np.abs(halves[0] - halves[1]) <= steady_tolerance * amp
    else:
        steady = np.zeros_like(amp, dtype=bool)

    def scalar(x):
        return x.item() if np.ndim(x) == 0 else x

    return HarmonicFit(
        complex_amplitude=scalar(amp_c), amplitude=scalar(amp), phase=scalar(np.angle(amp_c)),
        mean=scalar(mean), drift=scalar(drift_coef), residual=scalar(residual),
        steady=bool(steady) if np.ndim(steady) == 0 else steady, n_periods=float(n_periods),
        harmonics=harm, omega=float(omega), t_start=float(tw[0]), t_end=float(tw[-1]),
        t_reference=float(t_ref))


def fit_last_periods(t, signal, omega, n_periods, **kwargs) -> HarmonicFit:
    """:func:`fit_harmonic` over the last ``n_periods`` periods (2π/ω, s) of the record ending at t[-1].

    Keyword arguments (``drift``, ``harmonics``, ``steady_tolerance``, ``max_dt_jitter``) pass through.
    Raises ValueError if the record is shorter than the requested window or n_periods < 1.
    """
    if not np.isfinite(n_periods) or n_periods < 1:
        raise ValueError(f"n_periods must be at least 1, got {n_periods}")
    t_arr = np.asarray(t, dtype=float)
    if t_arr.ndim != 1 or t_arr.size < 2:
        raise ValueError("t must be a one-dimensional array with at least 2 samples")
    if not np.isfinite(omega) or omega <= 0:
        raise ValueError(f"omega must be a positive finite angular frequency (rad/s), got {omega}")
    dt = (t_arr[-1] - t_arr[0]) / (t_arr.size - 1)
    # n samples of spacing dt cover n·dt of signal: the window [t_end - L + dt, t_end] holds exactly L.
    length = n_periods * 2 * np.pi / omega
    if length > t_arr[-1] - t_arr[0] + dt * (1 + 1e-9):
        raise ValueError(f"the record ({t_arr[-1] - t_arr[0]:.4g} s) is shorter than n_periods = "
                         f"{n_periods} periods ({length:.4g} s)")
    t_start = t_arr[-1] - length + dt * (1 - 1e-6)
    return fit_harmonic(t_arr, signal, omega, t_start=max(t_start, t_arr[0]), t_end=t_arr[-1], **kwargs)


def zero_crossing_period(t, y):
    """Mean period (s) of y(t) from its successive zero crossings in both directions (linearly interpolated,
    times ``t`` in s, any spacing), and the crossing times (s)."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    s = np.sign(y)
    idx = np.flatnonzero(s[:-1] * s[1:] < 0)
    times = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    return 2.0 * float(np.mean(np.diff(times))) if times.size > 1 else float("nan"), times
