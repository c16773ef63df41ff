"""The 3D linear reference (Capytaine: the ``[bem]`` extra, also in ``[test]``) against independent references: the
closed-form hydrostatic stiffness of a box, the long-wave limit of a free hull, and the caller's frequency
order (the comparison of a long prism with the 2D section solver is experiments/theory/bem3d_reference.py).
Skipped when Capytaine is not installed."""

import math

import numpy as np
import pytest

pytest.importorskip("capytaine")

from fsiwave.bodies.hullforms import box_mesh  # noqa: E402
from fsiwave.theory.bem3d import TANK_MODES, hull_rao  # noqa: E402

RHO, G = 1000.0, 9.81


def _box(length, height, width, draft):
    """A box along x (length), y up (height), z across (width), floating at ``draft``."""
    return box_mesh(length, width, height).apply_translation((0.0, -draft, 0.0))


def test_hydrostatic_stiffness_is_the_box_closed_form_in_tank_modes():
    # box 0.32 x 0.2 x 0.2 m, draft 0.1, G at the centre of buoyancy: C_heave = ρ g L W,
    # C_roll = ρ g L W³/12 (about x), C_pitch = ρ g W L³/12 (about z) — a swapped axis would show at once
    length, width, draft = 0.32, 0.2, 0.1
    mass = RHO * length * width * draft
    result = hull_rao(_box(length, 0.2, width, draft), [6.0], 0.3, mass, (0.0, -draft / 2, 0.0),
                      np.diag([0.02, 0.06, 0.05]), dofs=("heave", "roll", "pitch"), panel_size=0.04)
    c = np.diag(result.stiffness)
    assert c[TANK_MODES.index("heave")] == pytest.approx(RHO * G * length * width, rel=1e-3)
    assert c[TANK_MODES.index("roll")] == pytest.approx(RHO * G * length * width ** 3 / 12, rel=1e-2)
    assert c[TANK_MODES.index("pitch")] == pytest.approx(RHO * G * width * length ** 3 / 12, rel=1e-2)
    assert result.free == ("heave", "roll", "pitch")
    assert np.all(result.rao[:, [0, 2, 5]] == 0)  # held modes


def test_free_hull_follows_a_long_wave():
    # λ = 12 m against a 0.32 m box: heave → a, pitch → the wave slope k a (phases those of the wave)
    length, width, draft, depth = 0.32, 0.2, 0.1, 0.3
    mass = RHO * length * width * draft
    k = 2 * math.pi / 12.0
    omega = math.sqrt(G * k * math.tanh(k * depth))
    inertia = np.diag([mass * (0.2 ** 2 + width ** 2) / 12, mass * (length ** 2 + width ** 2) / 12,
                       mass * (length ** 2 + 0.2 ** 2) / 12])
    result = hull_rao(_box(length, 0.2, width, draft), [omega], depth, mass, (0.0, -draft / 2, 0.0), inertia,
                      panel_size=0.04)
    assert result.heave_rao[0] == pytest.approx(1.0, abs=0.02)
    assert result.pitch_rao_per_ka[0] == pytest.approx(1.0, abs=0.05)
    # heave in phase with the crest at G; pitch (+x end up) a quarter period ahead: θ = Re(i k a e^{-iωt})
    assert abs(np.angle(result.rao[0, 1])) < 0.05
    assert np.angle(result.rao[0, 4] / (1j * k)) == pytest.approx(0.0, abs=0.1)


def test_results_follow_the_callers_frequency_order():
    # the solver sorts its frequencies; every array must still be in the order asked for
    box = _box(0.32, 0.2, 0.2, 0.1)
    args = (0.3, 6.4, (0.0, -0.05, 0.0), np.diag([0.02, 0.06, 0.05]))
    up = hull_rao(box, [5.0, 8.0], *args, dofs=("heave",), panel_size=0.05)
    down = hull_rao(box, [8.0, 5.0], *args, dofs=("heave",), panel_size=0.05)
    # The panel solver does not repeat itself to round-off (threaded linear algebra): measured run to run,
    # the heave RAO at 8 rad/s, near the heave resonance, moves between repeated calls by 4e-7 to about
    # 1e-4 of its value. A swapped order would be off by the 53 % between the two frequencies' RAOs.
    assert np.allclose(down.rao[::-1], up.rao, rtol=1e-3)
    assert np.allclose(down.added_mass[::-1], up.added_mass, rtol=1e-3)
    assert down.heave_rao[1] == pytest.approx(up.heave_rao[0], rel=1e-3) and down.k[0] > down.k[1]


def test_rao_sweep_reference_of_a_3d_scene_body_floats_it_and_follows_a_long_wave(tmp_path):
    # The `fsiwave rao` path in 3D: the scene's body, placed as it floats (Archimedes: draft m / (ρ L W)),
    # and the reference rows from it, which in a 12 m wave follow the surface (heave → a, pitch → k a, as
    # the plain hull_rao check above).
    from fsiwave.rao import reference_points
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.scenes.body import body_reference_inputs

    mesh_path = tmp_path / "box.stl"
    box_mesh(0.24, 0.24, 0.3).export(mesh_path)  # the default panels: a sixth of the draft
    config = load_config(overrides=[
        "tank.kind=pedal", "tank.dim=3", "tank.length=1.0", "tank.width=0.52", "tank.depth=0.3",
        "wave.wavelength=1.0", "sph.dx=0.02", f"body.mesh='{mesh_path.as_posix()}'", "body.draft=0.15",
        "body.cog=[0.0, 0.05, 0.0]", "body.x=0.5", "body.dofs=['surge', 'heave', 'pitch']",
        "body.spring={surge = 15.0}", "output.probes_x=[0.25]", "sph.settle=false"])
    inputs = body_reference_inputs(build_scene(config))
    # level box of mass ρ L W T: keel at y = -T, centred on (x, W_tank / 2)
    assert inputs["mass"] == pytest.approx(RHO * 0.24 * 0.24 * 0.15, rel=1e-6)
    np.testing.assert_allclose(inputs["mesh"].bounds, [[0.38, -0.15, 0.14], [0.62, 0.15, 0.38]], atol=1e-6)
    np.testing.assert_allclose(inputs["cog"], (0.5, -0.1, 0.26), atol=1e-9)
    assert inputs["springs"] == {"surge": 15.0} and inputs["dofs"] == ("surge", "heave", "pitch")
    inputs["springs"] = {}  # moored, the hull would not follow a wave this long (the spring's period is 4.8 s)
    inputs["mesh"].apply_translation(-inputs["cog"] * np.array([1.0, 0.0, 1.0]))
    inputs["cog"] = inputs["cog"] * np.array([0.0, 1.0, 0.0])
    k = 2 * math.pi / 12.0
    omega = math.sqrt(G * k * math.tanh(k * 0.3))
    (point,) = reference_points(inputs, [omega], 0.3, "airy", "bem3d")
    assert point.method == "bem3d" and point.wavelength == pytest.approx(12.0, rel=1e-6)
    assert point.heave_amplitude == pytest.approx(1.0, abs=0.02)
    assert point.pitch_amplitude == pytest.approx(1.0, abs=0.05)
    assert point.pitch_phase == pytest.approx(90.0, abs=6.0)
    with pytest.raises(ValueError, match="incident: the 3D reference has the finite-depth"):
        reference_points(inputs, [omega], 0.3, "deep", "bem3d")
