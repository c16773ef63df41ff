"""Acceptance run of the paddle tank at h_sml = 2 dx: generated amplitude one to two wavelengths from a
piston and a bottom-hinged flap against Biésel's transfer function at kh = 0.7, 1.5 and 3.

Depth 0.24 m in every case, 6 periods (1 period ramp, fit over the last 1.5 with three harmonics), a
damping zone over the last 0.6 λ of a 2.6 λ fluid, probes every 0.05 λ in the first wavelength and every
0.1 λ from 1 to 2 λ. Cases (H = 2a):

* kh = 1.51: λ = 1 m, H = 75 mm (H/λ = 0.075, 59 % of the breaking limit), dx = 7.5 mm (H/dx = 10).
* kh = 3.0: λ = 0.503 m, H = 36 mm (H/λ = 0.072, 51 %), dx = 3.58 mm (H/dx = 10, 67 spacings over the depth).
* kh = 0.7: λ = 2.15 m, H = 48 mm (H/λ = 0.022, 26 %), dx = 9.6 mm (H/dx = 5 only: H/dx = 10 would need
  58 000 particles and 63 000 steps, about 75 min per run on one core).
* ``1.5-gentle``, ``3-gentle``: the kh = 1.51 and 3.0 tanks with half the wave height (H/dx = 5), to
  separate the steepness from the resolution; ``1.5-gentle-fine``: that kh = 1.51 wave at H/dx = 10.
* ``0.7-fine``: the kh = 0.7 wave at H/dx = 10 (dx 4.8 mm); ``3-mid-fine``: kh = 3.0 with H = 25 mm
  (H/λ = 0.050, 35 % of the breaking limit) at H/dx = 10 (dx 2.5 mm, 96 spacings over the depth).

The artificial viscosity α (``--alpha``, default the library's 0.01) sets the loss along the tank: its
ν = α h c₀/8 damps a free wave by about 2νk²/c_g per metre (2.8 % per wavelength at kh = 1.5, 5 % at kh = 3
for α = 0.01), which is what the SPH wave loses.
Writes results/paddle_acceptance.csv (one row per paddle, kh and α) and the run files.
Run: ``python experiments/paddle_acceptance.py [--alpha A] [piston|flap] [0.7|1.5|3|1.5-gentle|3-gentle|1.5-gentle-fine|0.7-fine|3-mid-fine]`` (both paddles and all
kh by default, in turn; several processes can split the list; ``--resume`` continues a run interrupted with
Ctrl-C from its checkpoint, and its wall seconds and steps are then those of the resumed part);
``... table`` prints the CSV as Markdown.
"""

from __future__ import annotations

import csv
import fcntl
import math
import sys

import numpy as np

from paddle_common import RESULTS, decay_fit, paddle_toml, run_text

DEPTH, H_FACTOR, PERIODS = 0.24, 2.0, 6.0
# kh -> (wavelength m, wave height H m, spacings over the depth)
CASES = {"0.7": (2 * math.pi * DEPTH / 0.7, 0.048, 25), "1.5": (1.0, 0.075, 32), "3": (2 * math.pi * DEPTH / 3.0, 0.036, 67),
         # the same resolutions with waves half as steep (H/dx = 5): how much of the deficit is the steepness
         "1.5-gentle": (1.0, 0.0375, 32), "3-gentle": (2 * math.pi * DEPTH / 3.0, 0.018, 67),
         # and the gentler kh = 1.51 wave at ten particles per wave height
         "1.5-gentle-fine": (1.0, 0.0375, 64),
         # kh = 0.7 and 3.0 at ten particles per wave height (kh = 3 at H/λ = 0.05, between the two above)
         "0.7-fine": (2 * math.pi * DEPTH / 0.7, 0.048, 50), "3-mid-fine": (2 * math.pi * DEPTH / 3.0, 0.025, 96)}
FIELDS = ["paddle", "kh", "alpha", "wavelength", "wave_height", "dx", "wave_height_over_dx", "stroke", "biesel_amplitude",
          "mean_1_2_over_biesel", "min_1_2_over_biesel", "max_1_2_over_biesel", "extrapolated_x0_over_biesel",
          "decay_per_wavelength", "particles", "steps", "wall_seconds"]


