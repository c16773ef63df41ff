"""Where and when the heeled and trimmed 3D box of ``body_equilibrium_3d`` (tight tank) fails at dx = 10 mm.

The box (G 3 mm forward and 1 mm aside, so it floats at heel 1.71° and trim −2.01°) is held at its hydrostatic
attitude for 1 s in the 0.4 x 0.28 m tank 0.16 m deep (``fsiwave.studies.bodies.box3d_scene``). Every 0.05 s
until 0.6 s (or until the run stops) the log gives the fastest fluid particle (speed, position), the closest
fluid pair and the closest fluid-body pair (in dx, with positions), the fluid pressure range and the box's
heave (mm). The setting studied is ``body.settle``: without it (0) the carved fluid round the tilted hull is
left to itself; with 20 1/s every fluid velocity is damped while the box is held, a dynamic relaxation of the
carved fluid (the remedy).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.studies import runner
from fsiwave.studies.bodies import box3d_scene

MESH = Path(__file__).resolve().parents[1] / "hulls_rao" / "box_3d_032.stl"
COG_OFFSET = (0.003, 0.001)
HOLD = 1.0
"""The box is held for this long (s), as in ``body_equilibrium_3d``'s tilted run."""


def onset(dx: float, t_end: float, every: float, settle: float, settled: bool = True) -> dict:
    """The onset log (one entry every ``every`` s up to ``t_end`` s, SI units, distances in dx) of the held
    tilted box at spacing ``dx`` (m) with ``body.settle`` = ``settle`` (1/s); ``settled`` False starts the
    fluid on its lattice."""
    from scipy.spatial import cKDTree

    from fsiwave.errors import SimulationError
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.scenes.body import scene_body
    from fsiwave.sph import FLUID, Solver

    # the solver is advanced here, not by the scene's run: its length only has to hold the scene's fit window
    text = box3d_scene(MESH.as_posix(), dx, max(t_end, 0.5), tank="tight", cog_offset=COG_OFFSET, release=HOLD,
                       settle=settle, settled=settled)
    scene = build_scene(load_config(text=text))
    body = scene_body(scene)
    y_start = float(body.x[1])
    solver = Solver(scene.particles, scene.params, driven=list(scene.driven))
    log, status, start, n = [], "running", time.perf_counter(), 0
    while solver.t < t_end - 1e-9:
        n += 1
        try:
            solver.advance(min(n * every, t_end))
        except SimulationError as exc:
            status = str(exc)
            log.append({"t": solver.t, "status": status})
            break
        p = solver.particles
        fluid = p.kind == FLUID
        pos, speed = p.pos[fluid], np.linalg.norm(p.vel[fluid], axis=1)
        fastest = int(speed.argmax())
        pair, _ = cKDTree(pos).query(pos, k=2)
        closest = int(pair[:, 1].argmin())
        wall, _ = cKDTree(p.pos[~fluid]).query(pos)
        nearest_wall = int(wall.argmin())
        log.append({"t": round(solver.t, 6), "max_speed": float(speed[fastest]),
                    "fastest_at": np.round(pos[fastest], 4).tolist(),
                    "min_fluid_pair_dx": float(pair[closest, 1] / dx), "pair_at": np.round(pos[closest], 4).tolist(),
                    "min_fluid_wall_dx": float(wall[nearest_wall] / dx),
                    "wall_pair_at": np.round(pos[nearest_wall], 4).tolist(),
                    "p_min": float(p.pressure[fluid].min()), "p_max": float(p.pressure[fluid].max()),
                    "body_heave_mm": 1e3 * float(body.x[1] - y_start)})
    row = {"dx": dx, "settle": settle, "t_end": t_end, "status": "complete" if status == "running" else status,
           "reached_s": float(solver.t), "max_speed": max((e.get("max_speed", 0.0) for e in log), default=None),
           "min_fluid_pair_dx": min((e["min_fluid_pair_dx"] for e in log if "min_fluid_pair_dx" in e), default=None),
           "particles": int(scene.particles.n), "steps": int(solver.n_steps),
           "wall_s": round(time.perf_counter() - start, 1), "log": log}
    return runner.stamp(row, scene.config)


def run(args) -> Iterator[dict]:
    """One row per ``body.settle`` (0, 20 1/s) and spacing (smoke: unsettled fluid, no damping, dx = 20 mm,
    logged at 0.02 and 0.04 s)."""
    if args.smoke:
        yield onset(0.02, 0.04, 0.02, 0.0, settled=False)
        return
    for dx in args.dx or (0.01,):
        for settle in (0.0, 20.0):
            yield onset(dx, 0.6, 0.05, settle)
