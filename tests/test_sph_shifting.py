"""Particle shifting (delta+-SPH, Sun et al. 2017): it restores a displaced particle, leaves a regular
lattice and a flat free surface alone, keeps still water still, and at h = 2 dx keeps the fluid off a
slowly orbiting bed that without it lets particles through (docs/sph.md)."""

import math

import numpy as np
from scipy.spatial import cKDTree

from fsiwave.sph import FLUID, MOVING, WALL, Particles, Solver, SPHParams, fluid_block, sound_speed, wall_block
from fsiwave.sph.shifting import shift_pass, surface_pass

G, DX = 9.81, 0.02


def _tank(length, depth, kind=WALL, shifting=1.0, c0=None):
    c0 = c0 or sound_speed(depth, 0.0, G)
    params = SPHParams(dim=2, dx=DX, h_factor=2.0, c0=c0, alpha=0.02, domain_min=(0.0, -depth - 0.3),
                       domain_max=(length, 0.5), threads=1, periodic=(True, False), shifting=shifting)
    fluid = fluid_block((0.0, -depth), (length, 0.0), DX, 1000.0, G, 0.0, c0)
    bottom = wall_block((0.0, -depth - params.wall_layers * DX), (length, -depth), DX, 1000.0, kind=kind)
    return Particles.concatenate([fluid, bottom]), params


def _shift_of(solver):
    prm, nb = solver.params, solver.nbl
    h = prm.smoothing_length
    surface_pass(solver.x, solver.kind, nb.nb_start, nb.nb_list, solver.grid.period, h, 0, 2, DX, solver._shepard,
                 solver._normal)
    shift_pass(solver.x, solver.kind, nb.nb_start, nb.nb_list, solver.grid.period, h, 0, 2, DX, 1.0,
               solver._shepard, solver._normal, solver._shift_vec)
    return solver._shift_vec[:, :2] / DX


def test_shift_restores_a_displaced_particle_and_spares_the_lattice_and_the_surface():
    particles, params = _tank(0.8, 0.4)
    solver = Solver(particles, params)
    fluid = solver.kind == FLUID
    shift = _shift_of(solver)
    # a regular lattice (bulk, next to the bed, and the free-surface rows) is not moved
    assert np.abs(shift[fluid]).max() < 1e-9
    interior = np.flatnonzero(fluid & (np.abs(solver.x[:, 1] + 0.2) < 0.5 * DX))[10]
    solver.x[interior, 0] += 0.2 * DX
    shift = _shift_of(solver)
    assert shift[interior, 0] < -0.005 and abs(shift[interior, 1]) < 1e-9
    # the top row: a surface particle pushed sideways moves back along the surface, hardly across it (the
    # surface normal is averaged over its neighbours, which the displacement tilts a little)
    top = np.flatnonzero(fluid & (solver.x[:, 1] > -DX))[10]
    solver.x[top, 0] += 0.2 * DX
    shift = _shift_of(solver)
    assert shift[top, 0] < -0.001 and abs(shift[top, 1]) < 0.05 * abs(shift[top, 0])


def test_shift_never_pushes_fluid_into_a_gap_of_the_wall():
    """A missing particle in the bed's top row is a low-concentration spot that draws its neighbours; the
    shift's component towards the wall (along the W-weighted mean direction of the wall neighbours) is
    removed, so the fluid right above the gap does not sink into it (the guard that keeps an orbiting
    bed's fluid out of its lattice)."""
    particles, params = _tank(0.8, 0.4)
    wall = np.flatnonzero(particles.kind == WALL)
    top_row = wall[np.isclose(particles.pos[wall, 1], particles.pos[wall, 1].max())]
    gap = top_row[np.argmin(np.abs(particles.pos[top_row, 0] - 0.41))]
    keep = np.ones(particles.n, dtype=bool)
    keep[gap] = False
    fields = ("pos", "vel", "rho", "pressure", "mass", "kind", "acc", "normal", "group")
    solver = Solver(Particles(**{f: getattr(particles, f)[keep] for f in fields}), params)
    shift = _shift_of(solver)
    fluid = solver.kind == FLUID
    near = fluid & (np.abs(solver.x[:, 0] - 0.41) < 3 * DX) & (solver.x[:, 1] < -0.4 + 3 * DX)
    above = fluid & (np.abs(solver.x[:, 0] - 0.41) < 0.1 * DX) & (solver.x[:, 1] < -0.4 + 2 * DX)
    assert near.sum() >= 6 and above.sum() == 2
    assert np.abs(shift[near]).max() > 1e-3  # the gap is felt by its neighbours ...
    assert np.all(shift[above, 1] > -1e-12)   # ... but the fluid right above it does not sink into it


def test_still_water_stays_still_with_shifting():
    particles, params = _tank(1.0, 0.4)
    solver = Solver(particles, params)
    solver.advance(2.0)
    p = solver.particles
    fluid = p.kind == FLUID
    assert np.abs(p.vel[fluid]).max() < 5e-3  # m/s; 1.0 mm/s measured
    assert abs(p.pos[fluid, 1].max() - particles.pos[particles.kind == FLUID, 1].max()) < 0.1 * DX


class SlowOrbit:
    """Bed particles on circles of radius dx/2 (ramped over 1 s), phase k x0 - omega t, period 2 s."""

    def __init__(self, indices, reference_pos, k):
        self.indices, self.reference_pos, self.k = np.asarray(indices), np.asarray(reference_pos).copy(), k
        self.radius, self.omega = 0.5 * DX, math.pi

    def kinematics(self, t):
        r = self.radius * (0.5 - 0.5 * math.cos(math.pi * min(t, 1.0)))
        th = self.k * self.reference_pos[:, 0] - self.omega * t
        c, s = np.cos(th), np.sin(th)
        return (self.reference_pos + r * np.c_[c, s], r * self.omega * np.c_[s, -c],
                -r * self.omega ** 2 * np.c_[c, s])


def test_slowly_orbiting_bed_at_two_dx_keeps_its_fluid_off_the_bed():
    """Without shifting this bed lets a fluid particle through at t = 2.35 s (closest pair 0.02 dx)."""
    particles, params = _tank(0.8, 0.2, kind=MOVING, c0=15.0)
    bed = np.flatnonzero(particles.kind == MOVING)
    solver = Solver(particles, params, driven=[SlowOrbit(bed, particles.pos[bed], 2 * math.pi / 0.8)])
    closest_pair, closest_wall = np.inf, np.inf
    for n in range(1, 11):
        solver.advance(0.3 * n)
        p = solver.particles
        f = p.kind == FLUID
        pair, _ = cKDTree(p.pos[f]).query(p.pos[f], k=2)
        wall, _ = cKDTree(p.pos[~f]).query(p.pos[f])
        closest_pair, closest_wall = min(closest_pair, pair[:, 1].min()), min(closest_wall, wall.min())
    assert closest_pair > 0.35 * DX and closest_wall > 0.35 * DX, (closest_pair / DX, closest_wall / DX)
    assert np.abs(p.vel[f]).max() < 0.25  # m/s; the bed moves at 0.031 m/s, the waves it makes at ~0.1
