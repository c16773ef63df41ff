"""The pedal tank in 3D: the 2D accuracy case h/λ = 0.05, h/dx = 4 extruded across a periodic width.

λ = 1 m, h = 0.05 m, dx = 12.5 mm, 2a/λ = 0.01, deep-water design at ω̄ = 1, the library's steady start, 6
periods fitted over the last 4, four probes on the tank's centre line, across a periodic width of 0.175 m
(14 spacings, about the narrowest periodic width the kernel's support allows), against the viscous pedal
theory at the 3D scheme's ν = α h c₀/10; the same tank in 2D is ``pedal_accuracy``'s h/λ = 0.05, h/dx = 4 row.

What it studies: the third dimension; every setting is the library's. ``--dx`` replaces the spacing (the width
stays 14 spacings). Smoke: a smaller tank (λ = 0.4 m, h = 0.1 m, dx = 25 mm, 0.35 m wide), one period,
unsettled.
"""

from __future__ import annotations

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides

WIDTH_SPACINGS = 14


def run(args):
    """One row per spacing (default 12.5 mm)."""
    if args.smoke:
        cases, periods, fit = [(0.25, 0.4, 0.025)], 1.0, 1.0
    else:
        cases, periods, fit = [(0.05, 1.0, dx) for dx in args.dx or [0.0125]], 6.0, 4.0
    for ratio, wavelength, dx in cases:
        width = round(WIDTH_SPACINGS * dx, 9)
        scene = build_scene(load_config(overrides=tank_overrides(
            ratio, dx, periods, fit, wavelength=wavelength, settle=not args.smoke,
            **{"tank.dim": 3, "tank.width": width, "tank.sides": '"periodic"'})))
        result = Simulation(scene, write=False, progress=False).run()
        yield runner.stamp({"depth_over_wavelength": ratio, "wavelength": wavelength,
                            "depth_over_dx": round(ratio * wavelength / dx, 6), "dx": dx, "width": width,
                            **amplitude_figures(result), "leaked_max": int(np.max(result.diagnostics["leaked"])),
                            "nu_effective": scene.info["nu_effective"], **run_cost(result)}, scene.config)
