"""Acceptance of the paddle tank: the amplitude one to two wavelengths from a piston and a bottom-hinged flap
against Biésel's transfer function at kh = 0.7, 1.5 and 3, at the library's defaults.

Depth 0.24 m in every wave, 6 periods (1 period ramp, amplitude fitted over the last 1.5), a damping zone
over the last 0.6 λ of a 2.6 λ fluid, probes every 0.05 λ in the first wavelength and every 0.1 λ from 1 to
2 λ. Waves (``--waves``; H = 2a):

* ``1.5``: λ = 1 m, H = 75 mm (H/λ = 0.075, 59 % of the breaking limit), dx = 7.5 mm (H/dx = 10).
* ``3``: λ = 0.503 m, H = 36 mm (H/λ = 0.072, 51 %), dx = 3.58 mm (H/dx = 10, 67 spacings over the depth).
* ``0.7``: λ = 2.15 m, H = 48 mm (H/λ = 0.022, 26 %), dx = 9.6 mm (H/dx = 5).
* ``1.5-gentle``, ``3-gentle``: the kh = 1.51 and 3.0 tanks with half the wave height (H/dx = 5), which
  separate the steepness from the resolution; ``1.5-gentle-fine``: that kh = 1.51 wave at H/dx = 10.
* ``0.7-fine``: the kh = 0.7 wave at H/dx = 10 (dx 4.8 mm); ``3-mid-fine``: kh = 3.0 with H = 25 mm
  (H/λ = 0.050, 35 % of the breaking limit) at H/dx = 10 (dx 2.5 mm, 96 spacings over the depth).

Smoke: the piston at the ``1.5`` wave, 6 spacings over the depth, 2 periods, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.analysis.paddle_decay import decay_fit
from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory

DEPTH = 0.24
WAVES = {  # name -> (wavelength m, wave height H m, spacings over the depth)
    "0.7": (2 * math.pi * DEPTH / 0.7, 0.048, 25), "1.5": (1.0, 0.075, 32), "3": (2 * math.pi * DEPTH / 3.0, 0.036, 67),
    # the same resolutions with waves half as steep (H/dx = 5): how much of the deficit is the steepness
    "1.5-gentle": (1.0, 0.0375, 32), "3-gentle": (2 * math.pi * DEPTH / 3.0, 0.018, 67),
    "1.5-gentle-fine": (1.0, 0.0375, 64),
    # kh = 0.7 and 3.0 at ten particles per wave height (kh = 3 at H/λ = 0.05, between the two above)
    "0.7-fine": (2 * math.pi * DEPTH / 0.7, 0.048, 50), "3-mid-fine": (2 * math.pi * DEPTH / 3.0, 0.025, 96)}


def row(paddle: str, wave: str, dx: float | None = None, smoke: bool = False) -> dict:
    """The stamped row of one ``paddle`` (piston or flap) at one of the ``WAVES`` at spacing ``dx`` (m; None:
    the wave's own): amplitudes over 1-2 λ and extrapolated to the paddle (a0 of a0 e^{-δx} over 0.5-2 λ)
    against Biésel, loss per wavelength."""
    wavelength, height, n_depth = WAVES[wave]
    dx = dx or DEPTH / (6 if smoke else n_depth)
    probes = np.concatenate([np.arange(0.1, 1.0, 0.05), np.arange(1.0, 2.0001, 0.1)]) * wavelength
    if smoke:  # the coarse spacing's paddle excursion (S/2 + 2 dx) would reach the first gauges
        probes = probes[probes >= 0.15 * wavelength]
    text = paddle_tank_toml(paddle, DEPTH, wavelength, height / 2, 2.6 * wavelength, probes,
                            periods=2.0 if smoke else 6.0, fit=1.0 if smoke else 1.5, dx=dx, ramp=1.0,
                            beach_length=0.6 * wavelength, settle=False if smoke else None)
    scene, result, wall = run_in_memory(text)
    x, amp = np.asarray(result.probes_x), np.asarray(result.amplitude)
    design = scene.theory
    ratio = amp[(x >= wavelength - 1e-9) & (x <= 2 * wavelength + 1e-9)] / design.amplitude
    a0, delta = decay_fit(x, amp, 0.5 * wavelength, 2.0 * wavelength)
    return runner.stamp({
        "paddle": paddle, "wave": wave, "kh": design.k * DEPTH, "wavelength": wavelength, "wave_height": height,
        "dx": dx, "wave_height_over_dx": height / dx, "stroke": design.stroke, "biesel_amplitude": design.amplitude,
        "mean_1_2_over_biesel": float(ratio.mean()), "min_1_2_over_biesel": float(ratio.min()),
        "max_1_2_over_biesel": float(ratio.max()), "extrapolated_x0_over_biesel": a0 / design.amplitude,
        "decay_per_wavelength": 1 - math.exp(-delta * wavelength), "particles": int(result.particles),
        "steps": int(result.steps), "wall_s": round(wall, 1)}, scene.config)


def run(args):
    """Each paddle of ``--paddle`` at each wave of ``--waves``, at the wave's spacing or each of ``--dx``
    (smoke: the piston at ``1.5``)."""
    if args.smoke:
        yield row("piston", "1.5", smoke=True)
        return
    for wave in args.waves:
        for dx in args.dx or (None,):
            for paddle in args.paddle:
                yield row(paddle, wave, dx)
