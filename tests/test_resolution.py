"""The spacing a scene derives when ``sph.dx`` is not given (fsiwave.scenes.resolution)."""

import math

import pytest

from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.resolution import PER_DEPTH, PER_DRAFT, PER_WAVELENGTH, PER_WAVELENGTH_RAO

PEDAL = "[tank]\ndepth = 0.2\nlength = {L}\n[wave]\nwavelength = {lam}\namplitude = 0.01\n[output]\nprobes_x = [0.1]\n"


def _whole(size, dx):
    return abs(size / dx - round(size / dx)) < 1e-6 * size / dx


@pytest.mark.parametrize("lam, depth", [(1.0, 0.2), (1.05, 0.3), (2.0, 0.1), (0.9, 0.45)])
def test_a_derived_spacing_meets_every_rule_and_fills_the_tank_with_whole_spacings(lam, depth):
    config = load_config(text=PEDAL.format(L=lam, lam=lam).replace("depth = 0.2", f"depth = {depth}"))
    dx = config.sph.dx
    assert dx <= lam / PER_WAVELENGTH * (1 + 1e-12) and dx <= depth / PER_DEPTH * (1 + 1e-12)
    assert _whole(depth, dx) and _whole(lam, dx)
    # the largest such spacing: the next coarser one that divides the depth breaks a rule or the periodic length
    coarser = depth / (round(depth / dx) - 1)
    assert coarser > min(lam / PER_WAVELENGTH, depth / PER_DEPTH) or not _whole(lam, coarser)


def test_a_given_spacing_wins_and_the_summary_says_when_one_was_derived():
    # settle = false: the test reads the configuration and the summary, not the settled fluid
    given = load_config(text=PEDAL.format(L=1.0, lam=1.0) + "[sph]\ndx = 0.02\nsettle = false\n")
    assert given.sph.dx == 0.02
    assert "derived" not in build_scene(given).summary()
    derived = load_config(text=PEDAL.format(L=1.0, lam=1.0) + "[sph]\nsettle = false\n")
    assert derived.sph.dx == pytest.approx(1.0 / PER_WAVELENGTH)
    summary = build_scene(derived).summary()
    assert f"dx = {derived.sph.dx:g} m" in summary and "dx derived from 160 spacings per wavelength" in summary
    assert "expected the pedal wave within 2.4 %" in summary


def test_a_floating_body_sets_the_spacing_by_its_draft_and_an_rao_sweep_by_its_shortest_wave(tmp_path):
    from fsiwave.bodies.hullforms import box_mesh

    mesh = tmp_path / "box.stl"
    box_mesh(0.3, 0.16, 0.2).export(mesh)
    base = (f'[tank]\ndepth = 0.3\nlength = 4.0\n[wave]\nwavelength = 1.0\n[body]\nmesh = "{mesh.as_posix()}"\n'
            "draft = 0.08\ncog = [0.0, 0.05]\n[sweep]\nwavelengths = [0.9, 1.2, 1.5]\n[output]\nprobes_x = [0.1]\n")
    sweep = load_config(text=base, sweep_base=True)
    # draft / 5 = 16 mm against 0.9 m / 40 = 22.5 mm: the draft decides; 0.3 m / 19 spacings
    assert sweep.sph.dx == pytest.approx(0.3 / math.ceil(0.3 / (0.08 / PER_DRAFT)))
    assert 0.9 / PER_WAVELENGTH_RAO > 0.08 / PER_DRAFT
    short = load_config(text=base.replace("[0.9, 1.2, 1.5]", "[0.4, 1.2]"), sweep_base=True)
    assert short.sph.dx == pytest.approx(0.3 / math.ceil(0.3 / (0.4 / PER_WAVELENGTH_RAO)))  # the wave decides


def test_no_spacing_that_fills_the_tank_is_refused_naming_the_key():
    from fsiwave.scenes import ConfigError

    with pytest.raises(ConfigError, match=r"sph.dx: not given, and no spacing .* give sph.dx"):
        load_config(text=PEDAL.format(L=0.7071, lam=0.7071))
