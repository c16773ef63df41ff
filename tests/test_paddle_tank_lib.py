"""The paddle studies' library helpers (fsiwave.studies.paddle_tank, fsiwave.analysis.paddle_decay) against
closed forms, without running a tank."""

import math
import tomllib

import numpy as np
import pytest

from fsiwave.analysis.paddle_decay import decay_fit, decaying_separation
from fsiwave.analysis.reflection import separate_amplitudes
from fsiwave.scenes import load_config
from fsiwave.scenes.config import SPHConfig, WaveConfig
from fsiwave.sph import SPHParams
from fsiwave.studies.paddle_tank import paddle_tank_toml, whole_spacing_depth


def test_decay_fit_recovers_an_exponential_decay_inside_its_window_only():
    x = np.linspace(0.0, 3.0, 31)
    a = 0.02 * np.exp(-0.35 * x)
    a[x > 2.5] = 5.0  # outside the window: must not count
    a[3] = -1.0  # a failed fit inside the window: left out
    a0, delta = decay_fit(x, a, 0.2, 2.5)
    assert a0 == pytest.approx(0.02, rel=1e-12)
    assert delta == pytest.approx(0.35, rel=1e-12)  # positive for a wave that loses amplitude
    grows = decay_fit(x, 0.02 * np.exp(0.1 * x), 0.0, 3.0)[1]
    assert grows == pytest.approx(-0.1, rel=1e-12)


def test_decay_fit_refuses_a_window_with_one_probe():
    with pytest.raises(ValueError, match="fewer than two probes"):
        decay_fit([0.0, 1.0, 2.0], [1.0, 0.5, 0.25], 0.9, 1.1)


def test_decaying_separation_recovers_two_decaying_waves():
    k, delta = 2 * math.pi / 1.3, 0.4  # δ on the default grid (steps of 0.005 1/m)
    x = np.array([0.7, 0.85, 1.0, 1.15, 1.3])
    a_i, a_r = 0.01 * np.exp(0.3j), 0.002 * np.exp(-1.1j)
    s = x - x[0]
    eta = a_i * np.exp((1j * k - delta) * s) + a_r * np.exp((-1j * k + delta) * s)
    ratio, found, residual = decaying_separation(x, eta, k)
    assert found == pytest.approx(delta, abs=1e-12)
    assert ratio == pytest.approx(0.2, rel=1e-9)
    assert residual < 1e-9
    # the constant-amplitude separation reads the decay between the probes as reflection: not 0.2
    assert abs(separate_amplitudes(x, eta, k, x_reference=x[0]).reflection_coefficient - 0.2) > 0.02


def test_decaying_separation_without_decay_is_mansard_funke():
    k = 2 * math.pi / 0.9
    x = np.array([0.7, 0.85, 1.0, 1.15, 1.3])
    eta = 0.01 * np.exp(1j * k * (x - x[0])) + 0.003j * np.exp(-1j * k * (x - x[0]))
    ratio, delta, _ = decaying_separation(x, eta, k)
    assert delta == 0.0
    assert ratio == pytest.approx(separate_amplitudes(x, eta, k, x_reference=x[0]).reflection_coefficient, rel=1e-9)


def test_whole_spacing_depth_is_the_nearest_whole_number_of_spacings():
    assert whole_spacing_depth(1.5, 1.0, 0.01) == pytest.approx(0.24)  # 1.5 / 2π = 0.2387 m
    assert whole_spacing_depth(2 * math.pi * 0.08, 1.0, 0.01) == pytest.approx(0.08)
    assert whole_spacing_depth(0.1, 1.0, 0.01) == pytest.approx(0.04)  # at least four spacings


def test_paddle_tank_toml_leaves_what_it_is_not_given_at_the_library_defaults():
    text = paddle_tank_toml("flap", 0.3, 1.2, 0.01, 3.5, [0.5, 1.0])
    assert tomllib.loads(text)["sph"] == {}  # the spacing too: the scene derives it
    config = load_config(text=text)
    assert config.tank.kind == "paddle" and config.paddle.type == "flap"
    assert (config.tank.depth, config.tank.length, config.wave.wavelength, config.wave.amplitude) == (0.3, 3.5, 1.2, 0.01)
    assert list(config.output.probes_x) == [0.5, 1.0]
    assert config.sph.alpha == SPHParams.alpha and config.sph.h_factor == SPHParams.h_factor
    assert config.sph.threads == SPHConfig.threads and config.sph.settle is True
    assert config.wave.ramp_periods == WaveConfig.ramp_periods
    assert config.beach.type == "damping" and config.beach.length == 0.0


def test_paddle_tank_toml_sets_what_it_is_given():
    text = paddle_tank_toml("piston", 0.24, 1.0, 0.02, 3.0, [1.0], periods=5.0, fit=1.5, dx=0.02, ramp=1.0,
                            beach="slope", beach_length=1.5, slope=0.2, hinge=0.05, h_factor=1.3, settle=False)
    config = load_config(text=text)
    assert (config.sph.dx, config.sph.h_factor, config.sph.settle) == (0.02, 1.3, False)
    assert (config.wave.ramp_periods, config.run.periods, config.output.fit_periods) == (1.0, 5.0, 1.5)
    assert (config.beach.type, config.beach.length, config.beach.slope) == ("slope", 1.5, 0.2)
    assert config.paddle.hinge_height == 0.05
