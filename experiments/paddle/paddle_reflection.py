"""Absorber reflection: the damping zone (one wavelength long, the default, or a fixed 1.0 m) and a 1:5 plane
beach, reflection coefficient |A_R|/|A_I| against the wave period, by Mansard & Funke's (1980) least-squares
separation over five probes (Goda & Suzuki's two-probe estimate from the first and third probes, and a
five-probe fit of two waves that decay at the scheme's rate, are given too). The absorber is what this case
studies; everything else is at the library's defaults.

h = 0.24 m, piston, a = 10 mm, dx = 10 mm (h/dx = 24), λ = 0.7, 1.0, 1.5, 2.0, 3.0 m (kh = 2.15 … 0.50;
``--wavelengths``); a 1.6 m working section, then the absorber (``--absorbers``): ``damping`` (automatic
strength, ``beach.length = 0``: one wavelength), ``damping-1m`` (the same zone 1.0 m long) or ``slope`` (a
beach of slope 0.2 whose toe is 1.6 m from the paddle; it reaches the still level 1.2 m further on). Probes
at 0.7..1.3 m every 0.15 m; the run lasts until the wave reflected from the absorber's far end has reached
the probes and been steady for two periods.

Smoke: the default damping zone at λ = 1 m, dx = 40 mm, 3 periods, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.analysis.harmonics import fit_last_periods
from fsiwave.analysis.paddle_decay import decaying_separation
from fsiwave.analysis.reflection import separate_amplitudes
from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory
from fsiwave.theory import dispersion_omega, group_speed

DEPTH, WORK, AMPLITUDE, DX = 0.24, 1.6, 0.01, 0.01
PROBES = np.array([0.7, 0.85, 1.0, 1.15, 1.3])
ABSORBERS = {"damping": {"beach": "damping"},
             "damping-1m": {"beach": "damping", "beach_length": 1.0},
             "slope": {"beach": "slope", "beach_length": 1.5, "slope": 0.2}}
"""Absorber name -> the paddle_tank_toml keys of its ``[beach]`` (no length: one wavelength)."""
WAVELENGTHS = (0.7, 1.0, 1.5, 2.0, 3.0)


def row(absorber: str, wavelength: float, dx: float, smoke: bool = False) -> dict:
    """The stamped row of one ``absorber`` (a key of ``ABSORBERS``) at one ``wavelength`` (m) and spacing ``dx``
    (m): the reflection coefficient by the three estimators, the incident amplitude and the fit residuals."""
    k = 2 * math.pi / wavelength
    period = 2 * math.pi / float(dispersion_omega(k, DEPTH))
    spec = ABSORBERS[absorber]
    length = spec.get("beach_length", wavelength)
    # front to the absorber's far end and back to the farthest probe from the paddle, then two steady periods
    travel = (WORK + length + (WORK + length - PROBES[0])) / float(group_speed(k, DEPTH))
    periods = 3.0 if smoke else float(math.ceil(1.5 + travel / period + 2.0))
    fit = 1.0 if smoke else 2.0
    text = paddle_tank_toml("piston", DEPTH, wavelength, AMPLITUDE, WORK + length, PROBES, periods=periods, fit=fit,
                            dx=dx, ramp=1.0 if smoke else 1.5, settle=False if smoke else None, **spec)
    scene, result, wall = run_in_memory(text)
    k = float(scene.info["k"])
    x = np.asarray(result.probes_x)
    amps = np.asarray(fit_last_periods(result.time, result.eta, result.omega, fit).complex_amplitude)
    mf = separate_amplitudes(x, amps, k, x_reference=x[0])
    gs = separate_amplitudes(x[[0, 2]], amps[[0, 2]], k, x_reference=x[0])
    r_decay, delta, res_decay = decaying_separation(x, amps, k)
    return runner.stamp({
        "absorber": absorber, "wavelength": wavelength, "dx": dx, "period": period, "kh": k * DEPTH,
        "absorber_length": float(scene.info["absorber_length"]),
        "reflection_mansard_funke": float(mf.reflection_coefficient), "residual_mf": float(mf.residual),
        "reflection_goda_suzuki": float(gs.reflection_coefficient), "quality_gs": float(gs.quality),
        "reflection_with_decay": r_decay, "decay_per_m": delta, "residual_with_decay": res_decay,
        "incident_amplitude": float(abs(mf.incident)), "target_amplitude": AMPLITUDE,
        "particles": int(result.particles), "steps": int(result.steps), "wall_s": round(wall, 1)}, scene.config)


def run(args):
    """Each absorber of ``--absorbers`` at each of ``--wavelengths``, at dx = 10 mm or each of ``--dx``
    (smoke: ``damping`` at λ = 1 m, dx = 40 mm)."""
    if args.smoke:
        yield row("damping", 1.0, 0.04, smoke=True)
        return
    for absorber in args.absorbers:
        for wavelength in args.wavelengths:
            for dx in args.dx or (DX,):
                yield row(absorber, wavelength, dx)
