"""Bodies coupled to the SPH solver on reduced 2D still-water tanks (full versions: experiments/bodies/).

References: a body released at its equilibrium stays there (hydrostatic balance);
a fixed submerged body feels the time-averaged vertical force ρ g V (Archimedes);
the solver's call order drives the body's kick-drift-kick consistently.

The tanks are :mod:`fsiwave.scenes.body_tanks` at the library's numerical defaults (h = 2 dx, α = 0.002, a
no-slip bed and a free-slip hull) unless a test says otherwise; see docs/bodies.md for the long-run numbers.
"""

import math

import numpy as np
import pytest

from fsiwave.scenes.body_tanks import box_polygon, still_tank, submerged_tank
from fsiwave.simulation import run_body as run

pytestmark = pytest.mark.slow

DX = 0.02


def test_archimedes_on_a_fixed_submerged_box():
    """At h = 2 dx and dx = 0.01 m (box 20 x 10 spacings, thicker than two kernel supports). At dx = 0.02 m the
    box is 5 spacings thick: at h = 2 dx its inner particles see the fluid on both sides (+8 %), at
    h = 1.3 dx the collapsing lattice gives +1.5 % (experiments/bodies/body_archimedes.py, docs/bodies.md)."""
    breadth, height = 0.2, 0.1
    poly = box_polygon(breadth, height) - np.array([0.0, height / 2])
    particles, params, body = submerged_tank(poly, centre=(0.6, -0.15), dx=0.01, length=1.2, depth=0.3)
    # averaged over 0.5-1.0 s, after the start-up pressure waves have died down
    t, motion, force, solver = run(particles, params, body, 1.0, every=5)
    late = t > 0.5
    buoyancy = 1000.0 * 9.81 * breadth * height
    assert np.mean(force[late, 1]) == pytest.approx(buoyancy, rel=0.01)
    assert abs(np.mean(force[late, 0])) < 0.01 * buoyancy
    np.testing.assert_allclose(motion[:, :2], [[0.6, -0.15]] * len(t), atol=1e-15)


def test_box_released_at_equilibrium_stays_there_for_3_s():
    """Released level at its draft, the box stays within 1 % of its draft and 0.2° for 3 s and the pairwise
    fluid force carries its weight within 1 %."""
    draft = 0.1
    particles, params, body = still_tank(box_polygon(0.32, 0.2), dx=DX, length=1.2, depth=0.3, draft=draft,
                                         cog=(0.0, 0.06), dofs=("heave", "pitch"))
    t, motion, force, solver = run(particles, params, body, 3.0, every=20)
    heave = motion[:, 1] - body.hydrostatics.cog_position[1]
    assert np.max(np.abs(heave)) < 0.01 * draft
    assert np.max(np.degrees(np.abs(motion[:, 4]))) < 0.2
    assert np.mean(force[t > 0.2, 1]) == pytest.approx(body.mass * 9.81, rel=0.01)


def test_heave_free_decay_period_matches_linear_theory():
    """A box released 20 % too deep (h = 2 dx, dx = 0.02 m, 6 m tank so that the start-up waves do not come
    back round the periodic tank during the first cycle and a half): the zero crossings give the damped
    period of the linear heave equation with bem2d's added mass and damping within 5 % (measured −0.8 %),
    and the motion decays (experiments/bodies/body_heave_decay.py)."""
    from fsiwave.analysis.harmonics import zero_crossing_period
    from fsiwave.studies.heave_decay import heave_decay_estimate

    BEAM, HEIGHT, DRAFT, DEPTH = 0.32, 0.2, 0.1, 0.4

    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=DX, length=6.0, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, HEIGHT / 2), dofs=("heave",), heave_offset=-0.2 * DRAFT)
    t, motion, force, solver = run(particles, params, body, 1.35, every=5)
    y = motion[:, 1] - body.hydrostatics.cog_position[1]
    period, crossings = zero_crossing_period(t, y)
    assert len(crossings) == 3  # up, down, up within 1.35 s
    assert period == pytest.approx(heave_decay_estimate(BEAM, DRAFT, HEIGHT, DEPTH)["period_d"], rel=0.05)
    # each half-cycle's extreme is smaller than the one before, starting from the 20 % release offset
    first = np.abs(y[(t > crossings[0]) & (t < crossings[1])]).max()
    second = np.abs(y[(t > crossings[1]) & (t < crossings[2])]).max()
    assert second < first < 0.2 * DRAFT


