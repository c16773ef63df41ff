"""Rigid-body dynamics without fluid, driven in the solver's call order (receive_forces, then per step
step_hook -> kinematics -> receive_forces): free fall, spring-mass period, torque-free rotation
(energy and angular momentum), the DOF mask, prescribed motion and the recorder."""

import numpy as np
import pytest

from fsiwave.bodies import (BodyRecorder, ForcedOscillation, LinearSpring, RigidBody, attitude_matrix)
from fsiwave.bodies.particles import BodyParticles
from fsiwave.bodies.frames import quaternion_to_matrix

G = 9.81


def _layout(dim):
    """A few particles around the origin (body axes), enough to carry any force and moment."""
    pts = []
    for a in range(dim):
        for s in (-1.0, 1.0):
            p = np.zeros(dim)
            p[a] = 0.1 * s
            pts.append(p)
    pts.append(np.full(dim, 0.05))
    pts = np.array(pts)
    n = len(pts)
    z = np.zeros((n, dim))
    return BodyParticles(positions=pts, normals=z.copy(), layer=np.zeros(n, dtype=int), surface_vector=z.copy(),
                         surface_offset=z.copy(), dx=0.01)


def _forces_for(body, force, moment):
    """Per-particle forces (n, dim) whose resultant is ``force`` and whose moment about G is ``moment``."""
    dim = body.dim
    rp = quaternion_to_matrix(body.q)
    r = (body._local @ rp.T)
    n = r.shape[0]
    # unknowns: f (n, 3) flattened; resultant and moment rows
    a = np.zeros((6, 3 * n))
    for i in range(n):
        a[0:3, 3 * i:3 * i + 3] = np.eye(3)
        rx, ry, rz = r[i]
        a[3:6, 3 * i:3 * i + 3] = np.array([[0, -rz, ry], [rz, 0, -rx], [-ry, rx, 0]])
    rhs = np.concatenate([force, moment])
    keep = [0, 1, 5] if dim == 2 else list(range(6))
    cols = [3 * i + d for i in range(n) for d in range(dim)]
    f = np.linalg.lstsq(a[np.ix_(keep, cols)], rhs[keep], rcond=None)[0]
    return f.reshape(n, dim)


def _run(body, dt, steps, force_fn=None):
    """Drive ``body`` like the solver does; return times and the motion columns after every step."""
    zero = np.zeros((body.layout.n, body.dim))
    fluid = (lambda t, b: zero) if force_fn is None else force_fn
    t = 0.0
    body.kinematics(t)
    body.receive_forces(t, fluid(t, body))
    times, motions = [t], [body.motion()]
    for _ in range(steps):
        body.step_hook(t, dt)
        body.kinematics(t + dt)
        t += dt
        body.receive_forces(t, fluid(t, body))
        times.append(t)
        motions.append(body.motion())
    return np.array(times), np.array(motions)


def test_free_fall_is_exact_for_kick_drift_kick():
    body = RigidBody(_layout(3), cog=np.zeros(3), mass=2.0, inertia=np.eye(3), position=(0.3, 1.0, -0.2), dim=3,
                     gravity=G)
    t, m = _run(body, 1e-3, 500)
    np.testing.assert_allclose(m[:, 1], 1.0 - 0.5 * G * t ** 2, rtol=0, atol=1e-12)
    np.testing.assert_allclose(m[:, 0], 0.3, atol=1e-15)
    assert body.v[1] == pytest.approx(-G * t[-1], rel=1e-12)


