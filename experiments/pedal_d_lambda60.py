"""(d) The paper's λ = 60 m case: 8 bottom segments, a 0.88 m pedalling diameter, 1 m particles.

The paper (Fig. 4b) reports a 2 m wave from a 0.88 m-diameter pedalling motion at λ = 60 m and f = 0.8 Hz, but
f = 0.8 Hz is the deep-water frequency of λ = g/(2π f²) = 2.44 m, not of 60 m (√(g k)/2π = 0.161 Hz); the
depth is not given. Here h = 6 m (h/λ = 0.1, the paper's Fig. 6 depth) and the orbit is prescribed
(``wave.pedal_diameter = 0.88``), so the linear pedal theory (with the SPH viscosity) predicts the amplitude
and the SPH run measures it, at three forcing frequencies: the deep-water ω̄ = 1, the printed 0.8 Hz, and
the ω̄ at which the inviscid theory gives the reported gain 2 m / 0.44 m.

Writes experiments/results/pedal_d_lambda60.csv and .png.
"""

import math

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.theory import dispersion_omega, inviscid_pedal_gain
from pedal_common import RESULTS, pyplot, run_case, write_csv

WAVELENGTH, DEPTH, DIAMETER, DX = 60.0, 6.0, 0.88, 1.0


def omega_bar_for_gain(gain, kh):
    """The ω̄ below resonance where the inviscid gain |η/y_b| = 1/|cosh kh − sinh kh/ω̄²| equals ``gain``."""
    return math.sqrt(math.sinh(kh) / (math.cosh(kh) - 1.0 / gain))


def main():
    k = 2 * math.pi / WAVELENGTH
    kh = k * DEPTH
    omega_deep = math.sqrt(GRAVITY * k)
    cases = {
        "deep-water ω̄ = 1": 1.0,
        "f = 0.8 Hz as printed": 2 * math.pi * 0.8 / omega_deep,
        "ω̄ for the reported gain": omega_bar_for_gain(2.0 / (0.5 * DIAMETER), kh),
    }
    rows = []
    print(f"λ = {WAVELENGTH} m: deep-water f = {omega_deep / 2 / math.pi:.4f} Hz; free wave at h = {DEPTH} m: "
          f"f = {float(dispersion_omega(k, DEPTH)) / 2 / math.pi:.4f} Hz; f = 0.8 Hz is the deep-water "
          f"frequency of λ = {GRAVITY / (2 * math.pi * 0.8 ** 2):.3f} m")
    for name, omega_bar in cases.items():
        for bottom in ("segments", "continuous"):
            if bottom == "continuous" and name != "deep-water ω̄ = 1":
                continue
            overrides = [f"tank.depth={DEPTH}", f"tank.length={WAVELENGTH}", f"wave.wavelength={WAVELENGTH}",
                         "wave.amplitude=2.0", f"wave.pedal_diameter={DIAMETER}", f"wave.omega_bar={omega_bar!r}",
                         f"wave.bottom={bottom}", "wave.segments=8", f"sph.dx={DX}", "run.periods=10",
                         "wave.ramp_periods=3", "output.fit_periods=4", "output.probes_x=[7.5, 22.5, 37.5, 52.5]"]
            scene, result, wall = run_case(overrides)
            inviscid = float(inviscid_pedal_gain(kh, omega_bar)) * 0.5 * DIAMETER
            row = [name, bottom, omega_bar, result.omega / 2 / math.pi, inviscid, result.theory_amplitude,
                   result.mean_amplitude, result.mean_amplitude / DIAMETER, result.theory_amplitude / DIAMETER,
                   100 * result.probe_spread, result.particles, wall]
            rows.append(row)
            print(" | ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in row), flush=True)
    write_csv("pedal_d_lambda60", ["case", "bottom", "omega_bar", "f_Hz", "inviscid_theory_m", "viscous_theory_m",
                                   "sph_m", "sph_gain_eta_over_D", "theory_gain_eta_over_D", "probe_spread_pct",
                                   "particles", "wall_s"], rows)

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    wb = np.linspace(0.3, 5.2, 400)
    ax.semilogy(wb, inviscid_pedal_gain(kh, wb) * 0.5, "k-", lw=1, label="inviscid theory η/D")
    for row in rows:
        marker = "o" if row[1] == "segments" else "s"
        ax.semilogy(row[2], row[7], marker, label=f"SPH {row[0]} ({row[1]})")
        ax.semilogy(row[2], row[8], "x", color="k")
    ax.axhline(2.0 / DIAMETER, color="r", ls=":", lw=1, label="paper: 2 m / 0.88 m")
    ax.set_xlabel("ω̄ = ω / √(g k)")
    ax.set_ylabel("η / D")
    ax.set_title("λ = 60 m, h = 6 m, D = 0.88 m, 8 segments (x: viscous theory)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(RESULTS / "pedal_d_lambda60.png", dpi=120)


if __name__ == "__main__":
    main()
