"""Prescribed-motion walls: impulsive piston (acoustic momentum balance) and a bottom moving in closed orbits."""

import numpy as np

from fsiwave.sph import FLUID, MOVING, Particles, Solver, SPHParams, fluid_block, wall_block
from test_sph_helpers import Piston, channel


def test_impulsive_piston_gives_acoustic_pressure_and_momentum_balance():
    """A piston started impulsively at U << c0 sends a compression front at c0 behind which v = U and
    p = rho0 c0 U (linear acoustics); the fluid momentum equals the impulse of the piston force."""
    dx, c0, U, H, L, t_end = 0.01, 20.0, 0.2, 0.1, 0.8, 0.025
    parts, prm, pidx = channel(L, H, dx, c0, periodic=False, eos="linear", alpha=0.1, threads=1)
    piston = Piston(pidx, parts.pos[pidx], U)
    s = Solver(parts, prm, driven=[piston])
    s.advance(t_end)
    x = np.linspace(0.05, 0.35, 13)
    v, p = s.probe(np.c_[x, np.full(x.size, 0.5 * H)])
    p_ref = 1000.0 * c0 * U
    assert abs(p.mean() / p_ref - 1) < 0.05, p / p_ref
    assert np.all(np.abs(v[:, 0] / U - 1) < 0.12), v[:, 0] / U
    # Newton: fluid momentum = impulse of the force the fluid exerts back on the piston (reaction)
    ts = np.array([t for t, _ in piston.forces])
    fx = np.array([f[0] for _, f in piston.forces])
    impulse = -np.sum(0.5 * (fx[1:] + fx[:-1]) * np.diff(ts))
    P = s.particles
    fl = P.kind == FLUID
    momentum = float((P.mass[fl] * P.vel[fl, 0]).sum())
    assert abs(momentum / impulse - 1) < 0.03, (momentum, impulse)
    assert abs(-fx[-20:].mean() / (p_ref * H) - 1) < 0.10
    # no particle passed the piston face or the fixed walls
    face = U * t_end
    assert P.pos[fl, 0].min() > face and P.pos[fl, 1].min() > 0 and P.pos[fl, 1].max() < H


class OrbitingBottom:
    """Bottom particles moving on circles of radius A with phase k x0 - omega t (a pedal-like orbit)."""

    def __init__(self, indices, reference_pos, amplitude, omega, k):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.A, self.omega, self.k = amplitude, omega, k

    def kinematics(self, t):
        th = self.k * self.reference_pos[:, 0] - self.omega * t
        c, s = np.cos(th), np.sin(th)
        pos = self.reference_pos + self.A * np.c_[c, s]
        vel = self.A * self.omega * np.c_[s, -c]
        acc = -self.A * self.omega**2 * np.c_[c, s]
        return pos, vel, acc


def test_orbiting_bottom_returns_particles_and_keeps_the_fluid_inside():
    dx, depth, L = 0.02, 0.2, 0.8
    A, T = 0.01, 0.5
    omega, k = 2 * np.pi / T, 2 * np.pi / L
    c0 = 15.0
    prm = SPHParams(dim=2, dx=dx, c0=c0, alpha=0.02, domain_min=(0.0, -depth - 0.1), domain_max=(L, 0.15), threads=1,
                    periodic=(True, False))
    nl = prm.wall_layers
    fl = fluid_block((0, -depth), (L, 0), dx, 1000.0, 9.81, 0.0, c0)
    bottom = wall_block((0, -depth - nl * dx), (L, -depth), dx, 1000.0, MOVING)
    parts = Particles.concatenate([fl, bottom])
    idx = np.flatnonzero(parts.kind == MOVING)
    orbit = OrbitingBottom(idx, parts.pos[idx], A, omega, k)
    s = Solver(parts, prm, driven=[orbit])
    vol0 = (parts.mass / parts.rho)[parts.kind == FLUID].sum()
    top_row = idx[np.isclose(parts.pos[idx, 1], -depth - 0.5 * dx)]
    clearance = []
    for n in range(1, 9):
        s.advance(n * T / 4)
        P = s.particles
        f = P.kind == FLUID
        # height of every fluid particle above the moving top row of wall particles at its x
        row = P.pos[top_row]
        order = np.argsort(row[:, 0])
        y_row = np.interp(P.pos[f, 0], row[order, 0], row[order, 1], period=L)
        clearance.append((P.pos[f, 1] - y_row).min())
    P = s.particles
    assert np.allclose(P.pos[idx], parts.pos[idx] + A * np.c_[np.cos(k * parts.pos[idx, 0] - omega * s.t),
                                                          np.sin(k * parts.pos[idx, 0] - omega * s.t)], atol=1e-12)
    # after two full periods the wall particles are back where they started
    assert s.t == 2 * T
    np.testing.assert_allclose(P.pos[idx], orbit.kinematics(0.0)[0], atol=1e-9)
    f = P.kind == FLUID
    # no leak: no fluid particle crosses the top row of wall particles (at rest the gap is dx; the
    # accelerating bottom presses the first fluid layer to about half a spacing)
    assert min(clearance) > 0.25 * dx, np.array(clearance) / dx
    assert f.sum() == (parts.kind == FLUID).sum()
    vol = (P.mass / P.rho)[f].sum()
    assert abs(vol / vol0 - 1) < 2e-3
    e = s.energy()
    assert e["wall_work"] > 0  # the orbiting bottom does work on the water
    assert np.all(np.isfinite(P.pos))