def test_free_slip_hull_radiates_like_linear_theory(tmp_path):
    """Forced heave (5 mm at ω = 6.7 rad/s, 3 periods) of the 0.32 × 0.2 m box, draft 0.1 m, in 0.4 m of
    water at h = 2 dx: with a free-slip hull the heave added mass and radiation damping are those of the
    2D potential-flow solver (measured +3.2 % and +2.8 %, docs/bodies.md); a no-slip hull's viscous layer
    adds 23 % to the damping at α = 0.01, which is why `body.slip` exists."""
    from fsiwave.studies.radiation import forced_radiation

    result = forced_radiation(6.7, dx=DX, slip="free-slip")
    assert abs(result["sph_A33"] / result["bem_A33"] - 1) < 0.06, result
    assert abs(result["sph_B33"] / result["bem_B33"] - 1) < 0.06, result


def test_3d_lattice_box_held_at_its_draft_carries_its_weight(tmp_path):
    """3D box 0.32 x 0.2 x 0.2 m at its 0.1 m draft, held, dx = 0.02 m, h = 2 dx: over the first steps the
    pairwise fluid force is the weight (0.996 measured). The lattice hull particles have the volume dx^3
    their mass assumes (a dart-thrown surface sampling carries 0.956 of the weight here, 0.93 after settling in
    experiments/bodies/body_equilibrium_3d.py; docs/bodies.md)."""
    from fsiwave.bodies.hullforms import box_mesh
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.sph import Solver

    mesh = tmp_path / "box.stl"
    box_mesh(0.32, 0.2, 0.2).export(mesh)
    # the box's faces halfway between fluid lattice nodes (a whole number of spacings from the tank's edges)
    scene = build_scene(load_config(overrides=[
        "tank.dim=3", "tank.width=0.36", 'tank.sides="periodic"', "tank.depth=0.3", "tank.length=0.64",
        "wave.wavelength=0.64", "wave.amplitude=0", "output.probes_x=[0.1]", f"sph.dx={DX}",
        f'body.mesh="{mesh.as_posix()}"', "body.draft=0.1", "body.x=0.32", "body.cog=[0.0, 0.05, 0.0]",
        'body.dofs=["heave"]', "body.release=1.0",
        "sph.settle=false"]))  # the hull's lattice against the lattice fluid it was carved from
    body = scene.driven[-1]
    solver = Solver(scene.particles, scene.params, driven=list(scene.driven))
    solver.advance(0.005)
    force = body.recorder.arrays()["fluid_force"]  # from the initial state on
    assert len(force) >= 3
    assert np.mean(force[:, 1]) == pytest.approx(body.mass * 9.81, rel=0.01)


def test_a_simulation_records_the_surface_pressure_integral_beside_the_pairwise_force(tmp_path):
    """2D box at its 0.1 m draft in a still pedal tank, run through Simulation: both force histories of the
    /body/ group carry the weight (the pressure integral −Σ p_s S of the layer-0 particles to 2 %)."""
    import h5py

    from fsiwave.bodies.hullforms import box_mesh
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.simulation import Simulation

    mesh = tmp_path / "box.stl"
    box_mesh(0.32, 0.2, 0.2).export(mesh)
    scene = build_scene(load_config(overrides=[
        "tank.length=1.0", "tank.depth=0.3", "wave.wavelength=1.0", "wave.amplitude=0", f"sph.dx={DX}",
        "sph.h_factor=2.0", f'body.mesh="{mesh.as_posix()}"', "body.draft=0.1", "body.x=0.5",
        "body.cog=[0.0, 0.05]", 'body.dofs=["heave"]', "run.periods=1", "output.fit_periods=1",
        "output.probes_x=[0.1]", "wave.ramp_periods=0"]))
    body = scene.driven[-1]
    Simulation(scene, out_path=tmp_path / "run.h5", progress=False).run()
    with h5py.File(tmp_path / "run.h5") as f:
        t = f["body/time"][:]
        pairwise, integral = f["body/fluid_force"][:, 1], f["body/pressure_force"][:, 1]
    late = t > 0.2
    weight = body.mass * 9.81
    assert np.all(np.isfinite(integral))
    assert np.mean(pairwise[late]) == pytest.approx(weight, rel=0.02)
    assert np.mean(integral[late]) == pytest.approx(weight, rel=0.02)


