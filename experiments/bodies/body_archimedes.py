"""Archimedes: the time-averaged vertical fluid force on a fixed submerged body is ρ g V.

A 0.2 m x 0.1 m box held fixed with its centre 0.2 m below the still surface of a periodic tank 2.0 m long
and 0.4 m deep (``fsiwave.scenes.body_tanks.submerged_tank``), 2 s, at dx = 20 and 10 mm (the box 5 and 10
spacings thick). The pairwise SPH force on the body particles (what the dynamics uses) and the surface
pressure integral (the readable check) are averaged over t > 0.3 s. Target: within 1 % of ρ g V.
"""

from __future__ import annotations

import time
from typing import Iterator

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

BREADTH, HEIGHT, CENTRE_DEPTH, LENGTH, DEPTH = 0.2, 0.1, 0.2, 2.0, 0.4


def _mean(values) -> float | None:
    """Mean of ``values``, None for an empty selection (a smoke run shorter than the window)."""
    values = np.asarray(values)
    return float(np.nanmean(values)) if values.size else None


def archimedes(dx: float, t_end: float) -> dict:
    """Hold the box at spacing ``dx`` (m) for ``t_end`` (s); its mean vertical fluid force over ρ g V (per
    metre of span), from the pairwise force and the pressure integral, and the run's cost."""
    from fsiwave.bodies import BodyRecorder
    from fsiwave.scenes.body_tanks import box_polygon, submerged_tank
    from fsiwave.sph import Solver

    poly = box_polygon(BREADTH, HEIGHT) - np.array([0.0, HEIGHT / 2])
    particles, params, body = submerged_tank(poly, centre=(LENGTH / 2, -CENTRE_DEPTH), dx=dx, length=LENGTH,
                                             depth=DEPTH)
    solver = None
    body.recorder = BodyRecorder(every=25, pressure_source=lambda: None if solver is None
                                 else solver.particles.pressure[body.indices])
    start = time.perf_counter()
    solver = Solver(particles, params, driven=[body])
    solver.advance(t_end)
    wall = time.perf_counter() - start
    data = body.recorder.arrays()
    t, force = data["time"], data["fluid_force"]
    late = t > 0.15 * t_end  # 0.3 s of the 2 s run: past the start-up pressure waves
    buoyancy = WATER_DENSITY * GRAVITY * BREADTH * HEIGHT
    scaled = {name: None if value is None else value / buoyancy for name, value in (
        ("pairwise_Fy_over_rhogV", _mean(force[late, 1])),
        ("pressure_Fy_over_rhogV", _mean(data["pressure_force"][late, 1])),
        ("pairwise_Fx_over_rhogV", _mean(force[late, 0])),
        ("pairwise_Fy_over_rhogV_0.2_0.5s", _mean(force[(t > 0.2) & (t < 0.5), 1])),
        ("pairwise_Fy_over_rhogV_after_1s", _mean(force[t > 1.0, 1])))}
    row = {"dx": dx, "t_end": t_end, "rho_g_V": buoyancy, **scaled,
           "pairwise_Fy_std_over_rhogV": float(np.std(force[late, 1]) / buoyancy) if late.any() else None,
           "fluid_kinetic_energy_end": float(solver.energy()["kinetic"]),
           "particles": int(particles.n), "steps": int(solver.n_steps), "wall_s": round(wall, 1),
           "Fy_series": [[round(float(a), 5), float(b)] for a, b in zip(t[::4], force[::4, 1])]}
    config = tables_toml(tank={"kind": "periodic still tank (body_tanks.submerged_tank)",
                                           "length": LENGTH, "depth": DEPTH},
                             body={"shape": "box, held fixed", "breadth": BREADTH, "height": HEIGHT,
                                   "centre_depth": CENTRE_DEPTH}, run={"seconds": t_end}, sph=params)
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per spacing (smoke: 50 mm for 0.15 s)."""
    for dx in (0.05,) if args.smoke else args.dx or (0.02, 0.01):
        yield archimedes(dx, 0.15 if args.smoke else 2.0)
