"""Prescribed-motion walls: impulsive piston (acoustic momentum balance) and a bottom moving in closed orbits."""

import numpy as np

from fsiwave.sph import FLUID, MOVING, Particles, Solver, SPHParams, fluid_block, wall_block
from test_sph_helpers import Piston, channel


def test_impulsive_piston_gives_acoustic_pressure_and_momentum_balance():
    """A piston started impulsively at U << c0 sends a compression front at c0 behind which v = U and
    p = rho0 c0 U (linear acoustics); the fluid momentum equals the impulse of the piston force. At
    h = 1.3 dx: at the default 2 dx the pressure jump holds (+2 %) but the fluid behind the front moves
    11-14 % faster than the piston (6-10 % at 1.3 dx), a gap listed in docs/roadmap.md."""
    dx, c0, U, H, L, t_end = 0.01, 20.0, 0.2, 0.1, 0.8, 0.025
    parts, prm, pidx = channel(L, H, dx, c0, periodic=False, eos="linear", alpha=0.1, threads=1, h_factor=1.3)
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
    # a material bed (every particle on its circle) at h = 1.3 dx: at 2 dx fluid passes through it (docs/roadmap.md),
    # which is why the pedal scenes' default bed is the fixed lattice
    prm = SPHParams(dim=2, dx=dx, c0=c0, alpha=0.02, domain_min=(0.0, -depth - 0.1), domain_max=(L, 0.15), threads=1,
                    periodic=(True, False), h_factor=1.3)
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


class SlidingSurface:
    """Wall particles that stay in place while the wall's surface slides at ``speed`` along x
    (``surface_velocity``), or, with ``move_lattice``, particles that translate with the surface."""

    def __init__(self, indices, reference_pos, speed, move_lattice=False):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.speed, self.move_lattice = speed, move_lattice

    def _surface(self):
        v = np.zeros_like(self.reference_pos)
        v[:, 0] = self.speed
        return v

    def kinematics(self, t):
        pos = self.reference_pos.copy()
        if self.move_lattice:
            pos[:, 0] = (pos[:, 0] + self.speed * t) % self.period
            return pos, self._surface(), np.zeros_like(pos)
        return pos, np.zeros_like(pos), np.zeros_like(pos)

    def surface_velocity(self, t):
        return self._surface()


def _couette_startup(y, t, speed, height, nu, modes=200):
    """Exact start-up Couette flow: bottom wall set sliding at ``speed`` at t = 0, top wall at rest."""
    n = np.arange(1, modes + 1)[:, None]
    series = np.sum(np.sin(n * np.pi * y / height) * np.exp(-(n * np.pi) ** 2 * nu * t / height ** 2) / n, axis=0)
    return speed * (1 - y / height) - 2 * speed / np.pi * series


def test_sliding_surface_drags_the_fluid_like_start_up_couette_flow():
    """A bottom wall whose particles stay put but whose surface slides at U (``surface_velocity``) drives
    the start-up Couette flow of the exact series solution, as a wall lattice translating at U does: the
    surface velocity reaches the fluid through the no-slip viscous term alone. Measured: within 1.1 % of U
    of the exact profile at νt/H² = 0.05 (both ways), 0.01 % of U apart; at rest the error would be 94 %."""
    dx, height, length, speed, nu, t_end = 0.005, 0.1, 0.1, 0.05, 1e-3, 0.5
    profiles = []
    for move in (False, True):
        parts, prm, _ = channel(length, height, dx, 1.0, slip="no-slip", alpha=0.0, nu=nu, threads=1)
        bottom = np.flatnonzero((parts.kind != FLUID) & (parts.pos[:, 1] < 0))
        parts.kind[bottom] = MOVING
        wall = SlidingSurface(bottom, parts.pos[bottom], speed, move_lattice=move)
        wall.period = length
        solver = Solver(parts, prm, driven=[wall])
        solver.advance(t_end)
        p = solver.particles
        fl = p.kind == FLUID
        bins = np.clip((p.pos[fl, 1] / dx).astype(int), 0, int(height / dx) - 1)
        profiles.append(np.bincount(bins, p.vel[fl, 0]) / np.bincount(bins))
    y = (np.arange(profiles[0].size) + 0.5) * dx
    exact = _couette_startup(y, t_end, speed, height, nu)
    fixed, moving = profiles
    assert np.max(np.abs(fixed - exact)) < 0.03 * speed, (fixed - exact) / speed
    assert np.max(np.abs(fixed - moving)) < 0.002 * speed, (fixed - moving) / speed
    assert fixed[0] > 0.6 * speed  # the first layer is dragged, not left behind the wall
