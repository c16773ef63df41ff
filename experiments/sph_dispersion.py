"""Free-wave dispersion and damping of the SPH tank: a progressive Airy wave in a periodic tank, no forcing.

A 2D pedal tank one wavelength long (λ = 1 m) with its bottom held still starts inside a linear Airy
progressive wave of amplitude a = 5 mm (2a/λ = 0.01): every fluid particle is displaced, given the Airy
velocity and the Lagrangian pressure (``fsiwave.scenes.pedal.steady_wave_particles`` with
``fsiwave.theory.airy``), so nothing but the free wave is present. Over ``PERIODS`` periods the four
probes' elevations are fitted by least squares with mean + e^{−γt}(A cos ωt + B sin ωt), one (ω, γ) for all
probes. ω is compared with the inviscid ``dispersion_omega`` and with Re ω of the viscous free wave
(``viscous_free_wave_omega``, no-slip bottom) at ν_eff = α h c₀/8, γ with −Im ω of the same root and with
Lamb's deep-water 2νk²; γ_SPH/γ_theory ≈ 1 means α h c₀/8 is the viscosity this solver really has for
waves. c₀ = 10 √(g (h + 2a + dx)), the column the start holds.

Usage: ``python sph_dispersion.py 0.1:5,10 0.05:5 [--h-factor 2] [--free-slip]``; writes experiments/results/sph_dispersion_<h/λ>_<n>.csv
rows (one per case; variants with other scheme parameters, run through ``case(..., extra=..., tag=...)``, add a
suffix) which ``--table`` collects into experiments/results/sph_dispersion.{csv,md}.
"""

import dataclasses
import math
import sys
import time

import numpy as np
from scipy.optimize import least_squares

from pedal_common import RESULTS, tank_overrides, write_csv
from fsiwave.constants import GRAVITY as G
from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.pedal import steady_wave_particles
from fsiwave.simulation import Simulation
from fsiwave.sph import sound_speed
from fsiwave.theory import airy, dispersion_omega, viscous_free_wave_omega

WAVELENGTH, AMPLITUDE, PERIODS = 1.0, 0.005, 3.0
HEADER = ["h_over_lambda", "h_over_dx", "dx_m", "particles", "steps", "omega_sph", "omega_linear",
          "omega_viscous", "omega_error_pct", "gamma_sph", "gamma_viscous", "gamma_lamb", "gamma_ratio",
          "amplitude_start_mm", "nu_effective_m2s", "c0_ms", "wall_s"]


def fit_decaying_wave(t, eta, omega_guess):
    """(ω, γ, amplitudes) of mean + e^{−γt}(A cos ωt + B sin ωt) fitted to every probe column of ``eta``."""
    n_p = eta.shape[1]

    def residual(q):
        w, g = q[0], q[1]
        out = []
        for j in range(n_p):
            m, a, b = q[2 + 3 * j: 5 + 3 * j]
            out.append(eta[:, j] - (m + np.exp(-g * t) * (a * np.cos(w * t) + b * np.sin(w * t))))
        return np.concatenate(out)

    # Start the amplitudes from a linear fit at the guessed frequency.
    design = np.stack([np.ones_like(t), np.cos(omega_guess * t), np.sin(omega_guess * t)], axis=1)
    coef, *_ = np.linalg.lstsq(design, eta, rcond=None)
    q0 = np.concatenate([[omega_guess, 0.0], coef.T.ravel()])
    sol = least_squares(residual, q0, x_scale="jac")
    amps = np.hypot(sol.x[3::3], sol.x[4::3])
    return float(sol.x[0]), float(sol.x[1]), amps


