"""The smoothing length ``h_factor`` (what this case studies; the rest at the library's SPHParams defaults)
in two small tanks built directly on the solver:

1. *Still water*: a periodic tank 1 m long, 0.4 m deep, dx = 20 mm, fixed bottom, 4 s: the largest fluid
   speed every 0.5 s, at h = 1.3, 1.5, 1.7 and 2 dx. A square lattice is unstable at small h/dx and
   rearranges (spurious currents).
2. *Orbiting bed*: a periodic tank 0.8 m long and 0.2 m deep whose bottom particles move on circles of
   radius A = dx/2 with phase kx − ωt (k = 2π/0.8 m), the radius ramped from 0 over 1 s (a pedal bottom
   without the design); slow (T = 2 s) and fast (T = 0.5 s) orbits, 4 s, at h = 1.3, 1.6 and 2 dx: the
   smallest fluid-fluid and fluid-wall distances (in dx) and the largest speed. A fluid particle pressed
   against the bed is held off only by the pair force of the kernel gradient, which peaks at r = h/2 for
   Wendland C2: at h = 2 dx that is the rest spacing itself.
3. Both at h = 2 dx with the particle shifting of δ+-SPH (``shifting = 1``), which keeps the near-bed
   particles from clustering.

Rows are stamped with the TOML text of each run's tank, orbit and ``SPHParams``. Smoke: the still tank and
the fast orbit at h = 2 dx for 0.3 s.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from fsiwave.constants import GRAVITY as G, WATER_DENSITY as RHO0
from fsiwave.errors import SimulationError
from fsiwave.sph import FLUID, MOVING, WALL, Particles, Solver, SPHParams, fluid_block, sound_speed, wall_block
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

DX = 0.02


class RampedOrbit:
    """Bottom particles on circles of radius ramped from 0 to ``radius`` (m) over ``ramp`` (s), phase
    k x0 − ω t (``period`` s, ``k`` rad/m)."""

    def __init__(self, indices, reference_pos, radius, period, k, ramp):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.radius, self.omega, self.k, self.ramp = radius, 2 * math.pi / period, k, ramp

    def kinematics(self, t):
        """Positions (m), velocities (m/s) and accelerations (m/s²) of the bottom particles at time ``t`` (s)."""
        r = self.radius * (0.5 - 0.5 * math.cos(math.pi * min(t / self.ramp, 1.0)))
        th = self.k * self.reference_pos[:, 0] - self.omega * t
        c, s = np.cos(th), np.sin(th)
        # the ramp's own rate is left out of the velocity: it is slow (radius over 1 s) next to ω r
        return (self.reference_pos + r * np.c_[c, s], r * self.omega * np.c_[s, -c],
                -r * self.omega ** 2 * np.c_[c, s])


def tank(length, depth, dx, h_factor, kind, c0, shifting=0.0):
    """(particles, params) of a periodic tank ``length`` x ``depth`` (m) at spacing ``dx`` (m) on a bottom of
    boundary ``kind`` (WALL or MOVING), sound speed ``c0`` (m/s)."""
    params = SPHParams(dim=2, dx=dx, h_factor=h_factor, c0=c0, domain_min=(0.0, -depth - 0.3), domain_max=(length, 0.5),
                       periodic=(True, False), shifting=shifting)
    fluid = fluid_block((0.0, -depth), (length, 0.0), dx, RHO0, G, 0.0, c0)
    bottom = wall_block((0.0, -depth - params.wall_layers * dx), (length, -depth), dx, RHO0, kind=kind)
    return Particles.concatenate([fluid, bottom]), params


def still_water(h_factor, dx=DX, t_end=4.0, sample=0.5, shifting=0.0) -> dict:
    """The still tank at ``h_factor``: fluid speeds every ``sample`` s to ``t_end`` s, the largest after 1 s."""
    particles, params = tank(1.0, 0.4, dx, h_factor, WALL, sound_speed(0.4, 0.0, G), shifting)
    solver = Solver(particles, params)
    times, speeds = [], []
    for n in range(1, int(round(t_end / sample)) + 1):
        solver.advance(sample * n)
        fluid = solver.particles.kind == FLUID
        times.append(sample * n)
        speeds.append(float(np.abs(solver.particles.vel[fluid]).max()))
    late = [s for t, s in zip(times, speeds) if t > min(1.0, times[-1] / 2)]
    config = tables_toml(case={"name": "still", "t_end": t_end, "sample": sample},
                             tank={"length": 1.0, "depth": 0.4, "bottom": "fixed"}, sph=params)
    return runner.stamp({"case": "still", "h_factor": h_factor, "shifting": shifting, "dx": dx,
                         "max_speed_mm_s": 1e3 * max(late), "times_s": times,
                         "speeds_mm_s": [round(1e3 * s, 2) for s in speeds]}, config)


def orbiting_bed(h_factor, period, dx=DX, t_end=4.0, shifting=0.0) -> dict:
    """The orbiting-bed tank at ``h_factor`` with orbits of ``period`` (s): the closest approaches (in dx)
    and the largest speed every 0.1 s to ``t_end`` (s), or where the solver stopped."""
    particles, params = tank(0.8, 0.2, dx, h_factor, MOVING, 15.0, shifting)
    idx = np.flatnonzero(particles.kind == MOVING)
    orbit = RampedOrbit(idx, particles.pos[idx], 0.5 * dx, period, 2 * math.pi / 0.8, 1.0)
    solver = Solver(particles, params, driven=[orbit])
    fluid_gap, wall_gap, speed, status = [], [], [], "complete"
    try:
        for n in range(1, int(round(t_end / 0.1)) + 1):
            solver.advance(0.1 * n)
            p = solver.particles
            f = p.kind == FLUID
            d_ff, _ = cKDTree(p.pos[f, :2]).query(p.pos[f, :2], k=2)
            d_fw, _ = cKDTree(p.pos[~f, :2]).query(p.pos[f, :2])
            fluid_gap.append(d_ff[:, 1].min() / dx)
            wall_gap.append(d_fw.min() / dx)
            speed.append(float(np.abs(p.vel[f]).max()))
    except SimulationError as exc:
        status = str(exc)
    config = tables_toml(case={"name": f"orbit T = {period:g} s", "t_end": t_end},
                             tank={"length": 0.8, "depth": 0.2, "bottom": "orbiting"},
                             orbit={"radius": 0.5 * dx, "period": period, "k": 2 * math.pi / 0.8, "ramp": 1.0},
                             sph=params)
    return runner.stamp({"case": f"orbit T = {period:g} s", "h_factor": h_factor, "shifting": shifting, "dx": dx,
                         "status": status, "t_reached": float(solver.t),
                         "min_fluid_gap_dx": float(min(fluid_gap, default=math.nan)),
                         "min_wall_gap_dx": float(min(wall_gap, default=math.nan)),
                         "max_speed_m_s": float(max(speed, default=math.nan)),
                         "orbit_speed_m_s": 0.5 * dx * 2 * math.pi / period}, config)


def run(args):
    """Every tank and smoothing length above at dx = 20 mm or each of ``--dx`` (smoke: the still tank and
    the fast orbit at h = 2 dx, 0.3 s)."""
    if args.smoke:
        yield still_water(2.0, t_end=0.3, sample=0.1)
        yield orbiting_bed(2.0, 0.5, t_end=0.3)
        return
    for dx in args.dx or (DX,):
        for h_factor in (1.3, 1.5, 1.7, 2.0):
            yield still_water(h_factor, dx)
        for period in (2.0, 0.5):
            for h_factor in (1.3, 1.6, 2.0):
                yield orbiting_bed(h_factor, period, dx)
        yield still_water(2.0, dx, shifting=1.0)
        for period in (2.0, 0.5):
            yield orbiting_bed(2.0, period, dx, shifting=1.0)
