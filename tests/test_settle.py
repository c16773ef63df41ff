"""Settling (``sph.settle``): a tank's fluid relaxed into the scheme's own hydrostatic equilibrium stays
still, where the lattice start creeps and releases energy it was never given; the settled state is cached
by tank and spacing and reloaded bit for bit; bad settling input is refused naming the argument."""

import dataclasses
import math

import numpy as np
import pytest

from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.settling import cache_dir, settled_whole
from fsiwave.sph import Solver
from fsiwave.sph.settle import settle_fluid
from fsiwave.sph.state import FLUID

# four particles over a 0.1 m depth at h = 2 dx: the kernel spans the column, the start's creep is largest
STILL = ["tank.depth=0.1", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0", "sph.dx=0.025",
         "sph.threads=1", "run.periods=2.5", "wave.ramp_periods=1.0", "output.fit_periods=1.0",
         "output.probes_x=[0.25, 0.75]"]
LATTICE = STILL + ["sph.settle=false"]


@pytest.fixture(autouse=True)
def _private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("FSIWAVE_CACHE_DIR", str(tmp_path / "cache"))


def _creep(scene, seconds=2.0):
    """Rise of the fluid's centre of mass (m) and gain of its total energy (J/m) over ``seconds`` of still water."""
    solver = Solver(scene.particles, scene.params, driven=[])
    fluid = scene.particles.kind == FLUID
    y0, e0 = float(np.mean(scene.particles.pos[fluid, 1])), solver.energy()["total"]
    solver.advance(seconds)
    return float(np.mean(solver.particles.pos[fluid, 1])) - y0, solver.energy()["total"] - e0


def test_settled_still_water_stays_still_where_the_lattice_start_creeps():
    dx = 0.025
    lattice = build_scene(load_config(overrides=LATTICE))
    settled = build_scene(load_config(overrides=STILL))
    assert "settle_time" not in lattice.info
    assert settled.info["settle_converged"] and not settled.info["settle_cached"]
    # the strip: the fewest columns that divide the tank's 40 and hold three neighbour cells (4.6 dx each at h = 2 dx)
    assert settled.info["settle_strip_particles"] == lattice.particles.n // 2
    rise_lattice, gain_lattice = _creep(lattice)
    rise_settled, gain_settled = _creep(settled)
    print(f"2 s of still water: centre of mass {rise_lattice / dx:+.4f} dx, energy {gain_lattice:+.4f} J/m from "
          f"the lattice; {rise_settled / dx:+.5f} dx, {gain_settled:+.5f} J/m settled "
          f"({settled.info['settle_time']:.3g} s of settling, level {settled.info['settle_level_change'] * 1e3:+.3f} mm)")
    # the wrong answer this excludes: the lattice start rises 0.027 dx and gains 0.67 J/m in these 2 s
    assert abs(rise_lattice) > 0.01 * dx and gain_lattice > 0.3
    assert abs(rise_settled) < 0.005 * dx
    assert abs(gain_settled) < 0.05
    # nothing but the fluid moved, and none of it left the tank
    walls = settled.particles.kind != FLUID
    np.testing.assert_array_equal(settled.particles.pos[walls], lattice.particles.pos[walls])
    assert not np.any(settled.particles.vel)
    assert np.all(settled.particles.pos[~walls, 1] > -0.1) and np.all(settled.particles.pos[~walls, 1] < 0.02)


@pytest.mark.parametrize("columns, strip_columns", [(40, 20), (39, 14)])
def test_a_periodic_tank_settled_as_a_strip_matches_the_whole_tank_settled(columns, strip_columns):
    """The tank is the same in every column, and so is its equilibrium: the strip's settled state, tiled, is
    the whole tank's (settled directly) to a small fraction of a spacing, whether the strip divides the
    tank (40 columns: 20) or not (39 columns, no divisor from 14 to 19: the 14-column strip is tiled column
    for column)."""
    dx = 0.025
    length = [f"tank.length={columns * dx:g}", f"wave.wavelength={columns * dx:g}"]
    lattice = build_scene(load_config(overrides=LATTICE + length))
    tiled = build_scene(load_config(overrides=STILL + length))
    assert tiled.info["settle_strip_particles"] * columns == lattice.particles.n * strip_columns
    whole, _ = settled_whole(lattice.particles, lattice.params, 0.1)
    fluid = lattice.particles.kind == FLUID
    gap = np.abs(tiled.particles.pos[fluid] - whole.pos[fluid])
    gap[:, 0] = np.minimum(gap[:, 0], columns * dx - gap[:, 0])  # the tank is periodic
    moved = np.abs(whole.pos[fluid] - lattice.particles.pos[fluid]).max()
    print(f"strip against whole tank: {gap.max() / dx:.2e} dx apart; the settling moved particles {moved / dx:.3f} dx")
    assert moved > 0.05 * dx  # the settling did something to compare
    assert gap.max() < 0.01 * moved
    np.testing.assert_allclose(tiled.particles.rho[fluid], whole.rho[fluid], rtol=1e-6)


