"""The smoothing length ``sph.h_factor`` (what this case studies; everything else at the library's
defaults): the piston wave's amplitude along a 2D paddle tank at h = 1.3 dx and 2.0 dx (``--h-factors``).

The same tank (h = 0.24 m, λ = 1 m, a = 20 mm, dx = 10 mm, damping zone one wavelength long, 7 periods,
1.5 periods ramp, fitted over the last 2) at each smoothing length: the fitted amplitude at gauges 0.5-2 m
from the paddle over the Biésel target, and the mean over 1-2 λ.

Smoke: both smoothing lengths at dx = 40 mm for 2 periods, unsettled.
"""

from __future__ import annotations

import numpy as np

from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory

PROBES = [round(0.5 + 0.25 * i, 3) for i in range(7)]
DX = 0.01


def row(h_factor: float, dx: float, smoke: bool = False) -> dict:
    """The stamped row of the tank at smoothing length ``h_factor`` dx and spacing ``dx`` (m)."""
    text = paddle_tank_toml("piston", 0.24, 1.0, 0.02, 3.0, PROBES, periods=2.0 if smoke else 7.0,
                            fit=1.0 if smoke else 2.0, dx=dx, ramp=1.0 if smoke else 1.5, h_factor=h_factor,
                            settle=False if smoke else None)
    scene, result, wall = run_in_memory(text)
    x = np.asarray(result.probes_x)
    ratio = np.asarray(result.amplitude) / scene.target_amplitude
    return runner.stamp({
        "h_factor": h_factor, "dx": dx, "x_m": x.tolist(), "amplitude_over_biesel": ratio.tolist(),
        "mean_1_2_over_biesel": float(np.mean(ratio[(x >= 1.0) & (x <= 2.0)])),
        "particles": int(result.particles), "steps": int(result.steps),
        "particle_steps": int(result.particles) * int(result.steps), "wall_s": round(wall, 1)}, scene.config)


def run(args):
    """The tank at each of ``--h-factors``, at dx = 10 mm or each of ``--dx`` (smoke: 40 mm)."""
    for dx in ((0.04,) if args.smoke else args.dx or (DX,)):
        for h_factor in args.h_factors:
            yield row(h_factor, dx, args.smoke)
