"""Piston-wave amplitude along a 2D paddle tank at two smoothing lengths (h = 1.3 dx and 2.0 dx).

The same tank (h = 0.24 m, λ = 1 m, a = 20 mm, dx = 10 mm, damping zone, 7 periods) is run with
``sph.h_factor`` 1.3 and 2.0; the fitted amplitude at gauges 0.5–2 m from the paddle, divided by the
Biésel target, goes to ``results/paddle_smoothing_length.csv`` and a Markdown table. Usage:
``python experiments/paddle_smoothing_length.py [h_factor ...]`` (about 7 minutes per run on 2 cores).
"""

from __future__ import annotations

import sys
import time

from paddle_common import RESULTS, paddle_toml, write_rows

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation

PROBES = [round(0.5 + 0.25 * i, 3) for i in range(7)]


def run(h_factor: float):
    """Run the tank at one smoothing length; return (probe x, amplitude / target, wall s, particle-steps)."""
    out = RESULTS / f"paddle_smoothing_h{h_factor:g}.h5"
    text = paddle_toml(paddle="piston", dx=0.01, length=3.0, periods=7.0, probes=PROBES, out=str(out))
    scene = build_scene(load_config(None, overrides=[f"sph.h_factor={h_factor}"], text=text))
    start = time.perf_counter()
    result = Simulation(scene, out, progress=False).run()
    wall = time.perf_counter() - start
    return result.probes_x, result.amplitude / scene.target_amplitude, wall, result.particles * result.steps


def main(factors):
    rows = []
    for h_factor in factors:
        xs, ratio, wall, work = run(h_factor)
        for x, r in zip(xs, ratio):
            rows.append({"h_factor": h_factor, "x_m": float(x), "amplitude_over_biesel": float(r),
                         "wall_s": round(wall, 1), "particle_steps": int(work)})
        print(f"h = {h_factor:g} dx: " + " ".join(f"{r:.3f}" for r in ratio) + f"  ({wall:.0f} s)", flush=True)
    write_rows(RESULTS / "paddle_smoothing_length.csv", rows)


if __name__ == "__main__":
    main([float(a) for a in sys.argv[1:]] or [1.3, 2.0])
