"""Absorber reflection: the damping zone and a 1:5 plane beach, reflection coefficient |A_R|/|A_I| against
wave period by Mansard & Funke (1980) least-squares separation over five probes (Goda & Suzuki's
two-probe estimate from the first and third probes, and a five-probe fit of two waves that decay at the
scheme's numerical rate, are reported too).

h = 0.24 m, dx = 0.02 m (h/dx = 12), λ = 0.7, 1.0, 1.5 m (kh = 2.15, 1.51, 1.01), H/λ = 0.03 (piston);
a 1.6 m working section, then the absorber: damping zone 1.0 m (automatic strength) or a beach of slope
0.2 whose toe is 1.6 m from the paddle (it reaches the still level 1.2 m further on). Probes at
0.7..1.3 m every 0.15 m; the run lasts until the wave reflected from the absorber has reached the probes
and been steady for two periods. Writes results/paddle_reflection.csv and .png.

``--fine`` is the setting of the paddle acceptance runs instead: dx = 0.01 m (h/dx = 24), h_sml = 2 dx,
α = 0.002, a = 10 mm (H/dx = 2) and λ = 0.7, 1.0, 1.5, 2.0, 3.0 m (kh = 2.15 … 0.50), run files and table
with the suffix ``_fine``; ``--zone-wavelengths N`` makes the damping zone N wavelengths long (suffix
``_zone<N>``) instead of 1.0 m.
Run: python experiments/paddle_reflection.py [--fine] [--zone-wavelengths N] [damping|slope] [λ ...];
``... analyse`` re-derives the table from the run files.
"""

from __future__ import annotations

import csv
import math
import sys
from dataclasses import dataclass, replace

import numpy as np

from fsiwave.analysis.reflection import separate_amplitudes
from fsiwave.theory import dispersion_omega, group_speed
from paddle_common import RESULTS, paddle_toml, run_text, write_rows

DEPTH, WORK = 0.24, 1.6
PROBES = np.array([0.7, 0.85, 1.0, 1.15, 1.3])
ABSORBERS = {"damping": dict(absorber="damping", absorber_length=1.0),
             "slope": dict(absorber="slope", absorber_length=1.5, slope=0.2)}


@dataclass(frozen=True)
class Setting:
    """Resolution and wave of a set of runs: spacing (m), smoothing length / dx (None: the library's),
    artificial viscosity, wave amplitude (m; None: H/λ = 0.03), wavelengths (m), damping-zone length in
    wavelengths (None: the 1.0 m of ``ABSORBERS``) and the file-name suffix."""

    dx: float = 0.02
    h_factor: float | None = None
    alpha: float = 0.01
    amplitude: float | None = None
    wavelengths: tuple = (0.7, 1.0, 1.5)
    zone_wavelengths: float | None = None
    suffix: str = ""

    def wave_amplitude(self, wavelength):
        return 0.015 * wavelength if self.amplitude is None else self.amplitude

    def absorber(self, kind, wavelength):
        spec = dict(ABSORBERS[kind])
        if kind == "damping" and self.zone_wavelengths:
            spec["absorber_length"] = round(self.zone_wavelengths * wavelength, 9)
        return spec


COARSE = Setting()
FINE = Setting(dx=0.01, h_factor=2.0, alpha=0.002, amplitude=0.01, wavelengths=(0.7, 1.0, 1.5, 2.0, 3.0),
               suffix="_fine")


def run_case(kind, wavelength, setting=COARSE):
    k = 2 * math.pi / wavelength
    omega = float(dispersion_omega(k, DEPTH))
    period = 2 * math.pi / omega
    cg = float(group_speed(k, DEPTH))
    spec = setting.absorber(kind, wavelength)
    # front to the absorber's far end and back to the farthest probe from the paddle, then two steady periods
    travel = (WORK + spec["absorber_length"] + (WORK + spec["absorber_length"] - PROBES[0])) / cg
    periods = math.ceil(1.5 + travel / period + 2.0)
    text = paddle_toml("piston", DEPTH, wavelength, setting.wave_amplitude(wavelength), setting.dx,
                       WORK + spec["absorber_length"], periods=float(periods), ramp=1.5, fit=2.0, probes=PROBES,
                       alpha=setting.alpha, h_factor=setting.h_factor, **spec)
    scene, result, wall = run_text(text, f"paddle_reflection_{kind}_{wavelength:g}{setting.suffix}")
    print(dict(absorber=kind, wavelength=wavelength, period=period, particles=result.particles,
               steps=result.steps, wall_seconds=wall), flush=True)


def decaying_separation(x, amplitudes, k, deltas=np.linspace(0.0, 1.5, 301)):
    """Incident/reflected separation that allows for the scheme's numerical decay: least squares of
    η(x) = A_I e^{(ik - δ)(x - x0)} + A_R e^{(-ik + δ)(x - x0)} (both waves decay in their direction of travel),
    δ (1/m) chosen on a grid to minimise the misfit. Returns (|A_R|/|A_I|, δ, relative rms residual)."""
    x = np.asarray(x, dtype=float) - x[0]
    best = None
    for delta in deltas:
        m = np.stack([np.exp((1j * k - delta) * x), np.exp((-1j * k + delta) * x)], axis=1)
        coef, *_ = np.linalg.lstsq(m, amplitudes, rcond=None)
        res = np.linalg.norm(m @ coef - amplitudes) / (abs(coef[0]) * np.sqrt(x.size))
        if best is None or res < best[2]:
            best = (abs(coef[1]) / abs(coef[0]), float(delta), float(res))
    return best