def test_a_strip_that_settled_unlike_in_its_columns_is_not_tiled_column_for_column():
    """Column-for-column tiling holds only for a strip whose columns all settled alike; one particle of a
    lattice strip moved off its twins' displacement (as the 3D lattice's rearrangement does) is caught."""
    from fsiwave.scenes.settling import _alike_in_every_column

    strip = build_scene(load_config(overrides=LATTICE + ["tank.length=0.35", "wave.wavelength=0.35", "output.probes_x=[0.1]"])).particles
    alike = dataclasses.replace(strip, pos=strip.pos + np.array([0.0, 1e-3]) * (strip.kind == FLUID)[:, None])
    wrap = np.array([0.35, 0.0])
    assert _alike_in_every_column(strip, alike, wrap, [0], 0.025)
    unlike_pos = alike.pos.copy()
    unlike_pos[np.flatnonzero(strip.kind == FLUID)[7], 0] += 0.01 * 0.025
    assert not _alike_in_every_column(strip, dataclasses.replace(strip, pos=unlike_pos), wrap, [0], 0.025)


def test_a_settled_paddle_tank_moves_only_its_fluid():
    """A paddle tank (walls at both ends, not periodic) is settled whole."""
    paddle = ['tank.kind="paddle"', "tank.depth=0.1", "tank.length=1.5", "wave.wavelength=0.75", "sph.dx=0.025",
              "sph.threads=1", "wave.amplitude=0", "output.probes_x=[0.5]",
              "run.periods=3", "wave.ramp_periods=1", "output.fit_periods=1"]
    lattice = build_scene(load_config(overrides=paddle + ["sph.settle=false"]))
    settled = build_scene(load_config(overrides=paddle))
    assert settled.info["settle_converged"] and "settle_strip_particles" not in settled.info
    walls = lattice.particles.kind != FLUID
    np.testing.assert_array_equal(settled.particles.pos[walls], lattice.particles.pos[walls])
    rise, gain = _creep(settled, 1.0)
    assert abs(rise) < 0.005 * 0.025 and abs(gain) < 0.05


def test_a_settled_start_is_cached_by_tank_and_spacing_and_reloaded_bit_for_bit():
    first = build_scene(load_config(overrides=STILL))
    files = list(cache_dir().glob("*.npz"))
    assert len(files) == 1 and not first.info["settle_cached"]
    again = build_scene(load_config(overrides=STILL))
    assert again.info["settle_cached"]
    np.testing.assert_array_equal(again.particles.pos, first.particles.pos)
    np.testing.assert_array_equal(again.particles.rho, first.particles.rho)
    assert again.info["settle_time"] == first.info["settle_time"]
    # another spacing is another tank
    build_scene(load_config(overrides=STILL + ["sph.dx=0.02"]))
    assert len(list(cache_dir().glob("*.npz"))) == 2
    # a damaged file is not trusted: the state is computed again, to the same bits
    files[0].write_bytes(b"not an npz file")
    redone = build_scene(load_config(overrides=STILL))
    assert not redone.info["settle_cached"]
    np.testing.assert_array_equal(redone.particles.pos, first.particles.pos)


def test_the_steady_start_puts_the_linear_wave_on_the_settled_pressure():
    """In deep water the wave's Lagrangian pressure change p_dyn - rho g xi_y is small (paths are nearly
    isobars): the steady start must add it to the settled pressure, not rebuild the lattice's rho g d."""
    wave = [o for o in STILL if not o.startswith("wave.amplitude")] + ["wave.amplitude=0.002", 'wave.start="steady"']
    settled = build_scene(load_config(overrides=STILL))
    steady = build_scene(load_config(overrides=wave))
    fluid = settled.particles.kind == FLUID
    dp = steady.particles.pressure[fluid] - settled.particles.pressure[fluid]
    # the wrong answer: the lattice's hydrostatic pressure at the settled particles' heights
    wrong = -1000 * 9.81 * np.clip(settled.particles.pos[fluid, 1], -0.1, 0.0) - settled.particles.pressure[fluid]
    print(f"steady start on the settled state: max |p - p_settled| {np.max(np.abs(dp)):.3g} Pa; "
          f"rho g d would differ from it by up to {np.max(np.abs(wrong)):.3g} Pa")
    assert 0 < np.max(np.abs(dp)) < 0.25 * np.max(np.abs(wrong))
    assert np.max(np.abs(dp)) < 0.2 * 1000 * 9.81 * 0.002  # well under rho g a: nearly isobaric paths
    assert np.any(steady.particles.vel[fluid])


@pytest.mark.parametrize("interval, max_time, name", [(0.0, 1.0, "interval"), (math.nan, 1.0, "interval"),
                                                      (0.5, 0.1, "max_time")])
def test_bad_settling_times_are_refused_naming_the_argument(interval, max_time, name):
    scene = build_scene(load_config(overrides=STILL))
    with pytest.raises(ValueError, match=f"^{name}:"):
        settle_fluid(scene.particles, scene.params, interval, max_time)


def test_the_settle_key_takes_a_boolean():
    from fsiwave.scenes.config import ConfigError

    with pytest.raises(ConfigError, match="^sph.settle:"):
        load_config(overrides=STILL + ["sph.settle=1"])
