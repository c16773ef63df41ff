"""(a) No decay along the tank: steady amplitude at 16 probes along a pedal tank four wavelengths long.

2D, λ = 1 m, h/λ = 0.1, h/dx = 5 (dx = 0.02 m), deep-water design at ω̄ = 1, steepness 2a/λ = 0.01,
10 periods (3-period ramp), amplitude fitted over the last 4 periods at every probe. A paddle tank's wave
decays with distance from the paddle; here the wave is forced everywhere, so the amplitude along the
tank should be flat up to the probe scatter.

Writes experiments/results/pedal_a_decay.csv and .png.
"""

import sys

import numpy as np
from cli_options import float_option  # noqa: E402
from pedal_common import RESULTS, pyplot, run_case, tank_overrides, write_csv


def main(h_factor=None, suffix=""):
    """``h_factor``: smoothing length / dx (None = the library default); ``suffix`` ends the result names."""
    name = "pedal_a_decay" + suffix
    overrides = tank_overrides(0.1, 5, n_wavelengths=4, h_factor=h_factor)
    scene, result, wall = run_case(overrides)
    rows = [[float(x), float(a) * 1e3, float(p)] for x, a, p in zip(result.probes_x, result.amplitude, result.phase)]
    write_csv(name, ["x_m", "amplitude_mm", "phase_rad"], rows)
    # A linear fit a(x) = a0 (1 + s x) measures any systematic growth or decay along the tank.
    slope, intercept = np.polyfit(result.probes_x, result.amplitude, 1)
    summary = (f"theory {result.theory_amplitude * 1e3:.3f} mm, mean {result.mean_amplitude * 1e3:.3f} mm "
               f"({100 * (result.mean_amplitude / result.theory_amplitude - 1):+.1f} %), spread "
               f"{100 * result.probe_spread:.1f} %, trend {100 * slope / intercept:+.2f} % per m, "
               f"{result.particles} particles, {result.steps} steps, wall {wall:.0f} s, "
               f"{result.particle_steps_per_second:.3g} particle-steps/s")
    print(summary)
    with open(RESULTS / f"{name}_summary.txt", "w") as f:
        f.write(summary + "\n")

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(result.probes_x, result.amplitude * 1e3, "o-", label="SPH steady amplitude")
    ax.axhline(result.theory_amplitude * 1e3, color="k", ls="--", label="linear pedal theory")
    ax.set_ylim(0, 1.5 * max(result.amplitude.max(), result.theory_amplitude) * 1e3)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("amplitude (mm)")
    ax.set_title("pedal tank of 4 wavelengths: amplitude along the tank")
    ax.legend()
    fig.tight_layout()
    fig.savefig(RESULTS / f"{name}.png", dpi=120)


if __name__ == "__main__":
    h_factor, suffix, _ = float_option(sys.argv[1:], "--h-factor", "h", None)
    main(h_factor, suffix)
