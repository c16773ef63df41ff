"""A 2D box released at its equilibrium in still water stays there.

Box 0.32 m x 0.2 m, draft 0.1 m, G at mid-height, heave and pitch free, in a periodic still tank 2.0 m long
and 0.4 m deep (``fsiwave.scenes.body_tanks.still_tank``: the fluid starts on its lattice), 20 s, at dx = 20
and 10 mm. Three boxes: level (symmetric: pitch stays zero by symmetry); trimmed, G 3 mm forward so that it
floats at the hydrostatic trim of −4.8° and pitch is a real test, released at once; and the same trimmed box
held for its first second while the fluid settles round it (``release``: the drifts measured after the
release). Targets: heave drift below 1 % of the draft, pitch (from the equilibrium trim) below 0.2°.
"""

from __future__ import annotations

import time
from typing import Iterator

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

BEAM, HEIGHT, DRAFT, LENGTH, DEPTH = 0.32, 0.2, 0.1, 2.0, 0.4
BOXES = {"level": (0.0, 0.0), "trimmed": (0.003, 0.0), "trimmed_held": (0.003, 1.0)}
"""name: (G's offset towards +x, m; hold time before release, s)."""


def released(name: str, dx: float, t_end: float, release: float) -> dict:
    """The box ``name`` of :data:`BOXES` at spacing ``dx`` (m) for ``t_end`` (s), held for ``release`` (s):
    its largest heave (over the draft) and pitch (deg, from its equilibrium trim) once free."""
    from fsiwave.scenes.body_tanks import box_polygon, still_tank
    from fsiwave.simulation import run_body

    cog_x = BOXES[name][0]
    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=dx, length=LENGTH, depth=DEPTH, draft=DRAFT,
                                         cog=(cog_x, HEIGHT / 2), release_time=release)
    start = time.perf_counter()
    t, motion, force, solver = run_body(particles, params, body, t_end, every=20)
    wall = time.perf_counter() - start
    free = t >= release
    heave = motion[:, 1] - body.hydrostatics.cog_position[1]
    trim = float(np.degrees(body.hydrostatics.trim))  # 0 for the level box
    pitch = np.degrees(motion[:, 4]) - trim
    row = {"box": name, "dx": dx, "t_end": t_end, "release": release, "cog_x": cog_x, "equilibrium_trim_deg": trim,
           "max_abs_heave_over_draft": float(np.max(np.abs(heave[free])) / DRAFT),
           "max_abs_pitch_deg": float(np.max(np.abs(pitch[free]))),
           "end_heave_mm": 1e3 * float(heave[-1]), "end_pitch_deg": float(pitch[-1]),
           "mean_Fy_over_weight": float(np.mean(force[t > 0.1 * t_end, 1]) / (body.mass * GRAVITY)),
           "fluid_kinetic_energy_end": float(solver.energy()["kinetic"]),
           "particles": int(particles.n), "steps": int(solver.n_steps), "wall_s": round(wall, 1),
           "heave_series": [[round(float(a), 4), float(b)] for a, b in zip(t[::5], heave[::5])],
           "pitch_series_deg": [[round(float(a), 4), float(b)] for a, b in zip(t[::5], pitch[::5])]}
    config = tables_toml(tank={"kind": "periodic still tank (body_tanks.still_tank)", "length": LENGTH,
                                           "depth": DEPTH},
                             body={"shape": "box", "beam": BEAM, "height": HEIGHT, "draft": DRAFT,
                                   "cog": [cog_x, HEIGHT / 2], "dofs": ["heave", "pitch"], "release": release},
                             run={"seconds": t_end}, sph=params)
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per box and spacing (smoke: the three boxes at 50 mm for 0.15 s, the held one released at
    0.05 s)."""
    t_end = 0.15 if args.smoke else 20.0
    for dx in (0.05,) if args.smoke else args.dx or (0.02, 0.01):
        for name, (_, release) in BOXES.items():
            yield released(name, dx, t_end, min(release, t_end / 3))
