"""(b) Depth robustness (paper Fig. 4c): normalised surface profiles for h/λ = 0.025, 0.05, 0.1, 0.15.

2D pedal tanks one wavelength long (λ = 1 m), h/dx = 6 (4 at h/λ = 0.025, where 6 would need 2160 particles), deep-water design at ω̄ = 1, 2a/λ = 0.01
(the paper's 2 % amplitude would break at h/λ = 0.025: Miche's limit there is 2a/λ = 0.022), 8 periods.
The surface η(x) along the tank at the last sample is divided by the fitted steady amplitude and compared
with the linear profile cos(kx − ωt + φ) (φ from the fit): a robust method gives the same shape at every
depth. Reported: amplitude vs theory and the rms deviation of the normalised profile from the cosine.

Writes experiments/results/pedal_b_depths.csv, pedal_b_depths_profiles.csv and .png.
"""

import math

import numpy as np

from pedal_common import RESULTS, pyplot, run_case, tank_overrides, write_csv

RATIOS = (0.025, 0.05, 0.1, 0.15)


def main():
    rows, profiles = [], {}
    for ratio in RATIOS:
        # The same runs as the middle resolution of pedal_e_accuracy.py (reused from its cache when present).
        scene, result, wall = run_case(tank_overrides(ratio, 4 if ratio < 0.05 else 6))
        surface_x, surface_eta, t = (result.records[k] for k in ("surface_x", "surface_eta", "surface_t"))
        k, omega = 2 * math.pi, result.omega
        # Phase of the wave at x = 0 from the probe fits: η ≈ a cos(kx − ωt + ψ) with ψ = phase_j − k x_j.
        psi = np.angle(np.mean(np.exp(1j * (result.phase - k * result.probes_x))))
        linear = np.cos(k * surface_x - omega * t + psi)
        mean_level = np.mean(surface_eta)
        normalised = (surface_eta - mean_level) / result.mean_amplitude
        rms = float(np.sqrt(np.mean((normalised - linear) ** 2)))
        profiles[ratio] = (surface_x, normalised, linear)
        rows.append([ratio, scene.config.sph.dx, result.particles, result.theory_amplitude * 1e3,
                     result.mean_amplitude * 1e3, 100 * (result.mean_amplitude / result.theory_amplitude - 1),
                     100 * result.probe_spread, rms, wall])
        print(" ".join(f"{v:.4g}" for v in rows[-1]), flush=True)
    write_csv("pedal_b_depths", ["h_over_lambda", "dx_m", "particles", "theory_mm", "measured_mm", "error_pct",
                                 "probe_spread_pct", "profile_rms_vs_cosine", "wall_s"], rows)
    x = profiles[RATIOS[0]][0]
    write_csv("pedal_b_depths_profiles", ["x_over_lambda"] + [f"eta_norm_h{r:g}" for r in RATIOS],
              [[float(xi)] + [float(profiles[r][1][i]) for r in RATIOS] for i, xi in enumerate(x)])

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for ratio in RATIOS:
        xs, norm, linear = profiles[ratio]
        # Shift every profile so that its crest phase is at x = 0, as in the paper's figure.
        shift = -np.angle(np.sum(norm * np.exp(-2j * math.pi * xs))) / (2 * math.pi)
        ax.plot(np.mod(xs - shift, 1.0), norm, ".", ms=3, label=f"h/λ = {ratio:g}")
    xx = np.linspace(0, 1, 200)
    ax.plot(xx, np.cos(2 * math.pi * xx), "k-", lw=1, label="cos kx")
    ax.set_xlabel("x / λ (crest at 0)")
    ax.set_ylabel("η / η_fit")
    ax.set_title("normalised surface profiles, h/dx = 6 (4 at h/λ = 0.025)")
    ax.legend(fontsize=8, ncol=3)
    fig.tight_layout()
    fig.savefig(RESULTS / "pedal_b_depths.png", dpi=120)


if __name__ == "__main__":
    main()
