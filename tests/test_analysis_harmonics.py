"""Harmonic fits recover known synthetic signals (closed forms) and reject bad input."""

import numpy as np
import pytest

from fsiwave.analysis.harmonics import fit_harmonic, fit_last_periods


OMEGA = 2 * np.pi / 1.3


def _time(n_periods=8, per_period=40, t0=0.37):
    period = 2 * np.pi / OMEGA
    n = int(n_periods * per_period)
    return t0 + np.arange(n) * period / per_period


def test_recovers_amplitude_phase_mean_with_convention():
    t = _time()
    amp, phase, mean = 0.031, 2.1, -0.004
    # Re(A e^{-iωt}) with A = amp e^{i phase} is amp cos(ωt - phase)
    signal = amp * np.cos(OMEGA * t - phase) + mean
    fit = fit_harmonic(t, signal, OMEGA)
    assert fit.amplitude == pytest.approx(amp, rel=1e-10)
    assert fit.phase == pytest.approx(phase, abs=1e-10)
    assert fit.mean == pytest.approx(mean, abs=1e-12)
    assert fit.complex_amplitude == pytest.approx(amp * np.exp(1j * phase))
    assert fit.residual < 1e-9
    assert fit.steady
    assert fit.n_periods == pytest.approx(8.0)
    np.testing.assert_allclose(fit.evaluate(t), signal, atol=1e-12)


def test_crest_of_travelling_wave_matches_exp_ikx_minus_iwt():
    # a wave η = Re(a e^{i(kx - ωt)}) seen at x has complex amplitude a e^{ikx}
    t = _time()
    a, k, x = 0.02, 3.0, 0.4
    eta = np.real(a * np.exp(1j * (k * x - OMEGA * t)))
    fit = fit_harmonic(t, eta, OMEGA)
    assert fit.complex_amplitude == pytest.approx(a * np.exp(1j * k * x), abs=1e-12)


def test_vectorised_over_probes_with_noise_and_drift():
    rng = np.random.default_rng(1)
    t = _time(n_periods=10, per_period=50)
    amps = np.array([0.01, 0.02, 0.05])
    phases = np.array([-3.0, 0.2, 1.4])
    drifts = np.array([0.0, 1e-3, -2e-3])
    clean = amps * np.cos(OMEGA * t[:, None] - phases) + 0.1 + drifts * (t[:, None] - 3.0)
    noisy = clean + 1e-4 * rng.standard_normal(clean.shape)
    fit = fit_harmonic(t, noisy, OMEGA, drift=True)
    assert fit.amplitude.shape == (3,)
    np.testing.assert_allclose(fit.amplitude, amps, rtol=2e-3 / 1.0, atol=3e-5)
    np.testing.assert_allclose(fit.phase, phases, atol=5e-3)
    np.testing.assert_allclose(fit.drift, drifts, atol=3e-5)
    # mean refers to the window centre
    t_mid = 0.5 * (t[0] + t[-1])
    np.testing.assert_allclose(fit.mean, 0.1 + drifts * (t_mid - 3.0), atol=3e-5)
    # residual ≈ noise rms / amplitude
    np.testing.assert_allclose(fit.residual, 1e-4 / amps, rtol=0.15)
    assert np.all(fit.steady)


def test_drift_ignored_biases_less_when_fitted():
    t = _time(n_periods=6)
    signal = 0.01 * np.cos(OMEGA * t) + 0.02 * t
    without = fit_harmonic(t, signal, OMEGA)
    with_drift = fit_harmonic(t, signal, OMEGA, drift=True)
    assert abs(with_drift.amplitude - 0.01) < 1e-10
    assert abs(without.amplitude - 0.01) > 1e-4


def test_second_harmonic_separated():
    t = _time(per_period=60)
    signal = 0.03 * np.cos(OMEGA * t - 0.5) + 0.004 * np.cos(2 * OMEGA * t - 1.1)
    fit = fit_harmonic(t, signal, OMEGA, harmonics=2)
    assert fit.harmonics[1] == pytest.approx(0.004 * np.exp(1.1j), abs=1e-12)
    assert fit.amplitude == pytest.approx(0.03, rel=1e-10)


def test_growing_signal_is_not_steady():
    t = _time(n_periods=8)
    ramp = np.clip((t - t[0]) / (t[-1] - t[0]), 0, 1)
    fit = fit_harmonic(t, 0.01 * ramp * np.cos(OMEGA * t), OMEGA)
    assert not fit.steady


def test_window_selection_and_fit_last_periods():
    t = _time(n_periods=12)
    period = 2 * np.pi / OMEGA
    ramp = np.clip((t - t[0]) / (4 * period), 0, 1)
    signal = 0.02 * ramp * np.cos(OMEGA * t + 0.3)
    fit = fit_last_periods(t, signal, OMEGA, 6)
    assert fit.n_periods == pytest.approx(6.0, rel=1e-6)
    assert fit.amplitude == pytest.approx(0.02, rel=1e-10)
    assert fit.phase == pytest.approx(-0.3, abs=1e-10)
    assert fit.steady
    fit2 = fit_harmonic(t, signal, OMEGA, t_start=t[0] + 5 * period, t_end=t[-1])
    assert fit2.amplitude == pytest.approx(0.02, rel=1e-10)


@pytest.mark.parametrize("kwargs, word", [
    (dict(t_end=0.37 + 0.5 * 1.3), "period"),
    (dict(omega=-1.0), "omega"),
])
def test_rejects_short_window_and_bad_omega(kwargs, word):
    t = _time()
    signal = np.cos(OMEGA * t)
    omega = kwargs.pop("omega", OMEGA)
    with pytest.raises(ValueError, match=word):
        fit_harmonic(t, signal, omega, **kwargs)


def test_rejects_nan_nonuniform_and_shape_mismatch():
    t = _time()
    signal = np.cos(OMEGA * t)
    bad = signal.copy()
    bad[10] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        fit_harmonic(t, bad, OMEGA)
    t_bad = t.copy()
    t_bad[50] += 0.3 * (t[1] - t[0])
    with pytest.raises(ValueError, match="uniform"):
        fit_harmonic(t_bad, signal, OMEGA)
    with pytest.raises(ValueError, match="signal"):
        fit_harmonic(t, signal[:-1], OMEGA)
    with pytest.raises(ValueError, match="n_periods"):
        fit_last_periods(t, signal, OMEGA, 50)


from hypothesis import given, settings, strategies as st


@settings(max_examples=40, deadline=None)
@given(amp=st.floats(1e-4, 10.0), phase=st.floats(-3.1, 3.1), mean=st.floats(-1.0, 1.0),
       periods=st.floats(1.5, 20.0), per_period=st.integers(8, 80), t0=st.floats(-50.0, 50.0))
def test_any_sinusoid_recovered(amp, phase, mean, periods, per_period, t0):
    period = 2 * np.pi / OMEGA
    n = int(periods * per_period)
    t = t0 + np.arange(n) * period / per_period
    fit = fit_harmonic(t, amp * np.cos(OMEGA * t - phase) + mean, OMEGA)
    assert fit.amplitude == pytest.approx(amp, rel=1e-8)
    assert abs(np.angle(np.exp(1j * (fit.phase - phase)))) < 1e-8
    assert fit.mean == pytest.approx(mean, abs=1e-8 * max(1.0, amp))
