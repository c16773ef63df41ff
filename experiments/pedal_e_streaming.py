"""(e, continued) 30 periods of a pedal tank: mean level, fluid volume and the streaming mean current.

2D, λ = 1 m, h/λ = 0.1, h/dx = 4, deep-water design at ω̄ = 1, 2a/λ = 0.01, 30 periods (3-period ramp).
A column of 8 velocity probes at x = λ/2 records u(t); the Eulerian mean current is the mean of u over each
5-period block (after the ramp). The scale it is compared with is the Stokes drift at the surface,
a² ω k (deep water), which is the order of the mean flows a viscous orbital motion drives.

Writes experiments/results/pedal_e_streaming.csv (block means), pedal_e_streaming_history.csv and .png.
"""

import math
import sys

import numpy as np
from cli_options import float_option  # noqa: E402
from pedal_common import RESULTS, pyplot, run_case, tank_overrides, write_csv


def main(h_factor=None, suffix=""):
    """``h_factor``: smoothing length / dx (None = the library default); ``suffix`` ends the result names."""
    name = "pedal_e_streaming" + suffix
    overrides = tank_overrides(0.1, 4, periods=30.0, fit=4.0, extra=["output.profile_x=0.5", "output.profile_points=8"], h_factor=h_factor)
    scene, result, wall = run_case(overrides)
    t, period = result.time, scene.period
    u = result.profile["vel"][:, :, 0]
    y = result.profile["y"]
    a, omega, k = result.theory_amplitude, result.omega, 2 * math.pi
    stokes = a * a * omega * k
    rows = []
    for start in range(5, 30, 5):
        sel = (t >= start * period) & (t < (start + 5) * period)
        rows.append([start, start + 5] + [float(v) for v in np.nanmean(u[sel], axis=0) / stokes])
    write_csv(name, ["from_period", "to_period"] + [f"u_mean_over_stokes_y{yi:.4f}" for yi in y], rows)
    vol = result.diagnostics["volume"]
    level = result.diagnostics["mean_level"]
    write_csv(f"{name}_history", ["t_s", "volume_rel_change", "mean_level_mm", "eta_probe0_mm"],
              [[float(ti), float(vi / vol[0] - 1), float(li * 1e3), float(ei * 1e3)]
               for ti, vi, li, ei in zip(t[::4], vol[::4], level[::4], result.eta[::4, 0])])
    late = t >= 25 * period
    summary = (f"30 periods, wall {wall:.0f} s, {result.particles} particles, {result.steps} steps; "
               f"volume change {100 * (vol[-1] / vol[0] - 1):+.3f} %, mean level {level[0] * 1e3:+.3f} -> "
               f"{level[-1] * 1e3:+.3f} mm (amplitude {a * 1e3:.2f} mm); Stokes-drift scale a²ωk = "
               f"{stokes * 1e3:.3f} mm/s; mean u over periods 25-30 ranges "
               f"{np.nanmin(np.nanmean(u[late], axis=0)) * 1e3:+.3f} .. {np.nanmax(np.nanmean(u[late], axis=0)) * 1e3:+.3f}"
               f" mm/s; amplitude over the last 4 periods {result.mean_amplitude * 1e3:.3f} mm "
               f"({100 * (result.mean_amplitude / a - 1):+.1f} % vs theory)")
    print(summary)
    with open(RESULTS / f"{name}_summary.txt", "w") as f:
        f.write(summary + "\n")

    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    axes[0].plot(t / period, (vol / vol[0] - 1) * 100)
    axes[0].set_xlabel("t / T")
    axes[0].set_ylabel("volume change (%)")
    axes[1].plot(t / period, level * 1e3, label="mean level")
    axes[1].plot(t / period, result.eta[:, 0] * 1e3, lw=0.5, alpha=0.6, label="η at probe 0")
    axes[1].set_xlabel("t / T")
    axes[1].set_ylabel("mm")
    axes[1].legend(fontsize=8)
    for row in rows:
        axes[2].plot(row[2:], y / scene.config.tank.depth, "o-", ms=3, label=f"periods {row[0]}-{row[1]}")
    axes[2].axvline(0, color="k", lw=0.8)
    axes[2].set_xlabel("mean u / (a² ω k)")
    axes[2].set_ylabel("y / h")
    axes[2].legend(fontsize=7)
    fig.suptitle("pedal tank, h/λ = 0.1, h/dx = 4, 30 periods" + ("" if h_factor is None else f", h_sml = {h_factor:g} dx"))
    fig.tight_layout()
    fig.savefig(RESULTS / f"{name}.png", dpi=120)


if __name__ == "__main__":
    h_factor, suffix, _ = float_option(sys.argv[1:], "--h-factor", "h", None)
    main(h_factor, suffix)
