"""Full check: Archimedes — the time-averaged vertical fluid force on a fixed submerged body is ρ g V.

A 0.2 m x 0.1 m box held fixed with its centre 0.2 m below the still surface of a periodic tank
2.0 m long and 0.4 m deep, dx = 0.02 m, for 2 s; the pairwise SPH force on the body particles
(what the dynamics uses) and the surface pressure integral (the readable check) are both
averaged over t > 0.3 s.  Target: within 1 % of ρ g V.  Writes experiments/results/body_archimedes.json
(body_archimedes_dx<DX>_h<H>.json with ``--dx DX`` / ``--h-factor H``).
"""

import json
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fsiwave.constants import GRAVITY as G, WATER_DENSITY as RHO0  # noqa: E402
from fsiwave.scenes.body_tanks import box_polygon, submerged_tank  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_archimedes.json"


def main(t_end=2.0, breadth=0.2, height=0.1, centre_depth=0.2, length=2.0, depth=0.4, dx=0.02, h_factor=None,
         suffix=""):
    from fsiwave.bodies import BodyRecorder
    from fsiwave.sph import Solver

    poly = box_polygon(breadth, height) - np.array([0.0, height / 2])
    particles, params, body = submerged_tank(poly, centre=(length / 2, -centre_depth), dx=dx, length=length,
                                             depth=depth, h_factor=h_factor)
    solver = None
    body.recorder = BodyRecorder(every=25, pressure_source=lambda: None if solver is None else solver.particles.pressure[body.indices])
    start = time.time()
    solver = Solver(particles, params, driven=[body])
    solver.advance(t_end)
    wall = time.time() - start
    data = body.recorder.arrays()
    t = data["time"]
    late = t > 0.3
    buoyancy = RHO0 * G * breadth * height
    fy = data["fluid_force"][late, 1]
    py = data["pressure_force"][late, 1]
    result = {"t_end": t_end, "dx": dx, "h_factor": params.h_factor, "particles": int(particles.n), "steps": int(solver.n_steps),
              "wall_seconds": wall, "rho_g_V": buoyancy,
              "pairwise_Fy_mean_over_rhogV": float(np.mean(fy) / buoyancy),
              "pairwise_Fy_std_over_rhogV": float(np.std(fy) / buoyancy),
              "pressure_Fy_mean_over_rhogV": float(np.nanmean(py) / buoyancy),
              "pairwise_Fx_mean_over_rhogV": float(np.mean(data["fluid_force"][late, 0]) / buoyancy),
              "pairwise_Fy_mean_0.2_0.5_over_rhogV": float(np.mean(data["fluid_force"][(t > 0.2) & (t < 0.5), 1])
                                                          / buoyancy),
              "pairwise_Fy_mean_after_1s_over_rhogV": float(np.mean(data["fluid_force"][t > 1.0, 1]) / buoyancy),
              "fluid_kinetic_energy_end": float(solver.energy()["kinetic"]),
              "Fy_series": [[float(a), float(b)] for a, b in zip(t, data["fluid_force"][:, 1])]}
    OUT.parent.mkdir(exist_ok=True)
    OUT.with_name(OUT.stem + suffix + ".json").write_text(json.dumps(result, indent=1))
    print(f"rho g V = {buoyancy:.2f} N/m; pairwise mean Fy / rho g V = {result['pairwise_Fy_mean_over_rhogV']:.4f} "
          f"(std {result['pairwise_Fy_std_over_rhogV']:.4f}); pressure integral {result['pressure_Fy_mean_over_rhogV']:.4f}; "
          f"mean Fx / rho g V = {result['pairwise_Fx_mean_over_rhogV']:+.4f}; Fy mean over 0.2-0.5 s "
          f"{result['pairwise_Fy_mean_0.2_0.5_over_rhogV']:.4f}, after 1 s {result['pairwise_Fy_mean_after_1s_over_rhogV']:.4f}; "
          f"fluid KE at end {result['fluid_kinetic_energy_end']:.4f} J/m; {particles.n} particles, "
          f"{solver.n_steps} steps, {wall:.0f} s")
    return result


if __name__ == "__main__":
    from cli_options import options

    (dx, h_factor, suffix), args = options(sys.argv[1:])
    main(*(float(a) for a in args[:1]), dx=dx, h_factor=h_factor, suffix=suffix)
