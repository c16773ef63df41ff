"""The pedal tank started from rest: the steady amplitude against the viscous pedal theory, and how much of it
is the free wave the start-up ramp leaves, at h/λ = 0.05, 0.1 and 0.15.

2D, λ = 1 m, deep-water design at ω̄ = 1, 2a/λ = 0.01, ``wave.start = "rest"`` with the library's ramp
(3 periods), 8 periods, the amplitude fitted over the last 4 at four probes, three resolutions per depth.
Also recorded: the drift of the mean level and of the fluid volume, leaked particles, the fit's rms residual
per amplitude, whether the fit window's two halves agree within 5 % ("steady"), and over everything after the
ramp the forced response at ω separated from the free wave at the SPH tank's own ω₀, with ω₀ against linear
theory (the ramp's free wave is what makes it measurable).

What it studies: the rest start (``wave.start = "rest"``; the library's default is the steady start of
``pedal_accuracy``). ``--dx`` replaces the spacings at every depth, ``--depths`` picks depths. Smoke: h/λ = 0.1
at 4 particles over the depth, a half-period ramp and 2 periods, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.analysis.pedal_waves import forced_and_free
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides
from fsiwave.theory import dispersion_omega

RESOLUTIONS = {0.05: (4, 5, 6), 0.10: (4, 6, 8), 0.15: (6, 9, 12)}
"""Particles over the depth h/dx at each h/λ."""


def run(args):
    """One row per depth and resolution."""
    depths = getattr(args, "depths", None)
    if args.smoke:
        cases, periods, fit, ramp = [(0.1, 0.1 / 4)], 2.0, 1.0, {"wave.ramp_periods": 0.5}
    else:
        cases = [(ratio, dx) for ratio, resolutions in RESOLUTIONS.items() if depths is None or ratio in depths
                 for dx in args.dx or [ratio / n for n in resolutions]]
        periods, fit, ramp = 8.0, 4.0, {}
    for ratio, dx in cases:
        overrides = tank_overrides(ratio, dx, periods, fit, settle=not args.smoke, **{"wave.start": '"rest"'}, **ramp)
        scene = build_scene(load_config(overrides=overrides))
        result = Simulation(scene, write=False, progress=False).run()
        diag = result.diagnostics
        vol, level = diag["volume"], diag["mean_level"]
        omega0 = float(dispersion_omega(2 * math.pi, ratio))
        forced, free, omega0_sph = forced_and_free(result.time, result.eta, result.omega, omega0,
                                                   scene.config.wave.ramp_periods * scene.period)
        yield runner.stamp({
            "depth_over_wavelength": ratio, "depth_over_dx": round(ratio / dx, 6), "dx": dx, "steepness": 0.01,
            "periods": periods, **amplitude_figures(result),
            "mean_level_drift_mm": 1e3 * float(level[-1] - level[0]), "volume_drift": float(vol[-1] / vol[0] - 1),
            "leaked": int(diag["leaked"].max()), "fit_residual": float(np.mean(result.fit.residual)),
            "steady": bool(np.all(result.fit.steady)), "forced_mm": 1e3 * float(np.mean(forced)),
            "forced_error": float(np.mean(forced)) / result.theory_amplitude - 1,
            "free_wave_mm": 1e3 * float(np.mean(free)), "omega0_over_linear": omega0_sph / omega0,
            "nu_effective": scene.info["nu_effective"], **run_cost(result)}, scene.config)
