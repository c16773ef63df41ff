"""Incident/reflected separation recovers known synthetic incident + reflected waves."""

import warnings

import numpy as np
import pytest

from fsiwave.analysis.reflection import (separate_amplitudes, separate_three_probes, separate_two_probes,
                                         separation_quality, wavenumber)

G = 9.81
DEPTH = 0.5
OMEGA = 2 * np.pi / 1.2


def test_wavenumber_satisfies_dispersion_and_limits():
    omega = np.array([0.3, 2.0, 6.0, 20.0])
    k = wavenumber(omega, DEPTH, G)
    np.testing.assert_allclose(G * k * np.tanh(k * DEPTH), omega ** 2, rtol=1e-12)
    # shallow-water limit k ≈ ω / sqrt(g h); deep-water limit k = ω² / g
    assert k[0] == pytest.approx(0.3 / np.sqrt(G * DEPTH), rel=2e-3)
    assert k[-1] == pytest.approx(20.0 ** 2 / G, rel=1e-12)


def _records(probe_x, a_i, a_r, noise=0.0, seed=0, n_periods=10, per_period=50):
    k = wavenumber(OMEGA, DEPTH, G)
    period = 2 * np.pi / OMEGA
    t = np.arange(n_periods * per_period) * period / per_period
    x = np.asarray(probe_x)[None, :]
    eta = np.real((a_i * np.exp(1j * k * x) + a_r * np.exp(-1j * k * x)) * np.exp(-1j * OMEGA * t[:, None]))
    rng = np.random.default_rng(seed)
    return t, eta + noise * rng.standard_normal(eta.shape), k


def test_two_probes_exact():
    a_i, a_r = 0.02 * np.exp(0.7j), 0.005 * np.exp(-2.0j)
    k = wavenumber(OMEGA, DEPTH, G)
    lam = 2 * np.pi / k
    x = np.array([1.0, 1.0 + 0.23 * lam])
    t, eta, _ = _records(x, a_i, a_r)
    res = separate_two_probes(t, eta, x, OMEGA, DEPTH)
    assert res.incident == pytest.approx(a_i, abs=1e-10)
    assert res.reflected == pytest.approx(a_r, abs=1e-10)
    assert res.reflection_coefficient == pytest.approx(0.25, rel=1e-8)
    assert res.quality == pytest.approx(abs(np.sin(k * 0.23 * lam)), rel=1e-12)
    # incident amplitude moved to another position keeps its modulus and advances its phase by kΔx
    assert res.incident_at(2.0) == pytest.approx(a_i * np.exp(2j * k), abs=1e-10)


def test_three_probes_with_noise_and_reference():
    a_i, a_r = 0.015 * np.exp(-1.0j), 0.006 * np.exp(2.5j)
    k = wavenumber(OMEGA, DEPTH, G)
    lam = 2 * np.pi / k
    x = 3.0 + np.array([0.0, 0.13, 0.37]) * lam
    t, eta, _ = _records(x, a_i, a_r, noise=3e-4, seed=3)
    res = separate_three_probes(t, eta, x, OMEGA, DEPTH, x_reference=3.0)
    a_i_ref = a_i * np.exp(3j * k)
    a_r_ref = a_r * np.exp(-3j * k)
    # noise 3e-4 rms over 500 samples -> amplitude error ~ 3e-4 * sqrt(2/500) ≈ 2e-5 per probe
    assert abs(res.incident - a_i_ref) < 1e-4
    assert abs(res.reflected - a_r_ref) < 1e-4
    assert res.reflection_coefficient == pytest.approx(0.4, abs=0.01)
    assert res.residual < 0.01


def test_three_probes_residual_flags_non_two_wave_field():
    k = 4.0
    x = np.array([0.0, 0.3, 0.7])
    z = np.exp(1j * k * x) + np.array([0.0, 0.2, -0.2])
    res = separate_amplitudes(x, z, k)
    assert res.residual > 0.05


def test_vectorised_over_records():
    k = 3.0
    x = np.array([0.0, 0.4])
    a_i = np.array([1.0, 0.5j])
    a_r = np.array([0.1, -0.2])
    z = a_i[None, :] * np.exp(1j * k * x)[:, None] + a_r[None, :] * np.exp(-1j * k * x)[:, None]
    res = separate_amplitudes(x, z, k)
    np.testing.assert_allclose(res.incident, a_i, atol=1e-12)
    np.testing.assert_allclose(res.reflected, a_r, atol=1e-12)


def test_singular_spacing_raises_and_near_singular_warns():
    k = 2 * np.pi  # λ = 1 m
    with pytest.raises(ValueError, match="singular"):
        separate_amplitudes([0.0, 0.5], [1.0, -1.0], k)
    with pytest.raises(ValueError, match="singular"):
        separate_amplitudes([0.0, 1.0, 1.5], [1.0, 1.0, -1.0], k)
    with pytest.warns(UserWarning, match="singular"):
        separate_amplitudes([0.0, 0.47], [1.0, 1.0], k)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        separate_amplitudes([0.0, 0.25], [1.0, 1.0], k)
    assert separation_quality([0.0, 0.25], k) == pytest.approx(1.0)


def test_bad_input_named():
    with pytest.raises(ValueError, match="probe_x"):
        separate_amplitudes([0.0], [1.0], 1.0)
    with pytest.raises(ValueError, match="amplitudes"):
        separate_amplitudes([0.0, 0.3], [1.0, 2.0, 3.0], 1.0)
    with pytest.raises(ValueError, match="depth"):
        wavenumber(1.0, -1.0)
    t = np.linspace(0, 10, 200)
    with pytest.raises(ValueError, match="signals"):
        separate_two_probes(t, np.zeros((200, 3)), [0.0, 0.3], OMEGA, DEPTH)
    with pytest.raises(ValueError, match="3 probe"):
        separate_three_probes(t, np.zeros((200, 2)), [0.0, 0.3], OMEGA, DEPTH)
