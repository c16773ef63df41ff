"""Pedal tank forced far above resonance (ω̄ = 2): accuracy vs resolution for two smoothing lengths.

2D, λ = 1 m, h = 0.1 m, a = 10 mm, deep-water design at ω = 2√(gk), steady start, 4 periods, fit over the
last 3, four probes. Far from the free-wave frequency the forced response is only weakly sensitive to the
SPH dispersion error (δη/η ≈ 0.33 δω₀/ω₀ here), so these runs show the accuracy of the rest of the tank
(bed forcing, surface measure) — the reference for how much of the error at ω̄ = 1 is the amplified
dispersion error. Writes experiments/results/pedal_offresonance.csv.
"""

import sys
import time

from pedal_common import write_csv
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation

CASES = ((1.3, (5, 10, 20)), (2.0, (5, 10, 20)))


def run(h_factor, n):
    """One case (smoothing length / dx, particles over the depth); returns the CSV row."""
    config = load_config(overrides=[
        "tank.depth=0.1", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0.01", "wave.omega_bar=2.0",
        "wave.start=steady", "run.periods=4", "output.fit_periods=3", f"sph.dx={0.1 / n!r}",
        f"sph.h_factor={h_factor!r}", "output.probes_x=[0.125, 0.375, 0.625, 0.875]", "sph.threads=1"])
    start = time.perf_counter()
    r = Simulation(build_scene(config), write=False, progress=False).run()
    return [h_factor, n, r.theory_amplitude * 1e3, r.mean_amplitude * 1e3,
            100 * (r.mean_amplitude / r.theory_amplitude - 1), 100 * r.probe_spread, r.particles, r.steps,
            time.perf_counter() - start]


if __name__ == "__main__":
    factors = [float(v) for v in sys.argv[1:]] or [c[0] for c in CASES]
    rows = []
    for h_factor, resolutions in CASES:
        if h_factor in factors:
            for n in resolutions:
                rows.append(run(h_factor, n))
                print(rows[-1], flush=True)
    write_csv("pedal_offresonance" + ("" if len(factors) == len(CASES) else f"_{factors[0]:g}"),
              ["h_factor", "h_over_dx", "theory_mm", "sph_mm", "error_pct", "probe_spread_pct", "particles", "steps",
               "wall_s"], rows)
