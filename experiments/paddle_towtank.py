"""Experiment (a): the paper's tow tank (Fig. 3b): normalised amplitude vs distance from a floor-hinged flap
at three particle diameters, and the spacing that keeps the loss below 10 % over six wavelengths.

The paper's tank: L = 520 m, h = 40 m, λ ≈ 60 m, amplitude 2 m near the paddle, floor-hinged flap, a sloping
beach (here the damping zone over the last wavelength inside L, which reflects less and costs fewer
particles). Spacings D = 4, 2.857 and 2 m (λ/D = 15, 21, 30; H/D = 1, 1.4, 2: what this shared two-core
machine could run in the time available), 16 periods (ramp 2, fit over the last 2): the wave has
reached six wavelengths and is steady there. The paper's D ≈ 0.1 m (λ/D = 600)
would need about 2.1 million particles and 0.9 million steps here (2·10^12 particle-steps, months on two
cores), so the required spacing is extrapolated from the three runs: from the loss over six wavelengths,
1 - a(6.5λ)/a(0.5λ), the exponential decay rate δ = -ln(1 - loss)/(6λ) is fitted as C D^p and solved for
a 10 % loss.

Writes results/paddle_towtank.csv (amplitude vs distance per D), results/paddle_towtank_loss.csv,
results/paddle_towtank.png and the run files. ``--h2``: the paddle acceptance setting, h_sml = 2 dx and
α = 0.002, instead of the library's 1.3 dx and 0.01 (every file name ends ``_h2``).
Run: python experiments/paddle_towtank.py [--h2] [D ...]
"""

from __future__ import annotations

import csv
import math
import sys

import numpy as np

from paddle_common import RESULTS, paddle_toml, run_text, write_rows

LENGTH, DEPTH, WAVELENGTH, AMPLITUDE = 520.0, 40.0, 60.0, 2.0
SPACINGS = (4.0, 40.0 / 14.0, 2.0)
#: file-name suffix -> (h_factor, alpha): the library's defaults, and the paddle acceptance setting
SETTINGS = {"": (None, 0.01), "_h2": (2.0, 0.002)}


def run_spacing(dx, suffix=""):
    probes = np.arange(15.0, 420.0 + 1e-9, 7.5)
    h_factor, alpha = SETTINGS[suffix]
    text = paddle_toml("flap", DEPTH, WAVELENGTH, AMPLITUDE, dx, LENGTH, "damping", WAVELENGTH, periods=16.0,
                       ramp=2.0, fit=2.0, probes=probes, h_factor=h_factor, alpha=alpha)
    scene, result, wall = run_text(text, f"paddle_towtank_D{dx:.3g}{suffix}")
    return scene, result, wall


def loss_over_six(x, amp):
    """1 - a(6.5 λ)/a(0.5 λ) from the fitted amplitudes averaged over ±λ/4 around each station."""
    def around(x0):
        sel = np.abs(x - x0) <= WAVELENGTH / 4
        return float(np.mean(amp[sel]))
    return 1.0 - around(6.5 * WAVELENGTH) / around(0.5 * WAVELENGTH)


