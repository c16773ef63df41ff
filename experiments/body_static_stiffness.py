"""SPH hydrostatic stiffness: a 2D box held fixed off its equilibrium (tilted 2°, or 20 mm deeper).

Box 0.32 m x 0.2 m, draft 0.1 m, G at mid-height, periodic still tank 1.6 m x 0.3 m, dx = 0.02 m,
0.4-0.5 s; the time-averaged fluid force (minus the weight) and moment about G over t > 0.15 s are
compared with the exact nonlinear hydrostatic values of the clipped section
(``fsiwave.bodies.hydrostatics_at_pose``).  Writes experiments/results/body_static_stiffness.json.
"""

import json
import math
import pathlib
import sys


sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fsiwave.constants import GRAVITY as G  # noqa: E402
from fsiwave.scenes.body_tanks import box_polygon, still_tank  # noqa: E402
from fsiwave.simulation import run_body as run  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_static_stiffness.json"


def case(pitch_deg=0.0, heave=0.0, t_end=0.5):
    from fsiwave.bodies import hydrostatics_at_pose

    particles, params, body = still_tank(box_polygon(0.32, 0.2), dx=0.02, length=1.6, depth=0.3, draft=0.1,
                                         cog=(0.0, 0.1), dofs=(), pitch_offset=math.radians(pitch_deg),
                                         heave_offset=heave)
    exact = hydrostatics_at_pose(body.outline, body._cog_body, body.x, body.rotation)
    t, motion, force, solver = run(particles, params, body, t_end, every=5)
    moment = body.recorder.arrays()["fluid_moment"][:, 1]
    late = t > 0.15
    return {"pitch_deg": pitch_deg, "heave": heave, "exact_net_Fy": float(exact.buoyancy - body.mass * G),
            "exact_Mz": float(exact.moment_about_cog[2]), "sph_net_Fy": float(force[late, 1].mean() - body.mass * G),
            "sph_Mz": float(moment[late].mean()), "sph_Mz_std": float(moment[late].std())}


if __name__ == "__main__":
    results = [case(pitch_deg=2.0), case(heave=-0.02, t_end=0.4)]
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(results, indent=1))
    for r in results:
        print(f"pitch {r['pitch_deg']} deg, heave {r['heave']} m: net Fy SPH {r['sph_net_Fy']:.2f} vs exact "
              f"{r['exact_net_Fy']:.2f} N/m; Mz SPH {r['sph_Mz']:.4f} (std {r['sph_Mz_std']:.3f}) vs exact "
              f"{r['exact_Mz']:.4f} N m/m")
