"""The pedal study's library pieces (fsiwave.analysis.pedal_waves, fsiwave.studies.pedal_tank and the
``wavelengths`` of fsiwave.studies.hard_cases.pedal_overrides) against closed forms, without running a tank."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from fsiwave.analysis.pedal_waves import fit_decaying_wave, forced_and_free, velocity_amplitudes
from fsiwave.scenes import load_config
from fsiwave.scenes.config import Config
from fsiwave.studies.hard_cases import pedal_overrides
from fsiwave.studies.pedal_tank import SurfaceProfile, amplitude_figures, run_cost, tank_overrides


def test_forced_and_free_separates_the_forced_wave_from_a_free_one_and_measures_its_frequency():
    omega, omega0 = 6.0, 5.3
    t = np.arange(0.0, 40.0, 0.02)
    forced, free = np.array([5e-3, 4e-3]), np.array([1e-3, 2e-3])
    eta = (forced * np.cos(omega * t[:, None] - np.array([0.3, 1.2]))
           + free * np.cos(omega0 * t[:, None] + np.array([0.7, -0.4])) + 2e-4)
    a, b, w0 = forced_and_free(t, eta, omega, 5.0, t_start=4.0)
    assert w0 == pytest.approx(omega0, abs=0.5 * 5.0 / 500)  # within half a scan step
    np.testing.assert_allclose(a, forced, rtol=0.02)  # a single fit at ω would carry the beat instead
    np.testing.assert_allclose(b, free, rtol=0.1)
    with pytest.raises(ValueError, match="within 5 %"):
        forced_and_free(t, eta, omega, omega, t_start=4.0, scan=0.01)


def test_fit_decaying_wave_recovers_frequency_decay_and_amplitudes():
    t = np.linspace(0.0, 3.0, 301)
    omega, gamma = 5.9, 0.05
    a, b = np.array([4e-3, -1e-3]), np.array([2e-3, 3e-3])
    eta = 1e-4 + np.exp(-gamma * t)[:, None] * (a * np.cos(omega * t)[:, None] + b * np.sin(omega * t)[:, None])
    w, g, amplitudes = fit_decaying_wave(t, eta, 5.5)
    assert w == pytest.approx(omega, rel=1e-8)
    assert g == pytest.approx(gamma, rel=1e-6)
    np.testing.assert_allclose(amplitudes, np.hypot(a, b), rtol=1e-8)


def test_velocity_amplitudes_follow_the_phase_convention_and_leave_dry_points_out():
    omega = 2 * math.pi
    t = np.arange(0.0, 3.0, 0.01)
    vel = np.zeros((t.size, 3, 2))
    vel[:, :, 0] = np.array([0.1, 0.2, 0.3]) * np.cos(omega * t)[:, None] + 0.01
    vel[:, :, 1] = np.array([0.05, 0.1, 0.15]) * np.sin(omega * t)[:, None]
    vel[10, 2, 1] = np.nan  # the top point out of the water once
    u, v, u_mean = velocity_amplitudes(t, vel, omega, 2)
    np.testing.assert_allclose(u[:2], [0.1, 0.2], atol=1e-12)  # Re(A e^{-iωt}) = U cos ωt: A = U
    np.testing.assert_allclose(v[:2], [0.05j, 0.1j], atol=1e-12)  # V sin ωt: A = iV
    np.testing.assert_allclose(u_mean[:2], 0.01, atol=1e-12)
    assert np.isnan(u[2]) and np.isnan(v[2]) and np.isnan(u_mean[2])


def test_pedal_overrides_spans_whole_wavelengths_and_drops_keys_set_to_none():
    items = dict(o.split("=", 1) for o in pedal_overrides(0.1, 2.0, 0.01, 0.02, 4.0, ramp=None, wavelengths=3,
                                                          **{"sph.threads": None}))
    assert float(items["tank.length"]) == 6.0
    assert eval(items["output.probes_x"]) == [0.25 + 0.5 * i for i in range(12)]  # four per wavelength
    assert "wave.ramp_periods" not in items and "sph.threads" not in items
    one = pedal_overrides(0.1, 1.0, 0.01, 0.02, 4.0)  # the one-wavelength tank as before
    assert "output.probes_x=[0.125, 0.375, 0.625, 0.875]" in one and "sph.threads=1" in one


def test_tank_overrides_leaves_the_scheme_at_the_defaults():
    config = load_config(overrides=tank_overrides(0.15, 0.05, 6.0, 4.0, steepness=0.02, wavelength=2.0,
                                                  profile_points=8, settle=False))
    default = Config()
    assert config.tank.depth == pytest.approx(0.3) and config.tank.length == 2.0
    assert config.wave.amplitude == pytest.approx(0.02) and config.sph.dx == pytest.approx(0.05)
    assert config.output.profile_x == 1.0 and config.output.profile_points == 8 and not config.sph.settle
    assert config.sph.threads == default.sph.threads and config.wave.ramp_periods == default.wave.ramp_periods
    assert (config.sph.h_factor, config.sph.alpha, config.wave.start) == (default.sph.h_factor, default.sph.alpha,
                                                                         default.wave.start)


def test_amplitude_figures_and_run_cost_of_a_stand_in_result():
    result = SimpleNamespace(amplitude=np.array([4.8e-3, 5.0e-3, 5.3e-3, 4.9e-3]), theory_amplitude=5e-3,
                             particles=100, steps=2000, wall_seconds=4.0, particle_steps_per_second=5e4)
    figures = amplitude_figures(result)
    assert figures["mean_error"] == pytest.approx(0.0, abs=1e-12)
    assert figures["worst_probe_error"] == pytest.approx(0.06)  # the signed error of the farthest probe
    assert figures["probe_spread"] == pytest.approx(0.1)
    assert figures["probes_mm"] == pytest.approx([4.8, 5.0, 5.3, 4.9])
    cost = run_cost(result)
    assert (cost["particles"], cost["steps"], cost["wall_s"], cost["particle_steps_per_s"]) == (100, 2000, 4.0, 50000)
    assert run_cost(SimpleNamespace(**{**vars(result), "particle_steps_per_second": math.nan}))[
        "particle_steps_per_s"] is None


def test_surface_profile_samples_the_whole_tank_at_cell_centres():
    sim = SimpleNamespace(config=SimpleNamespace(tank=SimpleNamespace(length=2.0)),
                          solver=SimpleNamespace(surface_elevation=lambda x: 0.01 * np.cos(math.pi * x)))
    surface = SurfaceProfile(n=8)
    surface(sim, 1.5)
    np.testing.assert_allclose(surface.x, 0.125 + 0.25 * np.arange(8))
    np.testing.assert_allclose(surface.eta, 0.01 * np.cos(math.pi * surface.x))
    assert surface.t == 1.5


def test_depth_cases_pick_the_depths_asked_for_at_their_own_or_the_given_spacing():
    import argparse

    from fsiwave.studies.pedal_tank import depth_cases

    depths = {0.05: 5, 0.1: 10}
    args = argparse.Namespace(smoke=False, dx=None, depths=None)
    assert depth_cases(args, depths) == [(0.05, 0.01), (0.1, 0.01)]
    args.depths, args.dx = (0.1,), (0.02, 0.01)
    assert depth_cases(args, depths) == [(0.1, 0.02), (0.1, 0.01)]
    args.smoke = True
    assert depth_cases(args, depths) == [(0.1, 0.025)]
