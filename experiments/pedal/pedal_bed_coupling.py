"""How the SPH bed passes its horizontal motion to the fluid: the circular orbit against a vertical-only bed and a
free-slip bed.

Steady-start 2D pedal tanks (λ = 1 m, 2a/λ = 0.01, ω̄ = 1 deep-water design, 6 periods fitted over the last
4) at h/λ = 0.05 (h/dx = 6), 0.1 (8) and 0.15 (12), each run three ways: ``circle``, the designed orbit
(x_b = y_b) on the no-slip wall, against the viscous pedal theory; ``vertical-bed``, the same y_b with
x_b = 0 (the bed moves vertically only), placed in the steady wave of that orbit and against the viscous theory
for it; ``free-slip``, the circular orbit on a free-slip wall, against the inviscid theory (in which x_b does
nothing). In the viscous theory the horizontal bed motion acts only through the Stokes layer (a few % of the
amplitude); the difference between circle and vertical-bed in the SPH tank shows how strongly the particle
wall drags the fluid.

What it studies: the bed's orbit and the wall condition under it; every other setting is the library's
(fixed bed lattice). ``--dx`` replaces the spacing at every depth, ``--depths`` picks depths. Smoke: h/λ =
0.1 at h/dx = 4, one period, unsettled, all three variants.
"""

from __future__ import annotations

import dataclasses

from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.pedal import steady_wave_particles
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import depth_cases, amplitude_figures, run_cost, tank_overrides
from fsiwave.theory import pedal_response

DEPTHS = {0.05: 6, 0.10: 8, 0.15: 12}
"""Particles over the depth at each h/λ."""
VARIANTS = ("circle", "vertical-bed", "free-slip")


def variant_scene(overrides, variant: str):
    """The steady-start scene of ``overrides`` run as ``variant``, and the theory amplitude (m) it is held
    against."""
    scene = build_scene(load_config(overrides=overrides))
    d = scene.theory
    if variant == "vertical-bed":
        # the rest lattice at the steady start's own c0, placed in the wave of the vertical-only orbit
        rest = build_scene(load_config(overrides=overrides + ['wave.start="rest"', "wave.ramp_periods=0",
                                                             f"sph.c0={scene.params.c0!r}"]))
        response = pedal_response(d.h, d.wavelength, d.omega, d.nu, 0j, d.y_b)
        particles = steady_wave_particles(rest.particles, response, float(d.k), scene.config.tank.length,
                                          scene.params.c0)
        scene = dataclasses.replace(scene, particles=particles,
                                    driven=tuple(dataclasses.replace(g, x_b=0j) for g in scene.driven))
        return scene, float(abs(response.eta))
    if variant == "free-slip":
        scene = dataclasses.replace(scene, params=dataclasses.replace(scene.params, slip="free-slip"))
        return scene, float(abs(pedal_response(d.h, d.wavelength, d.omega, 0.0, d.x_b, d.y_b).eta))
    return scene, float(abs(d.response.eta))


def run(args):
    """One row per depth and variant."""
    cases = depth_cases(args, DEPTHS)
    periods, fit = (1.0, 1.0) if args.smoke else (6.0, 4.0)
    for ratio, dx in cases:
        overrides = tank_overrides(ratio, dx, periods, fit, settle=not args.smoke)
        for variant in VARIANTS:
            scene, theory = variant_scene(overrides, variant)
            result = Simulation(scene, write=False, progress=False).run()
            figures = amplitude_figures(dataclasses.replace(result, theory_amplitude=theory))
            yield runner.stamp({"depth_over_wavelength": ratio, "depth_over_dx": round(ratio / dx, 6), "dx": dx,
                                "variant": variant, "slip": scene.params.slip, **figures, **run_cost(result)},
                               scene.config)
