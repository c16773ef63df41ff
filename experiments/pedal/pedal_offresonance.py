"""The pedal tank forced far above resonance (ω̄ = 2): accuracy over resolution for two smoothing lengths.

2D, λ = 1 m, h = 0.1 m, a = 10 mm, deep-water design at ω = 2√(gk), the library's steady start, 4 periods
fitted over the last 3, four probes, at h/dx = 5, 10 and 20. Far from the free-wave frequency the forced
response hardly feels the SPH free wave's frequency error (δη/η ≈ 0.33 δω₀/ω₀ here), so these runs show the
accuracy of the rest of the tank (the bed's forcing, the surface measure): the reference for how much of the
error at ω̄ = 1 is the amplified dispersion error.

What it studies: the smoothing length ``sph.h_factor`` (1.3 dx, the former default, and 2 dx, the
library's) at ω̄ = 2; every other setting is the library's. ``--dx`` replaces the spacings. Smoke: h/dx = 5,
one period, unsettled, both smoothing lengths.
"""

from __future__ import annotations

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides

RATIO, STEEPNESS, OMEGA_BAR = 0.1, 0.02, 2.0
H_FACTORS = (1.3, 2.0)
RESOLUTIONS = (5, 10, 20)


def run(args):
    """One row per smoothing length and resolution."""
    spacings = [RATIO / RESOLUTIONS[0]] if args.smoke else args.dx or [RATIO / n for n in RESOLUTIONS]
    periods, fit = (1.0, 1.0) if args.smoke else (4.0, 3.0)
    for h_factor in H_FACTORS:
        for dx in spacings:
            scene = build_scene(load_config(overrides=tank_overrides(
                RATIO, dx, periods, fit, steepness=STEEPNESS, settle=not args.smoke,
                **{"wave.omega_bar": OMEGA_BAR, "sph.h_factor": h_factor})))
            result = Simulation(scene, write=False, progress=False).run()
            yield runner.stamp({"depth_over_wavelength": RATIO, "depth_over_dx": round(RATIO / dx, 6), "dx": dx,
                                "omega_bar": OMEGA_BAR, "h_factor": h_factor, **amplitude_figures(result),
                                **run_cost(result)}, scene.config)
