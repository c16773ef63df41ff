"""A half-submerged circular cylinder spun about its axis: does a free-slip hull feel any moment?

Circle radius R = 0.1 m, centre on the still water line, forced in pitch (rotation about its centre)
θ = θ₀ sin ωt (θ₀ = 0.1 rad, ω = 7.16 rad/s, ramp 1 period; rim speed 72 mm/s) in a periodic still tank 3 m
long and 0.4 m deep, dx = 20 mm, 4 periods. The hull's normal velocity is zero everywhere, so potential flow
(and a perfect free-slip wall) gives no flow and no moment at all; whatever moment the SPH fluid puts on the
cylinder is the wall treatment's tangential friction. The setting studied is the hull's wall condition
(``body_slip``): free slip (the default) and no slip. The moment about the centre is fitted after the first
period as M = (ω² A θ₀) sin ωt − (B ω θ₀) cos ωt, reported as the "added inertia" A (kg·m per m) and
"damping" B (kg·m²/s per m), beside the RAO box's excess pitch damping (+0.16 kg·m²/s per m).
"""

from __future__ import annotations

import math
import time
from typing import Iterator

import numpy as np

from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

RADIUS, OMEGA, THETA, LENGTH, DEPTH = 0.1, 7.16, 0.1, 3.0, 0.4


def circle_polygon(radius: float, n: int = 96) -> np.ndarray:
    """Counter-clockwise circle of ``radius`` (m) with its keel at y = 0, centred on x = 0."""
    angle = np.linspace(-0.5 * math.pi, 1.5 * math.pi, n, endpoint=False)
    return np.column_stack([radius * np.cos(angle), radius + radius * np.sin(angle)])


def spin(slip: str, dx: float, periods: float) -> dict:
    """Spin the cylinder with a ``slip`` hull at spacing ``dx`` (m) for ``periods``; the fitted moment's A
    (kg·m per m), B (kg·m²/s per m) and mean (N·m/m)."""
    from fsiwave.bodies import ForcedOscillation
    from fsiwave.scenes.body_tanks import still_tank
    from fsiwave.simulation import run_body

    motion = ForcedOscillation("pitch", THETA, OMEGA, ramp_periods=1.0)
    particles, params, body = still_tank(circle_polygon(RADIUS), dx=dx, length=LENGTH, depth=DEPTH, draft=RADIUS,
                                         cog=(0.0, RADIUS), dofs=("pitch",), prescribed=motion, body_slip=slip)
    period = 2 * math.pi / OMEGA
    start = time.perf_counter()
    t, _, _, solver = run_body(particles, params, body, periods * period, every=2)
    wall = time.perf_counter() - start
    moment = body.recorder.arrays()["fluid_moment"][:, 1]
    window = t >= min(period, 0.5 * periods * period)
    basis = np.column_stack([np.sin(OMEGA * t[window]), np.cos(OMEGA * t[window]), np.ones(window.sum())])
    coef = np.linalg.lstsq(basis, moment[window], rcond=None)[0]
    row = {"slip": slip, "dx": dx, "periods": periods, "added_inertia": float(coef[0] / (OMEGA ** 2 * THETA)),
           "damping": float(-coef[1] / (OMEGA * THETA)), "moment_amplitude": float(math.hypot(coef[0], coef[1])),
           "moment_mean": float(coef[2]), "particles": int(particles.n), "steps": int(solver.n_steps),
           "wall_s": round(wall, 1)}
    config = tables_toml(tank={"kind": "periodic still tank (body_tanks.still_tank)", "length": LENGTH,
                                           "depth": DEPTH},
                             body={"shape": "circle", "radius": RADIUS, "draft": RADIUS, "cog": [0.0, RADIUS],
                                   "dofs": ["pitch"]},
                             motion={"mode": "pitch", "amplitude": THETA, "omega": OMEGA, "ramp_periods": 1.0},
                             run={"periods": periods}, sph=params)
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per hull condition and spacing (smoke: the free-slip hull at 50 mm for 1.5 periods)."""
    if args.smoke:
        yield spin("free-slip", 0.05, 1.5)
        return
    for dx in args.dx or (0.02,):
        for slip in ("free-slip", "no-slip"):
            yield spin(slip, dx, 4.0)
