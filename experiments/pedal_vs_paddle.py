"""Side by side: a pedal tank and a piston paddle tank asked for the same wave: λ = 1 m, a = 0.0125 m
(H/λ = 0.025), h = 0.1 m (h/λ = 0.1, kh = 0.63, the pedal tank's home ground), dx = 0.0125 m (λ/dx = 80,
h/dx = 8, H/dx = 2; coarse, to fit a shared two-core machine).

Pedal: periodic, one wavelength long, the paper's deep-water design (ω² = g k, the Airy deep-water orbit at
the bed, scaled by the viscous pedal theory with the scheme's viscosity), 10 periods (ramp 3, fit over the
last 3). A paddle can only make the free wave of that λ, at ω² = g k tanh kh (25 % lower frequency here):
same wavelength, amplitude and depth, not the same period; the pedal's forced wave is the one the paper
uses to mimic deep-water kinematics in shallow tanks.
Paddle: 2.2 m working section plus a 0.8 m damping zone, 7 periods (ramp 1.5, fit over the last 2).
Test section: the pedal probes (anywhere: the wave is uniform) and the paddle probes at 1.5 λ ± λ/4
(beyond the evanescent field). For each: amplitude error against the target, phase error against the
linear prediction (pedal theory η phase; Biésel near field for the paddle, whose drive is X = (S/2) sin ωt),
particles, steps, particles × steps, wall time, and the region free of evanescent effects (where the
near-field series differs from the progressive wave by less than 1 % of its amplitude).
Prints a Markdown table and saves it to results/pedal_vs_paddle.md (+ .csv).
Run: python experiments/pedal_vs_paddle.py [--h-factor 2] (smoothing length / dx for both tanks; default the
library's 1.3; with the option the results are pedal_vs_paddle_h<value>.md/.csv).
"""

from __future__ import annotations

import math
import sys

import numpy as np
from cli_options import float_option  # noqa: E402
from fsiwave.theory import dispersion_k
from paddle_common import RESULTS, paddle_toml, run_text, write_rows

WAVELENGTH, AMPLITUDE, DEPTH, DX = 1.0, 0.0125, 0.1, 0.0125


def wrap(phase):
    return (phase + math.pi) % (2 * math.pi) - math.pi


def pedal_text(h_factor=1.3):
    return f"""
[tank]
kind = "pedal"
depth = {DEPTH!r}
length = {WAVELENGTH!r}
[wave]
wavelength = {WAVELENGTH!r}
amplitude = {AMPLITUDE!r}
omega_bar = 1.0
mode = "deep-water"
ramp_periods = 3.0
[sph]
dx = {DX!r}
h_factor = {h_factor!r}
threads = 1
[run]
periods = 10.0
[output]
probes_x = [0.125, 0.375, 0.625, 0.875]
fit_periods = 3.0
"""


def main(h_factor=1.3, suffix=""):
    RESULTS.mkdir(parents=True, exist_ok=True)
    name = "pedal_vs_paddle" + suffix
    rows = []
    scene, result, wall = run_text(pedal_text(h_factor), f"{name}_pedal")
    k = 2 * math.pi / WAVELENGTH
    eta = complex(scene.theory.response.eta)
    predicted = np.angle(eta * np.exp(1j * k * result.probes_x))
    phase_err = np.degrees(wrap(result.phase - predicted))
    rows.append(dict(method="pedal", amplitude_error_pct=100 * (result.mean_amplitude / AMPLITUDE - 1),
                     theory_error_pct=100 * (result.mean_amplitude / scene.theory_amplitude - 1),
                     phase_error_deg=float(np.mean(phase_err)), probe_spread_pct=100 * result.probe_spread,
                     particles=result.particles, steps=result.steps,
                     particle_steps=float(result.particles) * result.steps, wall_seconds=wall,
                     simulated_periods=10.0, evanescent_free="whole tank (0..L)", tank_length=WAVELENGTH,
                     period=scene.period))
    print(rows[-1], flush=True)

    probes = np.concatenate([np.arange(0.05, 1.0, 0.05), np.arange(1.0, 2.2001, 0.1)])
    text = paddle_toml("piston", DEPTH, WAVELENGTH, AMPLITUDE, DX, 3.0, "damping", 0.8, periods=7.0, ramp=1.5,
                       fit=2.0, probes=probes, h_factor=h_factor)
    scene, result, wall = run_text(text, f"{name}_paddle")
    x = result.probes_x
    design = scene.theory
    near = design.near_field(x)
    section = np.abs(x - 1.5 * WAVELENGTH) <= WAVELENGTH / 4
    amp = float(np.mean(result.amplitude[section]))
    phase_err = np.degrees(wrap(result.phase[section] - np.angle(near[section])))
    # evanescent-free: |eta_near - eta_progressive| < 1 % of the progressive amplitude beyond this distance
    xs = np.linspace(0.0, 2.0, 2001)
    k0 = float(dispersion_k(design.omega, DEPTH))
    progressive = design.near_field(xs[-1:]) * np.exp(1j * k0 * (xs - xs[-1]))
    deviation = np.abs(design.near_field(xs) - progressive) / design.amplitude
    x_free = float(xs[np.flatnonzero(deviation >= 0.01).max() + 1]) if np.any(deviation >= 0.01) else 0.0
    rows.append(dict(method="paddle (piston)", amplitude_error_pct=100 * (amp / AMPLITUDE - 1),
                     theory_error_pct=100 * (amp / design.amplitude - 1), phase_error_deg=float(np.mean(phase_err)),
                     probe_spread_pct=100 * float(np.ptp(result.amplitude[section]) / amp),
                     particles=result.particles, steps=result.steps,
                     particle_steps=float(result.particles) * result.steps, wall_seconds=wall,
                     simulated_periods=7.0, evanescent_free=f"x > {x_free:.3f} m ({x_free / DEPTH:.2f} h)",
                     tank_length=3.0, period=scene.period))
    print(rows[-1], flush=True)
    write_rows(RESULTS / f"{name}.csv", rows)
    table = [f"Same target wave: λ = {WAVELENGTH} m, a = {AMPLITUDE} m, h = {DEPTH} m (kh = {2 * math.pi * DEPTH:.3f}), "
             f"dx = {DX} m, h_sml = {h_factor:g} dx, α = 0.01, one thread.", "",
             "| | pedal | paddle (piston) |", "|---|---|---|"]
    fields = [("amplitude error vs target at the test section (%)", "amplitude_error_pct", "{:+.1f}"),
              ("amplitude error vs the method's linear theory (%)", "theory_error_pct", "{:+.1f}"),
              ("phase error vs linear theory (deg)", "phase_error_deg", "{:+.1f}"),
              ("amplitude spread over the test probes (%)", "probe_spread_pct", "{:.1f}"),
              ("tank length (m)", "tank_length", "{:g}"),
              ("particles", "particles", "{:d}"), ("steps", "steps", "{:d}"),
              ("particles × steps", "particle_steps", "{:.3g}"), ("wall time (s)", "wall_seconds", "{:.0f}"),
              ("wave period (s)", "period", "{:.4f}"), ("simulated periods", "simulated_periods", "{:g}"),
              ("region free of evanescent effects", "evanescent_free", "{}")]
    for label, key, fmt in fields:
        table.append(f"| {label} | " + " | ".join(fmt.format(r[key]) for r in rows) + " |")
    text = "\n".join(table) + "\n"
    print(text)
    (RESULTS / f"{name}.md").write_text(text)


if __name__ == "__main__":
    h_factor, suffix, _ = float_option(sys.argv[1:], "--h-factor", "h", 1.3)
    main(h_factor, suffix)