def run_case(paddle: str, key: str, alpha: float = 0.01, resume: bool = False) -> dict:
    wavelength, height, n_depth = CASES[key]
    dx = DEPTH / n_depth
    probes = np.concatenate([np.arange(0.1, 1.0, 0.05), np.arange(1.0, 2.0001, 0.1)]) * wavelength
    text = paddle_toml(paddle, DEPTH, wavelength, height / 2, dx, 2.6 * wavelength, "damping", 0.6 * wavelength,
                       periods=PERIODS, ramp=1.0, fit=1.5, probes=probes, h_factor=H_FACTOR, alpha=alpha)
    scene, result, wall = run_text(text, f"paddle_acceptance_{paddle}_kh{key}_alpha{alpha:g}", resume=resume)
    x, amp = np.asarray(result.probes_x), np.asarray(result.amplitude)
    design = scene.theory
    ratio = amp[(x >= wavelength - 1e-9) & (x <= 2 * wavelength + 1e-9)] / design.amplitude
    a0, delta = decay_fit(x, amp, 0.5 * wavelength, 2.0 * wavelength)
    row = dict(paddle=paddle, kh=design.k * DEPTH, alpha=alpha, wavelength=wavelength, wave_height=height, dx=dx,
               wave_height_over_dx=height / dx, stroke=design.stroke, biesel_amplitude=design.amplitude,
               mean_1_2_over_biesel=float(ratio.mean()), min_1_2_over_biesel=float(ratio.min()),
               max_1_2_over_biesel=float(ratio.max()), extrapolated_x0_over_biesel=a0 / design.amplitude,
               decay_per_wavelength=1 - math.exp(-delta * wavelength), particles=result.particles,
               steps=result.steps, wall_seconds=wall)
    print({k: (round(v, 4) if isinstance(v, float) else v) for k, v in row.items()}, flush=True)
    return row


def record(row: dict):
    """Add (or replace) the row of one paddle, kh, α, wave height and dx in results/paddle_acceptance.csv."""
    path = RESULTS / "paddle_acceptance.csv"
    with open(RESULTS / ".paddle_acceptance.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # processes running other cases share the file
        _merge(path, row)


def _merge(path, row):
    rows = list(csv.DictReader(open(path))) if path.exists() else []
    rows = [r for r in rows if not (r["paddle"] == row["paddle"] and abs(float(r["kh"]) - row["kh"]) < 1e-6
                                    and float(r["alpha"]) == row["alpha"]
                                    and abs(float(r["wave_height"]) - row["wave_height"]) < 1e-9
                                    and abs(float(r["dx"]) - row["dx"]) < 1e-9)]
    rows.append({k: row[k] for k in FIELDS})
    rows.sort(key=lambda r: (r["paddle"], float(r["kh"]), float(r["alpha"]), float(r["wave_height"]), -float(r["dx"])))
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)


def markdown_table() -> str:
    """The rows of results/paddle_acceptance.csv as a Markdown table."""
    rows = list(csv.DictReader(open(RESULTS / "paddle_acceptance.csv")))
    lines = ["| paddle | kh | α | H/λ | H/dx | mean (min–max) over 1–2 λ | extrapolated to the paddle | loss per λ | "
             "particles | steps | wall s |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        f = {k: float(v) for k, v in r.items() if k != "paddle"}
        lines.append(f"| {r['paddle']} | {f['kh']:.2f} | {f['alpha']:g} | {f['wave_height'] / f['wavelength']:.3f} | "
                     f"{f['wave_height_over_dx']:.0f} | {f['mean_1_2_over_biesel']:.3f} ({f['min_1_2_over_biesel']:.3f}–"
                     f"{f['max_1_2_over_biesel']:.3f}) | {f['extrapolated_x0_over_biesel']:.3f} | "
                     f"{100 * f['decay_per_wavelength']:.1f} % | {f['particles']:.0f} | {f['steps']:.0f} | "
                     f"{f['wall_seconds']:.0f} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    args = sys.argv[1:]
    if args == ["table"]:
        print(markdown_table(), end="")
        sys.exit(0)
    alpha = 0.01
    if "--alpha" in args:
        k = args.index("--alpha")
        alpha = float(args[k + 1])
        del args[k:k + 2]
    resume = "--resume" in args  # continue interrupted runs from their checkpoints
    args = [a for a in args if a != "--resume"]
    paddles = [a for a in args if a in ("piston", "flap")] or ["piston", "flap"]
    keys = [a for a in args if a in CASES] or list(CASES)
    RESULTS.mkdir(parents=True, exist_ok=True)
    for key in keys:
        for paddle in paddles:
            record(run_case(paddle, key, alpha, resume))