def main(argv):
    args = list(argv[1:])
    suffix = "_h2" if "--h2" in args else ""
    spacings = [float(a) for a in args if a != "--h2"] or list(SPACINGS)
    RESULTS.mkdir(parents=True, exist_ok=True)
    rows, losses = [], []
    for dx in spacings:
        cache = RESULTS / f"paddle_towtank_D{dx:.4g}{suffix}.csv"
        if cache.exists():  # one file per spacing, so that a long series can be run in pieces
            part = list(csv.DictReader(open(cache)))
            rows += [dict(D=float(q["D"]), x=float(q["x"]), amplitude=float(q["amplitude"]),
                          normalised=float(q["normalised"])) for q in part if q["x"] != ""]
            losses.append({k: float(v) for k, v in part[0].items() if k.startswith("run_")})
            losses[-1] = {k[4:]: v for k, v in losses[-1].items()}
            continue
        scene, result, wall = run_spacing(dx, suffix)
        x, amp = result.probes_x, result.amplitude
        loss = loss_over_six(x, amp)
        print(f"D = {dx:.3g} m: {result.particles} particles, {result.steps} steps, {wall:.0f} s wall, "
              f"loss over 6 λ = {loss * 100:.1f} %, a(0.5λ)/Biésel = "
              f"{np.mean(amp[np.abs(x - 30) <= 15]) / scene.theory_amplitude:.3f}", flush=True)
        summary = dict(D=dx, wavelength_over_D=WAVELENGTH / dx, height_over_D=2 * AMPLITUDE / dx,
                       loss_six_wavelengths=loss, particles=result.particles, steps=result.steps,
                       wall_seconds=wall, biesel_amplitude=scene.theory_amplitude, stroke=scene.info["stroke"])
        losses.append(summary)
        part = [dict(D=dx, x=float(xi), amplitude=float(ai), normalised=float(ai / scene.theory_amplitude))
                for xi, ai in zip(x, amp)]
        rows += part
        with open(cache, "w", newline="") as fh:
            fields = list(part[0]) + [f"run_{k}" for k in summary]
            w = csv.DictWriter(fh, fieldnames=fields)
            w.writeheader()
            for i, q in enumerate(part):
                w.writerow({**q, **({f"run_{k}": v for k, v in summary.items()} if i == 0 else {})})
    write_rows(RESULTS / f"paddle_towtank{suffix}.csv", rows)
    if len(losses) >= 2:
        # The amplitude decays exponentially, a = a0 exp(-delta x), so the loss saturates at 100 %: extrapolate
        # the decay rate delta = -ln(1 - loss) / (6 λ), fitted as C D^p, not the loss itself.
        d = np.array([r["D"] for r in losses])
        delta = np.array([-math.log(1.0 - r["loss_six_wavelengths"]) / (6 * WAVELENGTH) for r in losses])
        p, logc = np.polyfit(np.log(d), np.log(delta), 1)
        delta10 = -math.log(0.9) / (6 * WAVELENGTH)
        d10 = math.exp((math.log(delta10) - logc) / p)
        for r, dr in zip(losses, delta):
            r["decay_rate_per_m"] = dr
            r["fit_exponent_p"] = p
            r["fit_D_for_10_percent"] = d10
        print(f"decay rate ≈ {math.exp(logc):.3g} D^{p:.2f} 1/m: 10 % loss over six wavelengths needs D ≈ {d10:.3g} m "
              f"(λ/D ≈ {WAVELENGTH / d10:.0f}, H/D ≈ {2 * AMPLITUDE / d10:.0f}, about "
              f"{LENGTH * DEPTH / d10 ** 2:.3g} particles in the full tank)", flush=True)
    write_rows(RESULTS / f"paddle_towtank_loss{suffix}.csv", losses, fields=list(losses[-1]))
    _plot(rows, losses, suffix)


def _plot(rows, losses, suffix=""):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for r in losses:
        sel = [q for q in rows if q["D"] == r["D"]]
        ax.plot([q["x"] / WAVELENGTH for q in sel], [q["normalised"] for q in sel], "o-", ms=3,
                label=f"D = {r['D']:.3g} m (λ/D = {r['wavelength_over_D']:.0f})")
    ax.axhline(0.9, color="k", lw=0.8, ls=":")
    ax.set_xlabel("distance from the flap / λ")
    ax.set_ylabel("a / a_Biésel")
    ax.set_title("Tow tank (h = 40 m, λ = 60 m, a = 2 m): amplitude vs distance"
                 + (" — h = 2 dx, α = 0.002" if suffix == "_h2" else ""), fontsize=9)
    ax.legend()
    fig.tight_layout()
    fig.savefig(RESULTS / f"paddle_towtank{suffix}.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv)
