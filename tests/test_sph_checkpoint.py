"""Checkpoint/restart reproduces an uninterrupted run; a free rigid piston exercises the body protocol."""

import numpy as np

from fsiwave.sph import BODY, FLUID, MOVING, WALL, Solver
from test_sph_helpers import channel


class FreePiston:
    """A rigid piston of mass M (kg per metre) free to move along x, integrated by the leapfrog that the
    solver's call order supports: the force at t arrives via receive_forces, step_hook(t, dt) completes
    the previous half kick, kicks half a step and drifts."""

    def __init__(self, indices, reference_pos, mass, u0):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.M = mass
        self.x = 0.0
        self.v = u0      # velocity at mid-step after step_hook; synchronised value via velocity()
        self.F = 0.0
        self.dt_prev = 0.0

    def receive_forces(self, t, forces):
        self.F = float(forces[:, 0].sum())

    def step_hook(self, t, dt):
        self.v += 0.5 * (self.dt_prev + dt) * self.F / self.M
        self.x += dt * self.v
        self.dt_prev = dt

    def velocity(self):
        return self.v + 0.5 * self.dt_prev * self.F / self.M

    def kinematics(self, t):
        pos = self.reference_pos.copy()
        pos[:, 0] += self.x
        vel = np.zeros_like(pos)
        vel[:, 0] = self.v
        return pos, vel, np.zeros_like(pos)

    def state_dict(self):
        return dict(x=self.x, v=self.v, F=self.F, dt_prev=self.dt_prev)

    def load_state_dict(self, d):
        self.x, self.v, self.F, self.dt_prev = (float(d[k]) for k in ("x", "v", "F", "dt_prev"))


class RecordingWall:
    """Fixed boundary particles that record the fluid force on them (the impulse they take)."""

    def __init__(self, indices, reference_pos):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.history = []

    def kinematics(self, t):
        z = np.zeros_like(self.reference_pos)
        return self.reference_pos.copy(), z, z.copy()

    def receive_forces(self, t, forces):
        self.history.append((t, forces.sum(axis=0)))

    def impulse(self):
        t = np.array([h[0] for h in self.history])
        f = np.array([h[1] for h in self.history])
        return np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t)[:, None], axis=0)


def build(u0=0.3, mass=50.0):
    parts, prm, pidx = channel(0.6, 0.1, 0.01, 20.0, periodic=False, eos="tait", alpha=0.05, threads=1)
    parts.kind[pidx] = BODY
    body = FreePiston(pidx, parts.pos[pidx], mass, u0)
    return parts, prm, body


def test_restart_reproduces_the_uninterrupted_run(tmp_path):
    n = 200
    parts, prm, body = build()
    a = Solver(parts, prm, driven=[body])
    for _ in range(n):
        a.step()
    parts, prm, body_b = build()
    b = Solver(parts, prm, driven=[body_b])
    for _ in range(n // 2):
        b.step()
    ck = tmp_path / "run.ckpt.h5"
    b.save_checkpoint(ck)
    del b
    parts, prm, body_c = build(u0=0.0)  # a fresh object: its state must come from the checkpoint
    c = Solver.from_checkpoint(ck, driven=[body_c])
    assert c.n_steps == n // 2
    for _ in range(n - n // 2):
        c.step()
    assert c.t == a.t and c.n_steps == a.n_steps
    pa, pc = a.particles, c.particles
    for name in ("pos", "vel", "rho", "pressure"):
        np.testing.assert_array_equal(getattr(pa, name), getattr(pc, name), err_msg=name)
    assert body_c.x == body.x and body_c.v == body.v
    assert c.energy()["wall_work"] == a.energy()["wall_work"]
    assert a.nbl.n_builds > 1  # the run crossed neighbour-list rebuilds (permutations)


def test_free_piston_and_fluid_conserve_momentum():
    """Body, fluid and walls exchange momentum through the pairwise forces only: M v + sum m v plus the
    impulse taken by the fixed walls is constant (to the time-integration error of the impulse)."""
    parts, prm, body = build(u0=0.3, mass=50.0)
    walls_idx = np.flatnonzero(parts.kind == WALL)
    parts.kind[walls_idx] = MOVING
    walls = RecordingWall(walls_idx, parts.pos[walls_idx])
    s = Solver(parts, prm, driven=[body, walls])
    p0 = body.M * body.velocity()
    assert s.energy()["kinetic"] == 0.0
    s.advance(0.02)
    P = s.particles
    f = P.kind == FLUID
    fluid = float((P.mass[f] * P.vel[f, 0]).sum())
    total = body.M * body.velocity() + fluid + walls.impulse()[0]
    assert body.velocity() < 0.3 * 0.95  # the water brakes the piston
    assert abs(total / p0 - 1) < 1e-3, (total, p0, fluid, walls.impulse())
    # the work the fluid received is the kinetic energy the piston lost, and at most that is stored in
    # the water (kinetic + elastic); the rest was dissipated by the artificial viscosity
    e = s.energy()
    lost = 0.5 * body.M * (0.3**2 - body.velocity() ** 2)
    assert abs(e["wall_work"] / lost - 1) < 0.02, (e["wall_work"], lost)
    gained = e["kinetic"] + e["elastic"]
    assert 0.5 * lost < gained <= e["wall_work"]


def test_killed_run_resumes_from_its_periodic_checkpoint(tmp_path):
    """advance() with periodic checkpoints: a run stopped mid-way (here by an exception in the callback)
    resumes from its last checkpoint and ends bit-for-bit where the uninterrupted run ends."""
    t_end = 0.012
    parts, prm, body = build()
    ref = Solver(parts, prm, driven=[body])
    ref.advance(t_end)

    class Killed(Exception):
        pass

    def kill(s):
        if s.t > 0.0075:
            raise Killed

    ck = tmp_path / "periodic.h5"
    parts, prm, body_b = build()
    b = Solver(parts, prm, driven=[body_b])
    try:
        b.advance(t_end, callback=kill, checkpoint_path=ck, checkpoint_every=0.003)
    except Killed:
        pass
    parts, prm, body_c = build(u0=0.0)
    c = Solver.from_checkpoint(ck, driven=[body_c])
    assert 0.006 <= c.t <= 0.0075 + 1e-9
    c.advance(t_end, checkpoint_path=ck, checkpoint_every=0.003)
    assert c.t == ref.t == t_end and c.n_steps == ref.n_steps
    np.testing.assert_array_equal(c.particles.pos, ref.particles.pos)
    np.testing.assert_array_equal(c.particles.vel, ref.particles.vel)
    assert Solver.from_checkpoint(ck, driven=[build()[2]]).t == t_end