def test_held_body_stays_put_then_falls_freely_from_its_release():
    """release_time: held at rest (zero velocity and acceleration seen by the fluid) until then, then the
    exact free fall from rest, starting at the first step that begins at or after the release."""
    dt, release = 1e-3, 0.2
    body = RigidBody(_layout(2), cog=np.zeros(2), mass=2.0, inertia=np.eye(3), position=(0.3, 1.0), dim=2,
                     gravity=G, release_time=release)
    t, m = _run(body, dt, 500)
    held = t <= release + 1e-12
    assert np.all(m[held, 1] == 1.0)
    t0 = t[np.flatnonzero(held)[-1]]
    np.testing.assert_allclose(m[~held, 1], 1.0 - 0.5 * G * (t[~held] - t0) ** 2, rtol=0, atol=1e-12)
    early = RigidBody(_layout(2), cog=np.zeros(2), mass=2.0, inertia=np.eye(3), position=(0.3, 1.0), dim=2,
                      gravity=G, release_time=release)
    _run(early, dt, 100)
    _, vel, acc = early.kinematics(early.t)
    assert np.all(vel == 0.0) and np.all(acc == 0.0)
    with pytest.raises(ValueError, match="release_time"):
        RigidBody(_layout(2), cog=np.zeros(2), mass=2.0, inertia=np.eye(3), position=(0.3, 1.0), dim=2,
                  release_time=-1.0)


def test_spring_mass_heave_period():
    mass, k = 3.0, 120.0
    body = RigidBody(_layout(2), cog=np.zeros(2), mass=mass, inertia=np.eye(3), position=(0.0, 0.0), dim=2,
                     dofs=("heave",), springs=[LinearSpring("heave", k, rest=-0.05)], gravity=0.0)
    period = 2 * np.pi * np.sqrt(mass / k)
    t, m = _run(body, period / 200, 2000)
    y = m[:, 1] + 0.05  # oscillation about the spring's rest point, amplitude 0.05
    up = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    crossings = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
    measured = np.mean(np.diff(crossings))
    assert measured == pytest.approx(period, rel=1e-3)
    assert np.max(np.abs(y)) == pytest.approx(0.05, rel=1e-3)


def test_gravity_on_spring_settles_at_static_deflection_with_damping():
    mass, k, c = 2.0, 200.0, 8.0
    body = RigidBody(_layout(2), cog=np.zeros(2), mass=mass, inertia=np.eye(3), position=(0.0, 0.0), dim=2,
                     dofs=("heave",), springs=[LinearSpring("heave", k, damping=c)], gravity=G)
    t, m = _run(body, 2e-3, 2500)
    assert m[-1, 1] == pytest.approx(-mass * G / k, rel=1e-4)


def test_torque_free_rotation_conserves_energy_and_angular_momentum():
    inertia_principal = np.diag([0.2, 0.5, 0.9])
    tilt = attitude_matrix(0.3, -0.4, 0.7)  # body axes not principal: the tensor has products of inertia
    inertia = tilt @ inertia_principal @ tilt.T
    body = RigidBody(_layout(3), cog=np.zeros(3), mass=1.0, inertia=inertia, position=(0.0, 0.0, 0.0), dim=3,
                     gravity=0.0)
    omega0 = np.array([1.0, 3.0, 0.4])  # near the unstable intermediate axis: a tumbling motion
    body.L = body.inertia_tank @ omega0
    body.omega = omega0.copy()
    e0 = body.kinetic_energy()
    l0 = body.L.copy()
    energies, momenta = [], []

    def watch(t, b):
        energies.append(b.kinetic_energy())
        momenta.append(b.inertia_tank @ b.omega)
        return np.zeros((b.layout.n, 3))

    _run(body, 4e-3, 2500, watch)
    energies = np.array(energies)
    momenta = np.array(momenta)
    assert np.max(np.abs(energies - e0)) < 2e-5 * e0  # measured 2.1e-6
    assert np.max(np.abs(momenta - l0)) < 1e-9 * np.linalg.norm(l0)
    # the body really tumbled (the attitude changed by more than a right angle)
    assert np.max(np.abs(body.rotation - np.eye(3))) > 0.5


def test_dof_mask_blocks_constrained_motions():
    body = RigidBody(_layout(3), cog=np.zeros(3), mass=2.0, inertia=np.diag([0.3, 0.4, 0.5]),
                     position=(0.0, 0.0, 0.0), dim=3, dofs=("heave", "pitch"), gravity=G)
    force, moment = np.array([1.0, 30.0, -2.0]), np.array([0.5, -0.7, 0.2])
    t, m = _run(body, 1e-3, 300, lambda t, b: _forces_for(b, force, moment))
    np.testing.assert_allclose(m[:, [0, 2, 3, 5]], 0.0, atol=1e-14)
    np.testing.assert_allclose(m[:, 1], 0.5 * (force[1] / 2.0 - G) * t ** 2, rtol=1e-9, atol=1e-14)
    # pitch about the fixed z axis: theta = M_z t^2 / (2 I_zz)
    np.testing.assert_allclose(m[:, 4], 0.5 * moment[2] / 0.5 * t ** 2, rtol=1e-9, atol=1e-14)


