"""The pedal tank in 3D: the 2D accuracy case (h/λ = 0.05, 4 particles over the depth, h_sml = 2 dx, steady
start, ω̄ = 1 deep-water design, 6 periods, fit over the last 4) extruded across a periodic width of
0.175 m (14 spacings, the narrowest periodic width this kernel support allows), against the viscous pedal
theory at the 3D scheme's ν = α h c₀/10. The 2D run of the same tank: +1.8 % (pedal_accuracy_fixed.md).

Writes experiments/results/pedal_3d.csv. Run: ``python experiments/pedal_3d.py [THREADS]``.
"""

import sys
import time

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from pedal_common import write_csv


def main(threads=1):
    overrides = ["tank.dim=3", "tank.width=0.175", "tank.sides=periodic", "tank.depth=0.05", "tank.length=1.0",
                 "wave.wavelength=1.0", "wave.amplitude=0.005", "sph.dx=0.0125", "sph.h_factor=2.0",
                 "wave.start=steady", "run.periods=6", "output.fit_periods=4",
                 "output.probes_x=[0.125, 0.375, 0.625, 0.875]", f"sph.threads={threads}"]
    scene = build_scene(load_config(overrides=overrides))
    start = time.perf_counter()
    result = Simulation(scene, write=False, progress=False).run()
    wall = time.perf_counter() - start
    error = result.mean_amplitude / result.theory_amplitude - 1
    row = [result.particles, result.steps, result.theory_amplitude * 1e3, result.mean_amplitude * 1e3, 100 * error,
           100 * result.probe_spread, int(np.max(result.diagnostics["leaked"])), scene.info["nu_effective"], wall,
           threads]
    write_csv("pedal_3d", ["particles", "steps", "theory_mm", "sph_mm", "error_pct", "probe_spread_pct", "leaked_max",
                           "nu_effective_m2s", "wall_s", "threads"], [row])
    print(f"3D pedal tank: {result.particles} particles, {result.steps} steps, theory {row[2]:.3f} mm, SPH "
          f"{row[3]:.3f} mm ({row[4]:+.1f} %), spread {row[5]:.1f} %, leaked {row[6]}, {wall:.0f} s on {threads} "
          "thread(s)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1)
