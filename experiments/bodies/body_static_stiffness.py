"""SPH hydrostatic stiffness: a 2D box held fixed off its equilibrium (tilted 2°, or 20 mm deeper).

Box 0.32 m x 0.2 m, draft 0.1 m, G at mid-height, held fixed in a periodic still tank 1.6 m long and 0.3 m deep,
dx = 20 mm, 0.5 s (0.4 s for the deeper box); the time-averaged fluid force (minus the weight) and moment about
G over t > 0.15 s against the exact nonlinear hydrostatic values of the clipped section
(``fsiwave.bodies.hydrostatics_at_pose``).
"""

from __future__ import annotations

import math
import time
from typing import Iterator

from fsiwave.constants import GRAVITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

BEAM, HEIGHT, DRAFT, LENGTH, DEPTH = 0.32, 0.2, 0.1, 1.6, 0.3
POSES = {"tilted": (2.0, 0.0, 0.5), "deeper": (0.0, -0.02, 0.4)}
"""name: (pitch, deg; heave, m; duration, s)."""


def held(name: str, dx: float, pitch_deg: float, heave: float, t_end: float) -> dict:
    """The box held at ``pitch_deg`` and ``heave`` (m) off its equilibrium at spacing ``dx`` (m) for ``t_end``
    (s): the SPH net vertical force (N/m) and moment about G (N·m/m) beside the exact hydrostatic ones."""
    from fsiwave.bodies import hydrostatics_at_pose
    from fsiwave.scenes.body_tanks import box_polygon, still_tank
    from fsiwave.simulation import run_body

    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=dx, length=LENGTH, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, HEIGHT / 2), dofs=(), pitch_offset=math.radians(pitch_deg),
                                         heave_offset=heave)
    exact = hydrostatics_at_pose(body.outline, body._cog_body, body.x, body.rotation)
    start = time.perf_counter()
    t, _, force, solver = run_body(particles, params, body, t_end, every=5)
    wall = time.perf_counter() - start
    moment = body.recorder.arrays()["fluid_moment"][:, 1]
    late = t > 0.3 * t_end  # 0.15 s of 0.5 s: past the start-up pressure waves
    weight = body.mass * GRAVITY
    exact_fy, exact_mz = float(exact.buoyancy - weight), float(exact.moment_about_cog[2])
    sph_fy, sph_mz = float(force[late, 1].mean() - weight), float(moment[late].mean())
    row = {"pose": name, "dx": dx, "pitch_deg": pitch_deg, "heave": heave, "t_end": t_end,
           "exact_net_Fy": exact_fy, "sph_net_Fy": sph_fy, "Fy_ratio": sph_fy / exact_fy if abs(exact_fy) > 1e-6 * weight else None,
           "exact_Mz": exact_mz, "sph_Mz": sph_mz, "sph_Mz_std": float(moment[late].std()),
           "Mz_ratio": sph_mz / exact_mz if abs(exact_mz) > 1e-6 * weight * BEAM else None,
           "particles": int(particles.n), "steps": int(solver.n_steps), "wall_s": round(wall, 1)}
    config = tables_toml(tank={"kind": "periodic still tank (body_tanks.still_tank)", "length": LENGTH,
                                           "depth": DEPTH},
                             body={"shape": "box, held fixed", "beam": BEAM, "height": HEIGHT, "draft": DRAFT,
                                   "cog": [0.0, HEIGHT / 2], "pitch_offset_deg": pitch_deg, "heave_offset": heave},
                             run={"seconds": t_end}, sph=params)
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per pose and spacing (smoke: both poses at 50 mm for 0.1 s)."""
    for dx in (0.05,) if args.smoke else args.dx or (0.02,):
        for name, (pitch_deg, heave, t_end) in POSES.items():
            yield held(name, dx, pitch_deg, heave, 0.1 if args.smoke else t_end)