def case(ratio, n, extra=(), params=None, tag=""):
    """Run one free-wave case (h/λ = ratio, h/dx = n); returns the CSV row. ``extra``: further ``--set``
    overrides (e.g. ``sph.delta=0``), ``params``: SPHParams fields to replace (e.g. gradient_correction),
    ``tag``: suffix of the CSV file name of a variant."""
    h = ratio * WAVELENGTH
    dx = h / n
    k = 2 * math.pi / WAVELENGTH
    omega_lin = float(dispersion_omega(k, h, G))
    c0 = sound_speed(h + 2 * AMPLITUDE + dx, 2 * AMPLITUDE * omega_lin, G)
    over = tank_overrides(ratio, n, periods=PERIODS, ramp=0.0, fit=1.0, amplitude_steepness=2 * AMPLITUDE)
    scene = build_scene(load_config(overrides=over + [f"sph.c0={c0!r}", *extra]))
    if params:
        scene = dataclasses.replace(scene, params=dataclasses.replace(scene.params, **params))
    wave = airy(h, k, AMPLITUDE, g=G)
    particles = steady_wave_particles(scene.particles, wave, k, WAVELENGTH, c0)
    still = tuple(dataclasses.replace(g, x_b=0j, y_b=0j) for g in scene.driven)  # bottom held still
    period = 2 * math.pi / omega_lin
    scene = dataclasses.replace(scene, particles=particles, driven=still, omega=omega_lin, period=period,
                                t_end=PERIODS * period, theory_amplitude=AMPLITUDE, target_amplitude=AMPLITUDE)
    start = time.perf_counter()
    result = Simulation(scene, write=False, progress=False).run()
    wall = time.perf_counter() - start
    t, eta = np.asarray(result.time), np.asarray(result.eta)
    sel = t >= 0.25 * period  # skip the discretisation's first adjustment
    w, gamma, amps = fit_decaying_wave(t[sel], eta[sel], omega_lin)
    nu = scene.info["nu_effective"]
    wv = viscous_free_wave_omega(k, h, nu, G)
    row = [ratio, n, dx, result.particles, result.steps, w, omega_lin, wv.real, 100 * (w / omega_lin - 1), gamma,
           -wv.imag, 2 * nu * k * k, gamma / -wv.imag, float(np.mean(amps)) * 1e3, nu, c0, wall]
    write_csv(f"sph_dispersion_{ratio:g}_{n}{tag}", HEADER, [row])
    return row


def rows_with_variants():
    """(variant, row) for every per-case CSV: the variant is the file-name suffix after h/λ and h/dx
    ("" for the default scheme, e.g. "hf2.0" for sph.h_factor = 2), sorted by variant, h/λ, h/dx."""
    import csv

    out = []
    for path in RESULTS.glob("sph_dispersion_*_*.csv"):
        parts = path.stem.split("_")[2:]
        with open(path) as f:
            row = list(csv.reader(f))[1]
        out.append(("_".join(parts[2:]) or "default", row))
    return sorted(out, key=lambda vr: (vr[0], float(vr[1][0]), int(vr[1][1])))


def markdown_table():
    """The collected free-wave cases as a Markdown table (frequency errors against the inviscid and the
    viscous free wave, decay rate against the viscous root, wall time)."""
    lines = ["| variant | h/λ | h/dx | particles | ω SPH / linear − 1 | ω SPH / viscous − 1 | γ SPH / viscous | "
             "ν_eff m²/s | wall s |", "|---|---|---|---|---|---|---|---|---|"]
    for variant, r in rows_with_variants():
        d = dict(zip(HEADER, r))
        w_visc = 100 * (float(d["omega_sph"]) / float(d["omega_viscous"]) - 1)
        lines.append(f"| {variant} | {float(d['h_over_lambda']):g} | {d['h_over_dx']} | {d['particles']} | "
                     f"{float(d['omega_error_pct']):+.1f} % | {w_visc:+.1f} % | {float(d['gamma_ratio']):.2f} | "
                     f"{float(d['nu_effective_m2s']):.2g} | {float(d['wall_s']):.0f} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if "--table" in sys.argv:
        write_csv("sph_dispersion", ["variant"] + HEADER, [[v] + r for v, r in rows_with_variants()])
        (RESULTS / "sph_dispersion.md").write_text(markdown_table())
        sys.exit(0)
    args = sys.argv[1:]
    extra, params, tag = [], {}, ""
    if "--h-factor" in args:  # e.g. --h-factor 2 -> variant "hf2.0"
        k = args.index("--h-factor")
        extra.append(f"sph.h_factor={float(args[k + 1])!r}")
        tag = f"_hf{float(args[k + 1])!r}"
        del args[k:k + 2]
    if "--free-slip" in args:  # free-slip bed, against the inviscid root (variant suffix "fs")
        args.remove("--free-slip")
        params, tag = {"slip": "free-slip"}, (tag or "_") + "fs"
    for spec in args:
        ratio, ns = spec.split(":")
        for n in ns.split(","):
            print(case(float(ratio), int(n), extra=extra, params=params, tag=tag), flush=True)
