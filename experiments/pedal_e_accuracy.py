"""(e) Accuracy table: steady amplitude against linear theory at three resolutions for h/λ = 0.05, 0.1, 0.15.

2D pedal tank one wavelength long (λ = 1 m), deep-water design (ω̄ = 1, orbit from the viscous pedal theory
with the SPH scheme's own viscosity), steepness 2a/λ = 0.01, 8 periods with a 3-period ramp, amplitude fitted
over the last 4 periods at four probes. Resolution is given as particles over the depth h/dx. Also recorded:
the drift of the mean level and of the fluid volume, leaked particles, the fit's rms residual / amplitude
(free-wave transients left by the ramp, at ω₀ = √(gk tanh kh) ≠ ω, show up there and in the probe spread),
whether the two halves of the fit window agree within 5 % ("steady"), wall time and particle-steps/s.
The diagnostic columns forced_* / free_* separate, over everything after the ramp, the forced response at ω
from the free wave at the SPH tank's own ω₀ (``forced_and_free``), and give ω₀ relative to linear theory.

Writes experiments/results/pedal_e_accuracy.csv and .png.
"""

import sys

import numpy as np

from fsiwave.theory import dispersion_omega
from pedal_common import RESULTS, forced_and_free, pyplot, run_case, tank_overrides, write_csv

CASES = {0.05: (4, 5, 6), 0.10: (4, 6, 8), 0.15: (6, 9, 12)}


def main(only=None):
    rows = []
    for ratio, resolutions in CASES.items():
        if only is not None and ratio not in only:
            continue
        for n in resolutions:
            scene, result, wall = run_case(tank_overrides(ratio, n))
            vol = result.diagnostics["volume"]
            level = result.diagnostics["mean_level"]
            err = result.mean_amplitude / result.theory_amplitude - 1
            k, h = 2 * np.pi, ratio
            forced, free, omega0 = forced_and_free(result.time, result.eta, result.omega, dispersion_omega(k, h),
                                                   scene.config.wave.ramp_periods * scene.period)
            row = [ratio, n, round(1.0 / scene.config.sph.dx), scene.config.sph.dx, result.particles, result.steps,
                   result.theory_amplitude * 1e3, result.mean_amplitude * 1e3, 100 * err, 100 * result.probe_spread,
                   1e3 * (level[-1] - level[0]), 100 * (vol[-1] / vol[0] - 1), int(result.diagnostics["leaked"].max()),
                   scene.info["nu_effective"], float(np.mean(result.fit.residual)), bool(np.all(result.fit.steady)),
                   float(np.mean(forced)) * 1e3, 100 * (float(np.mean(forced)) / result.theory_amplitude - 1),
                   float(np.mean(free)) * 1e3, omega0 / dispersion_omega(k, h), wall, result.particle_steps_per_second]
            rows.append(row)
            print(" ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in row), flush=True)
    if only is not None:
        return  # a partial pass only fills the run cache; a full pass writes the table
    header = ["h_over_lambda", "h_over_dx", "lambda_over_dx", "dx_m", "particles", "steps", "theory_mm",
              "measured_mm", "error_pct", "probe_spread_pct", "mean_level_drift_mm", "volume_drift_pct",
              "leaked", "nu_effective_m2s", "fit_residual", "steady", "forced_mm", "forced_error_pct", "free_wave_mm",
              "free_omega_sph_over_linear", "wall_s", "particle_steps_per_s"]
    write_csv("pedal_e_accuracy", header, rows)

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    data = np.array([[r[0], r[1], r[8], r[9], r[19]] for r in rows])
    for ratio in CASES:
        sel = data[:, 0] == ratio
        line = ax.errorbar(data[sel, 1], data[sel, 2], yerr=0.5 * data[sel, 3], marker="o", capsize=3,
                           label=f"h/λ = {ratio:g}: fit at ω, last 4 periods")
        ax.plot(data[sel, 1], data[sel, 4], "x--", color=line[0].get_color(), label=f"h/λ = {ratio:g}: forced part")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("particles over the depth h/dx")
    ax.set_ylabel("steady amplitude − theory (%)  (bars: probe spread)")
    ax.set_title("pedal tank, ω̄ = 1, 2a/λ = 0.01")
    ax.legend()
    fig.tight_layout()
    fig.savefig(RESULTS / "pedal_e_accuracy.png", dpi=120)


if __name__ == "__main__":
    # --only 0.05,0.1 runs a subset (to share the work between processes); without it the table is written.
    only = [float(v) for v in sys.argv[sys.argv.index("--only") + 1].split(",")] if "--only" in sys.argv else None
    main(only)
