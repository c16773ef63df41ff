"""Accuracy of the pedal tank at the defaults: the steady amplitude against the viscous pedal theory over the
resolution, at h/λ = 0.05, 0.1 and 0.15.

2D pedal tank one wavelength long (λ = 1 m), deep-water design at ω̄ = 1 (orbit from the viscous pedal theory
at the scheme's own ν = α h c₀/8), 2a/λ = 0.01, the library's steady start, 6 periods fitted at ω over the
last 4 at four probes, at the particles over the depth h/dx of ``RESOLUTIONS``. Also measured: the
two-frequency split (forced part at ω and the free wave at the tank's own ω₀, over the fit window), the
vertical-velocity amplitude at x = λ/2 at mid-depth and at the highest probe that stays wet against the
theory, and the cost. ``--ten-per-height`` runs the acceptance cases at ten particles per wave height
instead (``TEN_PER_HEIGHT``, then the small-wave control ``SMALL_WAVE_CONTROL``), over 12 periods so that the
split separates the free wave the linear start launches at ka = 0.13 (beat period 7-40 wave periods).

What it studies: the resolution (and with ``--ten-per-height`` the steepness); every scheme setting is the
library's. ``--dx`` replaces the spacings at every depth; ``--depths`` picks depths. Smoke: h/λ = 0.1 at 4
particles over the depth, one period, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.analysis.pedal_waves import forced_and_free, velocity_amplitudes
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides
from fsiwave.theory import dispersion_omega

RESOLUTIONS = {0.05: (4, 6, 8, 12, 16), 0.10: (4, 8, 12, 16, 24), 0.15: (6, 9, 12, 18, 24)}
"""Particles over the depth h/dx at each h/λ."""
PERIODS, FIT, STEEPNESS = 6.0, 4.0, 0.01
TEN_PER_HEIGHT = {0.05: (50, 0.01, 4.0, 3.0), 0.10: (24, 0.042, 12.0, 10.0), 0.15: (36, 0.042, 12.0, 10.0)}
"""(h/dx, 2a/λ, periods, fit periods) at each h/λ for H/dx = 10: at h/λ = 0.05 the small steepness itself at
h/dx = 50 (about 51 000 particles, so 4 periods); at 0.1 and 0.15 ka = 0.13."""
SMALL_WAVE_CONTROL = (0.15, 36, 0.01, 12.0, 10.0)
"""(h/λ, h/dx, 2a/λ, periods, fit) of the h/λ = 0.15 case at the same 36 particles over the depth with a small
wave (H/dx = 2.4): how much of the steep case's gain is the resolution and how much the steepness."""


def accuracy_row(ratio: float, dx: float, steepness: float, periods: float, fit: float, settle: bool = True) -> dict:
    """Run the steady-start tank of h/λ = ``ratio``, spacing ``dx`` (m), 2a/λ = ``steepness`` over ``periods``
    periods with the last ``fit`` fitted; return its stamped row."""
    overrides = tank_overrides(ratio, dx, periods, fit, steepness=steepness, profile_points=16, settle=settle)
    scene = build_scene(load_config(overrides=overrides))
    result = Simulation(scene, write=False, progress=False).run()
    k, h = 2 * math.pi, ratio
    omega0 = float(dispersion_omega(k, h))
    theory = result.theory_amplitude
    forced, free, omega0_sph = forced_and_free(result.time, result.eta, result.omega, omega0,
                                               (periods - fit) * scene.period)
    _, v, _ = velocity_amplitudes(result.time, result.profile["vel"], result.omega, fit)
    y = np.asarray(result.profile["y"])
    v_err = np.abs(v) / np.abs(np.asarray(scene.theory.response.v(y))) - 1
    mid = int(np.argmin(np.abs(y + 0.5 * h)))
    # the highest column point that stays in the water through the trough (y < -1.5 a)
    wet_top = np.flatnonzero((y < -1.5 * theory) & np.isfinite(v_err))
    top = int(wet_top[-1]) if wet_top.size else mid
    return runner.stamp({
        "depth_over_wavelength": ratio, "depth_over_dx": round(h / dx, 6), "dx": dx, "steepness": steepness,
        "H_over_dx": steepness / dx, "periods": periods, "fit_periods": fit, **amplitude_figures(result),
        "forced_error": float(np.mean(forced)) / theory - 1, "free_wave_mm": 1e3 * float(np.mean(free)),
        "omega0_over_linear": omega0_sph / omega0, "v_mid_error": float(v_err[mid]),
        "y_surface_probe": float(y[top]), "v_surface_error": float(v_err[top]),
        "nu_effective": scene.info["nu_effective"], "c0": scene.info["c0"], **run_cost(result)}, scene.config)


def run(args):
    """Rows of the resolution table (or of the ten-per-height cases with ``args.ten_per_height``)."""
    depths = getattr(args, "depths", None)
    if args.smoke:
        yield accuracy_row(0.1, 0.1 / 4, STEEPNESS, 1.0, 1.0, settle=False)
        return
    if getattr(args, "ten_per_height", False):
        for ratio, (n, steepness, periods, fit) in TEN_PER_HEIGHT.items():
            if depths is None or ratio in depths:
                yield accuracy_row(ratio, ratio / n, steepness, periods, fit)
        ratio, n, steepness, periods, fit = SMALL_WAVE_CONTROL
        if depths is None or ratio in depths:
            yield accuracy_row(ratio, ratio / n, steepness, periods, fit)
        return
    for ratio, resolutions in RESOLUTIONS.items():
        if depths is None or ratio in depths:
            for dx in args.dx or [ratio / n for n in resolutions]:
                yield accuracy_row(ratio, dx, STEEPNESS, PERIODS, FIT)
