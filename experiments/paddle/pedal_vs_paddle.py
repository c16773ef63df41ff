"""Side by side: a pedal tank and a piston paddle tank asked for the same wave, λ = 1 m, a = 12.5 mm
(H/λ = 0.025), h = 0.1 m (h/λ = 0.1, kh = 0.63, the pedal tank's home ground), dx = 12.5 mm (λ/dx = 80,
h/dx = 8, H/dx = 2), at the library's defaults.

Pedal: periodic, one wavelength long, the paper's deep-water design (ω² = g k, the Airy deep-water orbit at
the bed, scaled by the viscous pedal theory with the scheme's viscosity), 10 periods (fit over the last 3).
A paddle can only make the free wave of that λ, at ω² = g k tanh kh (25 % lower frequency here): same
wavelength, amplitude and depth, not the same period. Paddle: 2.2 m working section plus a 0.8 m damping
zone, 7 periods (ramp 1.5, fit over the last 2). Test section: the pedal probes (anywhere: the wave is
uniform) and the paddle probes at 1.5 λ ± λ/4 (beyond the evanescent field). For each (one row per
``method``): amplitude error against the target and against the method's linear theory, phase error against
the linear prediction (pedal theory η phase; Biésel near field for the paddle, whose drive is
X = (S/2) sin ωt), particles, steps, wall time, and where the evanescent effects end (the near-field series
within 1 % of the progressive wave).

Smoke: both tanks at dx = 25 mm for 2 periods, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory
from fsiwave.theory import dispersion_k

WAVELENGTH, AMPLITUDE, DEPTH, DX = 1.0, 0.0125, 0.1, 0.0125


def wrap(phase):
    """``phase`` (rad) wrapped into [-π, π)."""
    return (phase + math.pi) % (2 * math.pi) - math.pi


def pedal_text(dx: float, periods: float, fit: float, settle: bool = True) -> str:
    """TOML text of the pedal tank at spacing ``dx`` (m), ``periods`` run and ``fit`` periods fitted."""
    return f"""
[tank]
kind = "pedal"
depth = {DEPTH!r}
length = {WAVELENGTH!r}
[wave]
wavelength = {WAVELENGTH!r}
amplitude = {AMPLITUDE!r}
mode = "deep-water"
[sph]
dx = {dx!r}
{'' if settle else 'settle = false'}
[run]
periods = {periods!r}
[output]
probes_x = [0.125, 0.375, 0.625, 0.875]
fit_periods = {fit!r}
"""


def pedal_row(dx: float, smoke: bool = False) -> dict:
    """The stamped row of the pedal tank at spacing ``dx`` (m)."""
    periods = 2.0 if smoke else 10.0
    scene, result, wall = run_in_memory(pedal_text(dx, periods, 1.0 if smoke else 3.0, settle=not smoke))
    k = 2 * math.pi / WAVELENGTH
    eta = complex(scene.theory.response.eta)
    predicted = np.angle(eta * np.exp(1j * k * np.asarray(result.probes_x)))
    phase_err = np.degrees(wrap(np.asarray(result.phase) - predicted))
    return runner.stamp({
        "method": "pedal", "dx": dx, "amplitude_error_pct": 100 * (result.mean_amplitude / AMPLITUDE - 1),
        "theory_error_pct": 100 * (result.mean_amplitude / scene.theory_amplitude - 1),
        "phase_error_deg": float(np.mean(phase_err)), "probe_spread_pct": 100 * result.probe_spread,
        "particles": int(result.particles), "steps": int(result.steps),
        "particle_steps": float(result.particles) * result.steps, "wall_s": round(wall, 1),
        "simulated_periods": periods, "evanescent_free": "whole tank (0..L)", "tank_length": WAVELENGTH,
        "period": float(scene.period)}, scene.config)


def paddle_row(dx: float, smoke: bool = False) -> dict:
    """The stamped row of the piston tank at spacing ``dx`` (m)."""
    periods = 2.0 if smoke else 7.0
    probes = np.concatenate([np.arange(0.05, 1.0, 0.05), np.arange(1.0, 2.2001, 0.1)])
    if smoke:  # the coarse spacing's paddle excursion (S/2 + 2 dx) would reach the first gauges
        probes = probes[probes >= 0.15 * WAVELENGTH]
    text = paddle_tank_toml("piston", DEPTH, WAVELENGTH, AMPLITUDE, 3.0, probes, periods=periods,
                            fit=1.0 if smoke else 2.0, dx=dx, ramp=1.0 if smoke else 1.5, beach_length=0.8,
                            settle=False if smoke else None)
    scene, result, wall = run_in_memory(text)
    x = np.asarray(result.probes_x)
    design = scene.theory
    near = design.near_field(x)
    section = np.abs(x - 1.5 * WAVELENGTH) <= WAVELENGTH / 4
    amp = float(np.mean(result.amplitude[section]))
    phase_err = np.degrees(wrap(np.asarray(result.phase)[section] - np.angle(near[section])))
    # evanescent-free: |eta_near - eta_progressive| < 1 % of the progressive amplitude beyond this distance
    xs = np.linspace(0.0, 2.0, 2001)
    k0 = float(dispersion_k(design.omega, DEPTH))
    progressive = design.near_field(xs[-1:]) * np.exp(1j * k0 * (xs - xs[-1]))
    deviation = np.abs(design.near_field(xs) - progressive) / design.amplitude
    x_free = float(xs[np.flatnonzero(deviation >= 0.01).max() + 1]) if np.any(deviation >= 0.01) else 0.0
    return runner.stamp({
        "method": "paddle (piston)", "dx": dx, "amplitude_error_pct": 100 * (amp / AMPLITUDE - 1),
        "theory_error_pct": 100 * (amp / design.amplitude - 1), "phase_error_deg": float(np.mean(phase_err)),
        "probe_spread_pct": 100 * float(np.ptp(result.amplitude[section]) / amp),
        "particles": int(result.particles), "steps": int(result.steps),
        "particle_steps": float(result.particles) * result.steps, "wall_s": round(wall, 1),
        "simulated_periods": periods, "evanescent_free": f"x > {x_free:.3f} m ({x_free / DEPTH:.2f} h)",
        "tank_length": 3.0, "period": float(scene.period)}, scene.config)


def run(args):
    """The pedal and the piston tank at dx = 12.5 mm or each of ``--dx`` (smoke: 25 mm)."""
    for dx in ((0.025,) if args.smoke else args.dx or (DX,)):
        yield pedal_row(dx, args.smoke)
        yield paddle_row(dx, args.smoke)
