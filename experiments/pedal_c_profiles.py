"""(c) Through-depth velocity amplitude profiles: SPH against Airy deep-water theory and the viscous pedal theory.

2D pedal tank, λ = 1 m, h/λ = 0.1 (the paper's Fig. 6 depth), h/dx = 8, deep-water design at ω̄ = 1,
2a/λ = 0.01, 8 periods; a column of 16 velocity probes at x = λ/2 records u, v; their amplitudes |u|, |v|
(fitted at ω over the last 4 periods) are compared with Airy deep water, |u| = |v| = aω e^{ky}, and with
the viscous pedal theory of the designed orbit (``PedalDesign.response.u/v``, ν = the SPH scheme's own).

Writes experiments/results/pedal_c_profiles.csv and .png.
"""

import math

import numpy as np

from pedal_common import RESULTS, pyplot, run_case, tank_overrides, velocity_amplitudes, write_csv


def main():
    overrides = tank_overrides(0.1, 8)  # the finest h/λ = 0.1 case of pedal_e_accuracy.py
    scene, result, wall = run_case(overrides)
    u, v, u_mean = velocity_amplitudes(result, 4)
    y = result.profile["y"]
    a, omega, k = result.theory_amplitude, result.omega, 2 * math.pi
    airy = a * omega * np.exp(k * y)
    design = scene.theory
    u_th, v_th = np.abs(design.response.u(y)), np.abs(design.response.v(y))
    rows = [[float(yi), abs(ui), abs(vi), float(ai), float(ut), float(vt), float(um)]
            for yi, ui, vi, ai, ut, vt, um in zip(y, u, v, airy, u_th, v_th, u_mean)]
    write_csv("pedal_c_profiles", ["y_m", "u_sph_ms", "v_sph_ms", "airy_deep_ms", "u_pedal_theory_ms",
                                   "v_pedal_theory_ms", "u_mean_sph_ms"], rows)
    inner = (y > -0.9 * scene.config.tank.depth) & (y < -0.1 * scene.config.tank.depth)
    err_u = np.abs(np.abs(u[inner]) / u_th[inner] - 1).max()
    err_v = np.abs(np.abs(v[inner]) / v_th[inner] - 1).max()
    shape = a / result.mean_amplitude
    shape_u = np.abs(np.abs(u[inner]) * shape / u_th[inner] - 1).max()
    shape_v = np.abs(np.abs(v[inner]) * shape / v_th[inner] - 1).max()
    summary = (f"max |u| error vs pedal theory {100 * err_u:.1f} %, |v| {100 * err_v:.1f} % (inner 80 % of the depth); "
               f"scaled to the measured surface amplitude: |u| {100 * shape_u:.1f} %, |v| {100 * shape_v:.1f} %; "
               f"mean u {1e3 * u_mean.min():+.2f} .. {1e3 * u_mean.max():+.2f} mm/s; "
               f"surface amplitude {result.mean_amplitude * 1e3:.3f} mm vs theory {a * 1e3:.3f} mm; "
               f"{result.particles} particles, wall {wall:.0f} s")
    print(summary)
    with open(RESULTS / "pedal_c_profiles_summary.txt", "w") as f:
        f.write(summary + "\n")

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 5))
    norm = a * omega
    ax.plot(np.abs(u) / norm, y / scene.config.tank.depth, "o", label="SPH |u|")
    ax.plot(np.abs(v) / norm, y / scene.config.tank.depth, "s", label="SPH |v|")
    # The same profiles scaled to the measured surface amplitude: the shape, free of the amplitude error.
    shape = a / result.mean_amplitude
    ax.plot(np.abs(u) / norm * shape, y / scene.config.tank.depth, "o", mfc="none", label="SPH |u| × a/a_SPH")
    ax.plot(np.abs(v) / norm * shape, y / scene.config.tank.depth, "s", mfc="none", label="SPH |v| × a/a_SPH")
    ax.plot(airy / norm, y / scene.config.tank.depth, "k-", label="Airy deep water e^{ky}")
    ax.plot(u_th / norm, y / scene.config.tank.depth, "--", label="pedal theory |u|")
    ax.plot(v_th / norm, y / scene.config.tank.depth, ":", label="pedal theory |v|")
    ax.set_xlabel("velocity amplitude / (a ω)")
    ax.set_ylabel("y / h")
    ax.set_title("h/λ = 0.1, h/dx = 8")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(RESULTS / "pedal_c_profiles.png", dpi=120)


if __name__ == "__main__":
    main()