def test_settling_damps_only_while_the_body_is_held(tmp_path):
    """``body.settle``: a SettlingDamping group before the body (whose particles keep its index as group
    code) that ends at ``body.release``; the held box still carries its weight (the damping acts on
    velocities only), and once the box is free the damping has stopped."""
    from fsiwave.bodies.hullforms import box_mesh
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.sph import BODY, Solver
    from fsiwave.sph.damping import SettlingDamping

    mesh = tmp_path / "box.stl"
    box_mesh(0.32, 0.2, 0.2).export(mesh)
    scene = build_scene(load_config(overrides=[
        "tank.depth=0.3", "tank.length=1.2", "wave.wavelength=1.2", "wave.amplitude=0", "output.probes_x=[0.1]",
        f"sph.dx={DX}", f'body.mesh="{mesh.as_posix()}"', "body.draft=0.1", "body.x=0.6",
        "body.cog=[0.0, 0.06]", 'body.dofs=["heave", "pitch"]', "body.release=0.02", "body.settle=40",
        "sph.settle=false"]))  # the hull carved from the lattice whose hydrostatic pressure it was placed in
    settle, body = scene.driven[-2], scene.driven[-1]
    assert isinstance(settle, SettlingDamping) and (settle.sigma, settle.until) == (40.0, 0.02)
    assert set(scene.particles.group[scene.particles.kind == BODY].tolist()) == {len(scene.driven) - 1}
    solver = Solver(scene.particles, scene.params, driven=list(scene.driven))
    solver.advance(0.02)
    force = body.recorder.arrays()["fluid_force"]
    assert np.mean(force[:, 1]) == pytest.approx(body.mass * 9.81, rel=0.02)
    assert np.all(body.recorder.arrays()["motion"][:, 1] == body.recorder.arrays()["motion"][0, 1])  # held
    v = solver.particles.vel.copy()
    settle.fluid_hook(0.021, 1e-3, solver.particles.pos, v, solver.particles.kind)
    np.testing.assert_array_equal(v, solver.particles.vel)  # after the release the hook leaves the fluid alone


def test_box_three_spacings_above_the_bed_lets_no_particle_through():
    """A 2D box released trimmed 2° from its equilibrium with three spacings of water under its keel
    (h = 2 dx, 0.16 m deep; scenes accept 1.25 h = 2.5 spacings or more): over 2 s no fluid particle goes below
    the bed's surface, the hull keeps clear of the bed and its heave stays within a spacing (measured:
    +1.0 / -0.2 mm). With two spacings the same box sinks onto the bed and through it (1.15 s)."""
    from fsiwave.sph import FLUID

    depth = 0.16
    particles, params, body = still_tank(box_polygon(0.32, 0.2), dx=DX, length=1.2, depth=depth, draft=0.1,
                                         cog=(0.0, 0.06), dofs=("heave", "pitch"), pitch_offset=math.radians(2.0))
    lowest = []

    def watch(solver):
        if solver.n_steps % 20 == 0:
            lowest.append(float(solver.x[solver.kind == FLUID, 1].min()))

    t, motion, force, solver = run(particles, params, body, 2.0, every=20, callback=watch)
    assert solver.t == pytest.approx(2.0)
    assert min(lowest) > -depth  # the bed's surface: its first particle row sits dx/2 below it
    hull = solver.particles.pos[body.indices]
    assert hull[:, 1].min() > -depth + DX  # the hull's outer particles, dx/2 inside its surface
    heave = motion[:, 1] - body.hydrostatics.cog_position[1]
    assert np.max(np.abs(heave)) < DX


def test_a_keel_too_close_to_the_bed_is_refused(tmp_path):
    """Scenes refuse a hull with less than 1.25 h of water under its keel, naming body.draft."""
    from fsiwave.bodies.hullforms import box_mesh
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.scenes.config import ConfigError

    mesh = tmp_path / "box.stl"
    box_mesh(0.32, 0.2, 0.2).export(mesh)
    base = ["tank.length=1.2", "wave.wavelength=1.2", "wave.amplitude=0", "output.probes_x=[0.1]", f"sph.dx={DX}",
            f'body.mesh="{mesh.as_posix()}"', "body.draft=0.1", "body.x=0.6", "body.cog=[0.0, 0.06]"]
    with pytest.raises(ConfigError, match=r"body.draft: the keel is 2 spacings above the bed; at sph.h_factor = 2 "
                                          r"the hull needs 2.5 spacings"):
        build_scene(load_config(overrides=base + ["tank.depth=0.14", "sph.h_factor=2.0"]))
    assert build_scene(load_config(overrides=base + ["tank.depth=0.16", "sph.h_factor=2.0"])).info["body_particles"] > 0
    assert build_scene(load_config(overrides=base + ["tank.depth=0.14", "sph.h_factor=1.3"])).info["body_particles"] > 0