def test_2d_pitch_under_constant_moment():
    body = RigidBody(_layout(2), cog=np.zeros(2), mass=2.0, inertia=np.diag([0.0, 0.0, 0.25]),
                     position=(0.0, 0.0), dim=2, dofs=("surge", "heave", "pitch"), gravity=0.0)
    moment = np.array([0.0, 0.0, 0.1])
    t, m = _run(body, 1e-3, 400, lambda t, b: _forces_for(b, np.zeros(3), moment))
    np.testing.assert_allclose(m[:, 4], 0.5 * 0.1 / 0.25 * t ** 2, rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(m[:, :2], 0.0, atol=1e-12)


def test_2d_body_rejects_3d_dofs():
    with pytest.raises(ValueError, match="dofs"):
        RigidBody(_layout(2), cog=np.zeros(2), mass=1.0, inertia=np.eye(3), position=(0, 0), dim=2, dofs=("roll",))


def test_prescribed_oscillation_kinematics_and_recorder():
    motion = ForcedOscillation("heave", amplitude=0.01, omega=6.0, ramp_periods=1.0)
    body = RigidBody(_layout(2), cog=np.zeros(2), mass=1.0, inertia=np.eye(3), position=(0.5, -0.1), dim=2,
                     prescribed=motion)
    body.recorder = BodyRecorder(every=2)
    t = 3.0  # after the ramp
    pos, vel, acc = body.kinematics(t)
    np.testing.assert_allclose(pos[:, 1], body._local[:, 1] - 0.1 + 0.01 * np.sin(6.0 * t), atol=1e-14)
    np.testing.assert_allclose(vel[:, 1], 0.06 * np.cos(6.0 * t), atol=1e-14)
    np.testing.assert_allclose(acc[:, 1], -0.36 * np.sin(6.0 * t), atol=1e-14)
    # during the ramp the velocity is the derivative of the displacement
    eps = 1e-6
    d = [ForcedOscillation("heave", 0.01, 6.0, ramp_periods=1.0)(s)[0][1] for s in (0.3 - eps, 0.3 + eps)]
    assert motion(0.3)[1][1] == pytest.approx((d[1] - d[0]) / (2 * eps), rel=1e-6)
    for k in range(4):
        body.kinematics(0.1 * k)
        body.receive_forces(0.1 * k, np.ones((body.layout.n, 2)))
    arrays = body.recorder.arrays()
    assert arrays["time"].tolist() == pytest.approx([0.0, 0.2])
    assert arrays["motion"].shape == (2, 6) and arrays["fluid_force"].shape == (2, 3)
    np.testing.assert_allclose(arrays["fluid_force"][0], [body.layout.n, body.layout.n, 0.0])
    assert BodyRecorder.columns()["motion"] == ("x", "y", "z", "roll", "pitch", "yaw")


def test_state_round_trip_continues_identically():
    def make():
        return RigidBody(_layout(3), cog=np.zeros(3), mass=1.5, inertia=np.diag([0.2, 0.3, 0.4]),
                         position=(0.0, 0.0, 0.0), dim=3, springs=[LinearSpring("roll", 2.0, 0.1)], gravity=G)

    a = make()
    a.L = np.array([0.1, 0.2, -0.1])
    a.omega = np.linalg.solve(a.inertia_tank, a.L)
    _run(a, 1e-3, 50)
    saved = a.state_dict()
    b = make()
    b.load_state_dict(saved)
    zero = np.zeros((a.layout.n, 3))
    b.receive_forces(b.t, zero)
    for body in (a, b):
        t = body.t
        for _ in range(20):
            body.step_hook(t, 1e-3)
            body.kinematics(t + 1e-3)
            t += 1e-3
            body.receive_forces(t, zero)
    np.testing.assert_allclose(a.motion(), b.motion(), rtol=0, atol=1e-15)