def analyse(setting=COARSE):
    """Re-derive the reflection coefficients of every run file of ``setting`` present (three estimators)
    and rewrite results/paddle_reflection<suffix>.csv; returns the rows."""
    import h5py

    from fsiwave.analysis.harmonics import fit_last_periods

    rows = []
    for kind in ABSORBERS:
        for lam in setting.wavelengths:
            path = RESULTS / f"paddle_reflection_{kind}_{lam:g}{setting.suffix}.h5"
            if not path.exists():
                continue
            with h5py.File(path, "r") as f:
                t, eta, x = f["time"][()], f["probes/eta"][()], f["probes/x"][()]
                omega, k = float(f.attrs["omega"]), float(f.attrs["scene_k"])
                fit_periods = float(f.attrs["fit_periods"])
                wall, particles, steps = (float(f.attrs["wall_seconds"]), int(f.attrs["particles"]),
                                          int(f.attrs["steps"]))
            amps = np.asarray(fit_last_periods(t, eta, omega, fit_periods).complex_amplitude)
            mf = separate_amplitudes(x, amps, k, x_reference=x[0])
            gs = separate_amplitudes(x[[0, 2]], amps[[0, 2]], k, x_reference=x[0])
            r_decay, delta, res_decay = decaying_separation(x, amps, k)
            rows.append(dict(absorber=kind, wavelength=lam, period=2 * math.pi / omega, kh=k * DEPTH,
                             absorber_length=setting.absorber(kind, lam)["absorber_length"], dx=setting.dx,
                             reflection_mansard_funke=float(mf.reflection_coefficient),
                             residual_mf=float(mf.residual),
                             reflection_goda_suzuki=float(gs.reflection_coefficient), quality_gs=float(gs.quality),
                             reflection_with_decay=r_decay, decay_per_m=delta, residual_with_decay=res_decay,
                             incident_amplitude=float(abs(mf.incident)),
                             target_amplitude=setting.wave_amplitude(lam),
                             particles=particles, steps=steps, wall_seconds=wall))
    if rows:
        write_rows(RESULTS / f"paddle_reflection{setting.suffix}.csv", rows)
    for r in rows:
        print({k: (round(v, 4) if isinstance(v, float) else v) for k, v in r.items()})
    return rows


def parse(argv):
    """(setting, absorbers, analyse only) from the command line (see the module docstring)."""
    args = list(argv[1:])
    setting = COARSE
    if "--fine" in args:
        args.remove("--fine")
        setting = FINE
    if "--zone-wavelengths" in args:
        k = args.index("--zone-wavelengths")
        zone = float(args[k + 1])
        del args[k:k + 2]
        setting = replace(setting, zone_wavelengths=zone, suffix=f"{setting.suffix}_zone{zone:g}")
    analyse_only = "analyse" in args
    kinds = [a for a in args if a in ABSORBERS] or list(ABSORBERS)
    wavelengths = tuple(float(a) for a in args if a not in ABSORBERS and a != "analyse")
    if wavelengths:
        setting = replace(setting, wavelengths=wavelengths)
    return setting, kinds, analyse_only


def main(argv):
    setting, kinds, analyse_only = parse(argv)
    if not analyse_only:
        RESULTS.mkdir(parents=True, exist_ok=True)
        for kind in kinds:
            for lam in setting.wavelengths:
                run_case(kind, lam, setting)
    analyse(setting)
    plot(setting)


def plot(setting=COARSE):
    """Figure from the CSV file of ``setting``, if present."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    path = RESULTS / f"paddle_reflection{setting.suffix}.csv"
    all_rows = list(csv.DictReader(open(path))) if path.exists() else []
    for kind, colour in zip(ABSORBERS, ("C0", "C1")):
        rows = [r for r in all_rows if r["absorber"] == kind]
        if rows:
            period = [float(r["period"]) for r in rows]
            ax.plot(period, [float(r["reflection_mansard_funke"]) for r in rows], "o-", color=colour,
                    label=f"{kind}: Mansard-Funke, 5 probes")
            ax.plot(period, [float(r["reflection_goda_suzuki"]) for r in rows], "x:", color=colour,
                    label=f"{kind}: Goda-Suzuki, 2 probes")
            ax.plot(period, [float(r["reflection_with_decay"]) for r in rows], "s--", color=colour, mfc="none",
                    label=f"{kind}: 5 probes, decaying waves")
    ax.axhline(0.05, color="k", lw=0.8, ls=":")
    ax.set_xlabel("wave period T (s)")
    ax.set_ylabel("reflection coefficient |A_R| / |A_I|")
    ax.set_title(f"dx = {setting.dx * 1000:g} mm", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(RESULTS / f"paddle_reflection{setting.suffix}.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv)
