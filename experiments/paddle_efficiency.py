"""Experiment (b): paddle efficiency ε = a/s = H/S (a the radiated amplitude, s = S/2 the paddle's
displacement amplitude at the still-water level) against h/λ for a piston and a floor-hinged flap: SPH at
three depths against Biésel's transfer function (the curve over 0.02 <= h/λ <= 1).

λ = 1 m, H/λ = 0.04 (0.018 for the shallow flap, whose stroke would otherwise exceed the depth), h/λ = 0.08, 0.24, 0.6 with λ/dx = 100, 50, 40 (h/dx = 8, 12, 24; H/dx = 4, 2, 1.6).
The generated amplitude is the fit a0 exp(-δx) over λ/2..1.5λ extrapolated to the paddle, which removes
the scheme's numerical decay; the raw mean over λ..1.5λ is reported too. Writes results/paddle_efficiency.csv,
results/paddle_efficiency_theory.csv and results/paddle_efficiency.png.
Run: python experiments/paddle_efficiency.py [piston|flap]
"""

from __future__ import annotations

import csv
import math
import sys

import numpy as np

from fsiwave.theory import flap_height_to_stroke, piston_height_to_stroke
from paddle_common import RESULTS, decay_fit, paddle_toml, run_text, write_rows

WAVELENGTH = 1.0
CASES = ((0.08, 100), (0.24, 50), (0.6, 40))  # (h/λ, λ/dx)


def biesel(paddle, h_over_lambda):
    kh = 2 * math.pi * np.asarray(h_over_lambda, dtype=float)
    return piston_height_to_stroke(kh) if paddle == "piston" else flap_height_to_stroke(kh, 0.0)


def run_case(paddle, h_over_lambda, n_per_wavelength):
    dx = WAVELENGTH / n_per_wavelength
    depth = round(h_over_lambda * WAVELENGTH / dx) * dx
    kh = 2 * math.pi * depth / WAVELENGTH
    cg_over_c = 0.5 * (1 + 2 * kh / math.sinh(2 * kh))
    periods = math.ceil(3.5 + 1.5 / cg_over_c)
    probes = np.arange(0.25, 1.5001, 0.05) * WAVELENGTH
    # H/λ = 0.04, or less where that stroke would exceed 0.7 h (the scene refuses S > h): the shallow flap
    amplitude = min(0.02 * WAVELENGTH, 0.35 * depth * float(biesel(paddle, depth / WAVELENGTH)))
    text = paddle_toml(paddle, depth, WAVELENGTH, amplitude, dx, 2.25 * WAVELENGTH, "damping",
                       0.75 * WAVELENGTH, periods=float(periods), ramp=1.5, fit=2.0, probes=probes)
    scene, result, wall = run_text(text, f"paddle_efficiency_{paddle}_{h_over_lambda:.3g}")
    x, amp = result.probes_x, result.amplitude
    a0, delta = decay_fit(x, amp, 0.5 * WAVELENGTH, 1.5 * WAVELENGTH)
    half_stroke = 0.5 * scene.info["stroke"]
    raw = float(np.mean(amp[(x >= WAVELENGTH) & (x <= 1.5 * WAVELENGTH)]))
    row = dict(paddle=paddle, h_over_lambda=depth / WAVELENGTH, kh=kh, dx=dx, depth_over_dx=depth / dx,
               wave_height_over_dx=2 * amplitude / dx,
               stroke=2 * half_stroke, efficiency_biesel=scene.info["height_to_stroke"],
               efficiency_sph_x0=a0 / half_stroke, efficiency_sph_1_1p5=raw / half_stroke,
               error_x0=a0 / scene.theory_amplitude - 1, error_1_1p5=raw / scene.theory_amplitude - 1,
               decay_per_wavelength=delta * WAVELENGTH, particles=result.particles, steps=result.steps,
               wall_seconds=wall)
    print(row, flush=True)
    return row


def main(argv):
    paddles = argv[1:] or ["piston", "flap"]
    RESULTS.mkdir(parents=True, exist_ok=True)
    grid = np.geomspace(0.02, 1.0, 60)
    with open(RESULTS / "paddle_efficiency_theory.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["h_over_lambda", "piston_H_over_S", "flap_H_over_S"])
        for g, p, f in zip(grid, biesel("piston", grid), biesel("flap", grid)):
            w.writerow([g, p, f])
    for paddle in paddles:
        rows = [run_case(paddle, r, n) for r, n in CASES]
        write_rows(RESULTS / f"paddle_efficiency_{paddle}.csv", rows)
    plot()


def plot():
    """Figure from the CSV files present (either paddle may be missing)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    grid = np.geomspace(0.02, 1.0, 200)
    fig, ax = plt.subplots(figsize=(6, 4))
    for paddle, colour in (("piston", "C0"), ("flap", "C1")):
        ax.plot(grid, biesel(paddle, grid), color=colour, label=f"{paddle}: Biésel")
        path = RESULTS / f"paddle_efficiency_{paddle}.csv"
        if path.exists():
            rows = list(csv.DictReader(open(path)))
            hl = [float(r["h_over_lambda"]) for r in rows]
            ax.plot(hl, [float(r["efficiency_sph_x0"]) for r in rows], "o", color=colour,
                    label=f"{paddle}: SPH (extrapolated to the paddle)")
            ax.plot(hl, [float(r["efficiency_sph_1_1p5"]) for r in rows], "x", color=colour,
                    label=f"{paddle}: SPH (mean over λ..1.5λ)")
    ax.set_xscale("log")
    ax.set_xlabel("h / λ")
    ax.set_ylabel("ε = a / s = H / S")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(RESULTS / "paddle_efficiency.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv)
