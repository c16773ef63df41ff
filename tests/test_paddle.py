"""The paddle tank: scene assembly against closed forms, refusal of bad paddle input naming the key, and a
reduced SPH run against Biésel's transfer function and the finite-depth dispersion relation."""

import math

import numpy as np
import pytest

from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.config import ConfigError
from fsiwave.scenes.paddle import automatic_damping_rate
from fsiwave.sph import FLUID, MOVING, WALL
from fsiwave.sph.damping import DampingZone

G = 9.81

BASE = """
[tank]
kind = "paddle"
depth = 0.25
length = 2.5
[wave]
wavelength = 1.0
amplitude = 0.025
ramp_periods = 1.5
[sph]
dx = 0.025
threads = 1
[paddle]
type = "piston"
[beach]
type = "damping"
length = 0.7
[run]
periods = 6.0
[output]
probes_x = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]
fit_periods = 2.0
"""


def _scene(*overrides):
    return build_scene(load_config(text=BASE, overrides=list(overrides)))


def test_frequency_from_finite_depth_dispersion_and_stroke_from_biesel():
    scene = _scene()
    k, h = 2 * math.pi, 0.25
    assert scene.omega ** 2 == pytest.approx(G * k * math.tanh(k * h), rel=1e-12)
    # Piston: H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) (Dean & Dalrymple 1991, eq. 6.24)
    ratio = 2 * (math.cosh(2 * k * h) - 1) / (math.sinh(2 * k * h) + 2 * k * h)
    assert scene.info["stroke"] == pytest.approx(2 * 0.025 / ratio, rel=1e-12)
    assert scene.theory_amplitude == pytest.approx(0.025, rel=1e-12)
    assert scene.driven[0].stroke == pytest.approx(scene.info["stroke"])
    # Flap hinged at the bottom: H/S = 4 sinh kh (kh sinh kh - cosh kh + 1) / (kh (sinh 2kh + 2kh))
    flap = _scene("paddle.type=flap")
    kh = k * h
    ratio_f = 4 * math.sinh(kh) * (kh * math.sinh(kh) - math.cosh(kh) + 1) / (kh * (math.sinh(2 * kh) + 2 * kh))
    assert flap.info["stroke"] == pytest.approx(2 * 0.025 / ratio_f, rel=1e-12)
    assert flap.driven[0].hinge_y == pytest.approx(-h)


def test_given_stroke_sets_the_wave():
    scene = _scene("paddle.stroke=0.02")
    assert scene.info["stroke"] == 0.02
    assert scene.theory_amplitude == pytest.approx(0.5 * scene.info["height_to_stroke"] * 0.02)


def test_particle_blocks_fill_the_tank():
    scene = _scene("sph.settle=false")  # the lattice as built
    p = scene.particles
    dx, h = 0.025, 0.25
    fluid = p.pos[p.kind == FLUID]
    assert fluid.shape[0] == 100 * 10
    assert fluid[:, 0].min() == pytest.approx(dx / 2) and fluid[:, 0].max() == pytest.approx(2.5 - dx / 2)
    paddle = p.pos[p.kind == MOVING]
    assert paddle[:, 0].max() == pytest.approx(-dx / 2)  # the paddle face is at x = 0
    hf = scene.config.sph.h_factor
    layers = math.ceil(2 * hf * dx / dx)
    assert np.unique(np.round(paddle[:, 0], 9)).size == max(3, layers)
    assert paddle[:, 1].max() > 3 * 0.025  # above the crest
    walls = p.pos[p.kind == WALL]
    bottom = walls[walls[:, 1] < -h]
    # the bottom reaches behind the paddle's rearmost face position by a kernel support
    assert bottom[:, 0].min() <= -scene.info["stroke"] / 2 - 2 * hf * dx
    lo, hi = np.array(scene.params.domain_min), np.array(scene.params.domain_max)
    assert np.all(p.pos >= lo) and np.all(p.pos <= hi)
    assert scene.params.periodic == (False, False)
    # Hydrostatic column mass: rho0 L h (1 + g h / (2 c0^2)) to first order in the Tait compression.
    c0 = scene.params.c0
    assert p.mass[p.kind == FLUID].sum() == pytest.approx(1000 * 2.5 * h * (1 + G * h / (2 * c0 ** 2)), rel=1e-4)


def test_damping_zone_at_the_far_end():
    scene = _scene()
    zones = [g for g in scene.driven if isinstance(g, DampingZone)]
    assert len(zones) == 1
    zone = zones[0]
    assert zone.x_start == pytest.approx(2.5 - 0.7) and zone.length == pytest.approx(0.7)
    assert zone.sigma_max == pytest.approx(automatic_damping_rate(scene.info["group_speed"], 0.7))
    # the automatic rate makes the predicted round trip decay exp(-sigma L / (3 c_g)) equal 1 %
    assert math.exp(-zone.sigma_max * 0.7 / (3 * scene.info["group_speed"])) == pytest.approx(0.01)
    assert _scene("beach.strength=7.5").driven[1].sigma_max == 7.5


def test_a_damping_zone_much_shorter_than_the_wave_is_warned_about():
    # measured (docs/paddle.md): 4.9 % reflection at 0.67 λ, 13 % at 0.5 λ; one wavelength 1–2 %
    with pytest.warns(UserWarning, match=r"beach.length: the damping zone of 0.5 m is 0.50 of the wavelength"):
        _scene("beach.length=0.5")
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _scene("beach.length=0")  # the default: one wavelength
        _scene("beach.length=0.7")
        _scene("beach.type=slope", "beach.slope=0.25", "beach.length=0.5")


