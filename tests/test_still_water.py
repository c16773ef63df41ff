"""`wave.amplitude = 0` gives still water in both tank kinds (the wavemaker stays at rest), and a body in a
3D tank sits on the tank's centreline."""

import numpy as np
import pytest

from fsiwave.motions import FlapPaddle, PedalBottom
from fsiwave.scenes import build_scene, load_config
from fsiwave.sph import Solver
from fsiwave.sph.state import FLUID


def _scene(*overrides):
    return build_scene(load_config(overrides=list(overrides)))


def _wavemaker(scene, kind):
    return next(g for g in scene.driven if isinstance(g, kind))


def test_still_pedal_tank_keeps_its_bottom_at_rest():
    scene = _scene("wave.amplitude=0", "sph.dx=0.025")
    assert scene.theory_amplitude == 0.0 and scene.target_amplitude == 0.0
    bottom = _wavemaker(scene, PedalBottom)
    for t in (0.0, 0.37, 2.1):
        pos, vel, acc = bottom.kinematics(t)
        np.testing.assert_array_equal(pos, bottom.reference_pos)
        assert not np.any(vel) and not np.any(acc)
    # the water stays still: after 200 steps speeds are far below any wave's (2 a ω ~ 0.1 m/s at a = 20 mm)
    solver = Solver(scene.particles, scene.params, driven=list(scene.driven))
    for _ in range(200):
        solver.step(solver.stable_dt())
    fluid = solver.particles.kind == FLUID
    assert np.abs(solver.particles.vel[fluid]).max() < 5e-3


def test_still_paddle_tank_keeps_its_paddle_at_rest():
    scene = _scene('tank.kind="paddle"', "tank.length=4.0", "wave.amplitude=0", "sph.dx=0.025")
    assert scene.theory.stroke == 0.0 and scene.theory_amplitude == 0.0
    paddle = _wavemaker(scene, FlapPaddle)  # the default paddle
    pos, vel, _ = paddle.kinematics(1.3)
    np.testing.assert_allclose(pos, paddle.kinematics(0.0)[0], atol=0.0)
    assert not np.any(vel)


def test_body_in_a_3d_tank_sits_on_the_centreline(tmp_path):
    from fsiwave.bodies.hullforms import box_mesh

    mesh = tmp_path / "box.stl"
    box_mesh(0.32, 0.2, 0.2).export(mesh)
    with pytest.warns(UserWarning, match="particle spacings thick"):  # 4 spacings wide at dx = 0.05 m: coarse on purpose
        # (the tank 0.7 m wide: a periodic axis holds three neighbour cells, 0.69 m at h = 2 dx)
        scene = _scene("tank.dim=3", "tank.width=0.7", 'tank.sides="periodic"', "tank.depth=0.3", "tank.length=1.0",
                       "wave.wavelength=1.0", "wave.amplitude=0", "output.probes_x=[0.25]", "sph.dx=0.05",
                       f'body.mesh="{mesh}"', "body.draft=0.1", "body.x=0.5", "body.cog=[0.0, 0.05, 0.0]",
                       'body.dofs=["heave", "roll", "pitch"]', "sph.settle=false")  # geometry only
    body = scene.driven[-1]
    assert body.x[0] == pytest.approx(0.5) and body.x[2] == pytest.approx(0.35)
    # G sits 0.05 m above the keel, the keel at the draft below the still surface
    assert body.x[1] == pytest.approx(-0.1 + 0.05, abs=1e-9)
    # the mean water level is watched away from the hull's waterline (0.34-0.66 m), where the surface is the hull
    assert len(scene.level_x) > 0 and np.all(np.abs(scene.level_x - 0.5) > 0.16)


def test_negative_amplitude_is_refused_with_its_key():
    from fsiwave.scenes.config import ConfigError

    with pytest.raises(ConfigError, match="wave.amplitude: must be >= 0"):
        load_config(overrides=["wave.amplitude=-0.01"])
