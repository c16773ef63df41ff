"""Why the library's default smoothing length is h = 1.3 dx although free waves want 2 dx: two small tanks.

1. *Still water*: a periodic tank 1 m long, 0.4 m deep, dx = 20 mm, fixed bottom, 4 s: the largest fluid
   speed every 0.5 s. A square lattice is unstable at small h/dx and rearranges (spurious currents); at
   h = 2 dx it stays still.
2. *Orbiting bed*: the same kind of tank, 0.8 m long and 0.2 m deep, whose bottom particles move on circles
   of radius A = 10 mm (dx/2) with phase kx − ωt (k = 2π/0.8 m), the radius ramped from 0 over 1 s (a pedal
   bottom without the design); slow (T = 2 s) and fast (T = 0.5 s) orbits, 4 s. Reported: the smallest
   fluid-fluid and fluid-wall distances (in dx) and the largest speed. A fluid particle pressed against the
   bed is held off only by the pair force of the kernel gradient, which peaks at r = h/2 for Wendland C2:
   at h = 2 dx that is the rest spacing itself, so a particle that comes closer meets a weaker push; the
   near-bed particles then drift into the bed and clump, and the run blows up.

3. The same at h = 2 dx with the particle shifting of delta+-SPH (``SPHParams.shifting = 1``), which keeps
   the near-bed particles from clustering.

Writes results/sph_smoothing_stability.csv. Run: ``python experiments/sph_smoothing_stability.py``.
"""

from __future__ import annotations

import csv
import math
import pathlib

import numpy as np
from scipy.spatial import cKDTree

from fsiwave.constants import GRAVITY as G, WATER_DENSITY as RHO0
from fsiwave.errors import SimulationError
from fsiwave.sph import FLUID, MOVING, WALL, Particles, Solver, SPHParams, fluid_block, sound_speed, wall_block

RESULTS = pathlib.Path(__file__).resolve().parent / "results"
DX = 0.02


class RampedOrbit:
    """Bottom particles on circles of radius ramped from 0 to ``radius`` over ``ramp`` s, phase k x0 − ω t."""

    def __init__(self, indices, reference_pos, radius, period, k, ramp):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.radius, self.omega, self.k, self.ramp = radius, 2 * math.pi / period, k, ramp

    def kinematics(self, t):
        r = self.radius * (0.5 - 0.5 * math.cos(math.pi * min(t / self.ramp, 1.0)))
        th = self.k * self.reference_pos[:, 0] - self.omega * t
        c, s = np.cos(th), np.sin(th)
        # the ramp's own rate is left out of the velocity: it is slow (radius over 1 s) next to ω r
        return (self.reference_pos + r * np.c_[c, s], r * self.omega * np.c_[s, -c],
                -r * self.omega ** 2 * np.c_[c, s])


def tank(length, depth, h_factor, kind, c0, shifting=0.0):
    params = SPHParams(dim=2, dx=DX, h_factor=h_factor, c0=c0, alpha=0.02, domain_min=(0.0, -depth - 0.3),
                       domain_max=(length, 0.5), threads=1, periodic=(True, False), shifting=shifting)
    fluid = fluid_block((0.0, -depth), (length, 0.0), DX, RHO0, G, 0.0, c0)
    bottom = wall_block((0.0, -depth - params.wall_layers * DX), (length, -depth), DX, RHO0, kind=kind)
    return Particles.concatenate([fluid, bottom]), params


def still_water(h_factor, t_end=4.0, shifting=0.0):
    particles, params = tank(1.0, 0.4, h_factor, WALL, sound_speed(0.4, 0.0, G), shifting)
    solver = Solver(particles, params)
    speeds = []
    for n in range(1, int(round(t_end / 0.5)) + 1):
        solver.advance(0.5 * n)
        fluid = solver.particles.kind == FLUID
        speeds.append(float(np.abs(solver.particles.vel[fluid]).max()))
    return {"case": "still", "h_factor": h_factor, "shifting": shifting, "max_speed_mm_s": 1e3 * max(speeds[2:]),
            "speeds_mm_s": " ".join(f"{1e3 * s:.1f}" for s in speeds)}


def orbiting_bed(h_factor, period, t_end=4.0, shifting=0.0):
    particles, params = tank(0.8, 0.2, h_factor, MOVING, 15.0, shifting)
    idx = np.flatnonzero(particles.kind == MOVING)
    solver = Solver(particles, params, driven=[RampedOrbit(idx, particles.pos[idx], 0.5 * DX, period,
                                                           2 * math.pi / 0.8, 1.0)])
    fluid_gap, wall_gap, speed, status = [], [], [], "complete"
    try:
        for n in range(1, int(round(t_end / 0.1)) + 1):
            solver.advance(0.1 * n)
            p = solver.particles
            f = p.kind == FLUID
            d_ff, _ = cKDTree(p.pos[f, :2]).query(p.pos[f, :2], k=2)
            d_fw, _ = cKDTree(p.pos[~f, :2]).query(p.pos[f, :2])
            fluid_gap.append(d_ff[:, 1].min() / DX)
            wall_gap.append(d_fw.min() / DX)
            speed.append(float(np.abs(p.vel[f]).max()))
    except SimulationError as exc:
        status = str(exc)
    return {"case": f"orbit T = {period:g} s", "h_factor": h_factor, "shifting": shifting, "status": status,
            "t_reached": float(solver.t), "min_fluid_gap_dx": min(fluid_gap), "min_wall_gap_dx": min(wall_gap),
            "max_speed_m_s": max(speed), "orbit_speed_m_s": 0.5 * DX * 2 * math.pi / period}


if __name__ == "__main__":
    rows = [still_water(hf) for hf in (1.3, 1.5, 1.7, 2.0)]
    rows += [orbiting_bed(hf, period) for period in (2.0, 0.5) for hf in (1.3, 1.6, 2.0)]
    # the delta+-SPH particle shifting (SPHParams.shifting = 1) at h = 2 dx
    rows += [still_water(2.0, shifting=1.0)] + [orbiting_bed(2.0, period, shifting=1.0) for period in (2.0, 0.5)]
    fields = sorted({k for r in rows for k in r}, key=lambda k: (k != "case", k != "h_factor", k))
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "sph_smoothing_stability.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print({k: (round(v, 3) if isinstance(v, float) else v) for k, v in r.items()})
