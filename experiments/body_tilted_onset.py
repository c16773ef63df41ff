"""Where and when the heeled and trimmed 3D box of body_equilibrium_3d.py (tight tank) fails at dx = 10 mm.

The box (G 3 mm forward and 1 mm aside, so it floats at heel 1.71° and trim −2.01°) is held at its
hydrostatic attitude for 1 s in the 0.4 × 0.28 m tank 0.16 m deep; h = 2 dx. Every ``every`` s the run
logs the fastest fluid particle (speed, position), the closest fluid pair and the closest fluid–body
pair (in dx, with positions), the fluid pressure range and the box's heave (mm), until ``t_end`` or the run stops. Variants
(``--alpha A``: artificial viscosity; ``--clearance C``: carve the fluid C dx outside the hull instead
of the scenes' 0.25 dx; ``--settle S``: ``body.settle = S``, every fluid velocity damped at S 1/s while
the box is held, a dynamic relaxation of the carved fluid) test suspected causes and a remedy.

Writes results/body_tilted_onset_dx<DX>[_alpha<A>][_clear<C>][_settle<S>].csv.
Run: ``python experiments/body_tilted_onset.py [dx [t_end]] [--alpha A] [--clearance C] [--settle S]``
(two threads).
"""

from __future__ import annotations

import csv
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

import fsiwave.bodies as bodies
from fsiwave.errors import SimulationError
from fsiwave.scenes import build_scene
from fsiwave.scenes.body import scene_body
from fsiwave.scenes.config import load_config
from fsiwave.sph import FLUID, Solver

sys.path.insert(0, str(Path(__file__).resolve().parent))
from body_equilibrium_3d import RESULTS, scene_text, take_option  # noqa: E402

COG_OFFSET = (0.003, 0.001)
HOLD = 1.0
"""The box is held for this long (s), as in body_equilibrium_3d.py's release runs."""


def onset(dx: float = 0.01, t_end: float = 0.6, every: float = 0.05, alpha: float | None = None,
          clearance: float | None = None, settle: float | None = None) -> list:
    """Rows of the onset log (one every ``every`` s, SI units, distances in dx)."""
    if clearance is not None:  # the scenes carve with clearance = dx/4; widen it for this run only
        carve, wider = bodies.outside_body, clearance * dx
        bodies.outside_body = lambda body, points, clearance=0.0: carve(body, points, clearance=wider)
    try:
        text, _ = scene_text(6, dx, 2, HOLD, tank="tight", cog_offset=COG_OFFSET, settle=settle or 0.0)
        scene = build_scene(load_config(text=text))
    finally:
        if clearance is not None:
            bodies.outside_body = carve
    params = scene.params if alpha is None else dataclasses.replace(scene.params, alpha=alpha)
    body = scene_body(scene)
    y_start = float(body.x[1])
    solver = Solver(scene.particles, params, driven=list(scene.driven))
    rows, start, n = [], time.perf_counter(), 0
    while solver.t < t_end - 1e-9:
        n += 1
        try:
            solver.advance(min(n * every, t_end))
        except SimulationError as exc:
            rows.append({"t": solver.t, "status": str(exc)})
            break
        p = solver.particles
        fluid = p.kind == FLUID
        pos, speed = p.pos[fluid], np.linalg.norm(p.vel[fluid], axis=1)
        fastest = int(speed.argmax())
        pair, _ = cKDTree(pos).query(pos, k=2)
        closest = int(pair[:, 1].argmin())
        wall, _ = cKDTree(p.pos[~fluid]).query(pos)
        nearest_wall = int(wall.argmin())
        rows.append({"t": round(solver.t, 6), "status": "running", "max_speed": float(speed[fastest]),
                     "fastest_at": np.round(pos[fastest], 4).tolist(),
                     "min_fluid_pair_dx": float(pair[closest, 1] / dx), "pair_at": np.round(pos[closest], 4).tolist(),
                     "min_fluid_wall_dx": float(wall[nearest_wall] / dx),
                     "wall_pair_at": np.round(pos[nearest_wall], 4).tolist(),
                     "p_min": float(p.pressure[fluid].min()), "p_max": float(p.pressure[fluid].max()),
                     "body_heave_mm": 1e3 * float(body.x[1] - y_start),
                     "wall_seconds": round(time.perf_counter() - start, 1)})
        print(rows[-1], flush=True)
    return rows


def main(argv):
    def option(name):
        value = take_option(argv, name)
        return float(value[0]) if value else None

    alpha, clearance, settle = option("--alpha"), option("--clearance"), option("--settle")
    dx = float(argv[0]) if argv else 0.01
    t_end = float(argv[1]) if len(argv) > 1 else 0.6
    rows = onset(dx, t_end, alpha=alpha, clearance=clearance, settle=settle)
    name = f"body_tilted_onset_dx{dx:g}" + (f"_alpha{alpha:g}" if alpha is not None else "") + \
        (f"_clear{clearance:g}" if clearance is not None else "") + (f"_settle{settle:g}" if settle else "")
    RESULTS.mkdir(exist_ok=True)
    fields = list(dict.fromkeys(k for r in rows for k in r))
    with open(RESULTS / f"{name}.csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main(sys.argv[1:])
