"""Acceptance run: generated amplitude one to two wavelengths from a piston and a bottom-hinged flap
against Biésel's transfer function at kh ≈ 1.5 with 10 particles per wave height, and the evanescent
near field in the first wavelength against ``fsiwave.theory.paddle_near_field`` (experiment (c)).

λ = 1 m, h = 0.24 m (kh = 1.508), H = 0.075 m (H/λ = 0.075, 59 % of the breaking limit), dx = 0.0075 m
(H/dx = 10, λ/dx = 133, h/dx = 32), fluid 2.6 m long with a 0.6 m damping zone, 6 periods (1 period
ramp, fit over the last 1.5: the fully ramped wave has passed 2 λ by then). Writes results/paddle_biesel.csv, results/paddle_near_field.csv and .png, and the run files.
Run: python experiments/paddle_biesel.py [piston|flap] (one paddle per process; both by default, in turn);
``python experiments/paddle_biesel.py plot`` redraws the figure from the CSV files, ``... refit`` measures
the sensitivity of the amplitudes to the fit window and harmonics from the run files.
"""

from __future__ import annotations

import csv
import sys

import numpy as np

from paddle_common import RESULTS, decay_fit, paddle_toml, run_text, write_rows

WAVELENGTH, DEPTH, AMPLITUDE, DX, LENGTH, ABSORBER = 1.0, 0.24, 0.0375, 0.0075, 2.6, 0.6


def probes():
    near = np.arange(0.075, 1.0, 0.025)
    far = np.arange(1.0, 2.0001, 0.1)
    return np.concatenate([near, far])


def run_one(paddle):
    text = paddle_toml(paddle, DEPTH, WAVELENGTH, AMPLITUDE, DX, LENGTH, "damping", ABSORBER, periods=6.0,
                       ramp=1.0, fit=1.5, probes=probes())
    scene, result, wall = run_text(text, f"paddle_biesel_{paddle}")
    x = result.probes_x
    amp = result.amplitude
    design = scene.theory
    theory = np.abs(design.near_field(x))
    band = (x >= 1.0 * WAVELENGTH) & (x <= 2.0 * WAVELENGTH)
    mean_band = float(np.mean(amp[band]))
    a0, delta = decay_fit(x, amp, 0.5, 2.0)
    rows = [dict(paddle=paddle, x=float(xi), amplitude=float(ai), phase=float(pi), theory_abs=float(ti),
                 theory_phase=float(np.angle(ci)))
            for xi, ai, pi, ti, ci in zip(x, amp, result.phase, theory, design.near_field(x))]
    write_rows(RESULTS / f"paddle_near_field_{paddle}.csv", rows)
    summary = dict(paddle=paddle, kh=design.k * DEPTH, height_to_stroke=design.height_to_stroke,
                   stroke=design.stroke, biesel_amplitude=design.amplitude,
                   sph_mean_1_2_wavelengths=mean_band, error_1_2=mean_band / design.amplitude - 1,
                   sph_extrapolated_x0=a0, error_x0=a0 / design.amplitude - 1, decay_per_m=delta,
                   wave_height_over_dx=2 * AMPLITUDE / DX, particles=result.particles, steps=result.steps,
                   wall_seconds=wall)
    print(summary, flush=True)
    return summary


def plot():
    """Near-field figure (experiment c) and amplitude vs distance from the CSV files present."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for paddle, colour in (("piston", "C0"), ("flap", "C1")):
        path = RESULTS / f"paddle_near_field_{paddle}.csv"
        if not path.exists():
            continue
        rows = list(csv.DictReader(open(path)))
        x = np.array([float(r["x"]) for r in rows])
        a = np.array([float(r["amplitude"]) for r in rows])
        th = np.array([float(r["theory_abs"]) for r in rows])
        far = th[-1]
        for ax in axes:
            ax.plot(x / WAVELENGTH, a / far, "o", ms=3, color=colour, label=f"{paddle}: SPH (H/dx = 10)")
            ax.plot(x / WAVELENGTH, th / far, "-", color=colour, label=f"{paddle}: Biésel near field")
    axes[0].set_xlim(0, 1.0)
    axes[0].set_title("first wavelength: evanescent near field")
    axes[1].set_title("amplitude vs distance from the paddle")
    for ax in axes:
        ax.set_xlabel("x / λ")
        ax.set_ylabel("a / a_Biésel (far field)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(RESULTS / "paddle_near_field.png", dpi=120)


def refit():
    """Sensitivity of the measured amplitudes to the fit: window start (periods) and harmonics fitted together,
    from the run files; writes results/paddle_biesel_refit.csv."""
    import h5py

    from fsiwave.analysis.harmonics import fit_harmonic

    rows = []
    for paddle in ("piston", "flap"):
        path = RESULTS / f"paddle_biesel_{paddle}.h5"
        if not path.exists():
            continue
        with h5py.File(path, "r") as f:
            t, eta, x, omega = f["time"][()], f["probes/eta"][()], f["probes/x"][()], float(f.attrs["omega"])
            target = float(f.attrs["theory_amplitude"])
        period = 2 * np.pi / omega
        for start, harmonics in ((4.0, 3), (4.5, 1), (4.5, 3), (5.0, 1), (5.0, 3)):
            a = fit_harmonic(t, eta, omega, t_start=start * period, t_end=t[-1], harmonics=harmonics).amplitude
            a0, delta = decay_fit(x, a, 0.5, 2.0)
            band = (x >= 1.0) & (x <= 2.0)
            rows.append(dict(paddle=paddle, fit_start_periods=start, harmonics=harmonics,
                             mean_1_2_over_biesel=float(np.mean(a[band]) / target), x0_over_biesel=a0 / target,
                             decay_per_m=delta, first_probe_over_biesel=float(a[0] / target)))
    write_rows(RESULTS / "paddle_biesel_refit.csv", rows)
    for r in rows:
        print({k: (round(v, 3) if isinstance(v, float) else v) for k, v in r.items()})


def main(argv):
    if argv[1:] == ["plot"]:
        plot()
        return
    if argv[1:] == ["refit"]:
        refit()
        return
    which = argv[1:] or ["piston", "flap"]
    RESULTS.mkdir(parents=True, exist_ok=True)
    for paddle in which:
        summary = run_one(paddle)
        path = RESULTS / f"paddle_biesel_{paddle}.csv"
        write_rows(path, [summary])
    plot()


if __name__ == "__main__":
    main(sys.argv)