def test_raised_hinge_leaves_a_fixed_wall_below_it():
    scene = _scene("paddle.type=flap", "paddle.hinge_height=0.1")
    p = scene.particles
    plate = p.pos[p.kind == MOVING]
    assert plate[:, 1].min() > -0.25 + 0.1
    behind = p.pos[(p.kind == WALL) & (p.pos[:, 0] < 0) & (p.pos[:, 0] > -0.075) & (p.pos[:, 1] > -0.25)]
    assert behind.size and behind[:, 1].max() < -0.25 + 0.1
    assert scene.driven[0].hinge_y == pytest.approx(-0.15)


def test_slope_beach_has_fluid_only_above_it():
    scene = _scene("beach.type=slope", "beach.slope=0.25", "beach.length=1.0", "output.probes_x=[0.5, 1.0]")
    p = scene.particles
    toe, s = 1.5, 0.25
    fluid = p.pos[p.kind == FLUID]
    over = fluid[fluid[:, 0] > toe]
    assert np.all(over[:, 1] > -0.25 + s * (over[:, 0] - toe))
    # the tank's water stops at the shoreline x = toe + h / s = 2.5
    beach = p.pos[(p.kind == WALL) & (p.pos[:, 0] > toe) & (p.pos[:, 0] < 2.5) & (p.pos[:, 1] > -0.25)]
    assert beach.size and np.all(beach[:, 1] <= -0.25 + s * (beach[:, 0] - toe) + 1e-12)
    assert not any(isinstance(g, DampingZone) for g in scene.driven)


def test_empty_probe_list_covers_the_whole_tank():
    scene = _scene("output.probes_x=[]")
    x = scene.probes_x
    assert x.size >= 20 and np.allclose(np.diff(x), 0.1)
    assert x[0] > scene.info["stroke"] / 2 and x[-1] >= 2.3


@pytest.mark.parametrize("overrides, key", [
    (("tank.depth=0.1", "wave.wavelength=4.0", "wave.amplitude=0.01", "sph.dx=0.01", "tank.length=5.0",
      "output.probes_x=[1.0]"), "wave.amplitude: the paddle stroke"),
    (("tank.depth=0.1", "wave.wavelength=4.0", "sph.dx=0.01", "tank.length=5.0", "paddle.stroke=0.2",
      "output.probes_x=[1.0]"), "paddle.stroke: the paddle stroke"),
    (("tank.depth=0.5", "paddle.stroke=0.1"), "paddle.stroke: a stroke of 0.1 m makes a wave"),
    (("wave.amplitude=0.07",), "wave.amplitude: wave height"),
    (("paddle.type=flap", "paddle.hinge_height=0.25"), "paddle.hinge_height"),
    (("paddle.type=flap", "paddle.hinge_height=0.3"), "paddle.hinge_height"),
    (("paddle.type=flap", "paddle.hinge_height=-0.05"), "paddle.hinge_height: a hinge below the bottom"),
    (("output.probes_x=[0.01]",), r"output.probes_x\[0\]"),
    (("tank.dim=3", "tank.width=0.1"), "tank.dim"),
])
def test_bad_paddle_input_is_refused_naming_the_key(overrides, key):
    with pytest.raises(ConfigError, match=key):
        _scene(*overrides)


def _reduced_run(paddle, *extra):
    from fsiwave.simulation import Simulation

    scene = _scene(f"paddle.type={paddle}", "run.periods=5.0", "wave.ramp_periods=1.0", "output.fit_periods=1.5",
                   "output.probes_x=[0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2]", *extra)
    return scene, Simulation(scene, write=False, progress=False).run()


def test_reduced_tank_piston_and_flap_make_the_biesel_wave():
    """λ/dx = 40, h/dx = 10, H/dx = 2, kh = 1.57, at the defaults. A piston and a flap asked for the same wave
    move with strokes that differ by the ratio of their Biésel transfer functions (about 1.7) and must make the
    same wave: their amplitudes, which the scheme's numerical decay lowers alike, agree to 3 % on average over
    0.3-1.2 λ (the average removes the λ/2 pattern of the small wave reflected by the damping zone). The
    amplitude 0.3-0.5 λ from the paddle, past the evanescent field, must be within 10 % of Biésel, which a
    paddle making 0.8 of Biésel's wave (or a stroke taken as S/2 for S) fails, and the wave must not lose
    more than 10 % over 0.3-1.2 λ."""
    scene_p, piston = _reduced_run("piston")
    scene_f, flap = _reduced_run("flap")
    assert scene_f.info["stroke"] / scene_p.info["stroke"] == pytest.approx(
        scene_p.info["height_to_stroke"] / scene_f.info["height_to_stroke"], rel=1e-12)
    assert scene_f.info["stroke"] > 1.5 * scene_p.info["stroke"]
    assert np.mean(flap.amplitude) / np.mean(piston.amplitude) == pytest.approx(1.0, abs=0.03)
    near = (piston.probes_x >= 0.3) & (piston.probes_x <= 0.5)
    for scene, result in ((scene_p, piston), (scene_f, flap)):
        biesel = scene.theory_amplitude
        assert np.mean(result.amplitude[near]) == pytest.approx(biesel, rel=0.10)
        for wrong in (0.8 * biesel, 0.5 * biesel):  # the wrong answers the tolerance excludes
            assert wrong != pytest.approx(biesel, rel=0.10)
        assert result.amplitude[-1] > 0.9 * result.amplitude[0]
