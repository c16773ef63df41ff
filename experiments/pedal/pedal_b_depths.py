"""(b) Depth robustness (the paper's Fig. 4c): the surface profile along the tank at h/λ = 0.025, 0.05, 0.1 and
0.15, normalised by the fitted amplitude, against the linear cosine.

2D pedal tanks one wavelength long (λ = 1 m), h/dx = 6 (4 at h/λ = 0.025, where 6 would need 2 160 particles),
deep-water design at ω̄ = 1, 2a/λ = 0.01 (the paper's 2 % would break at h/λ = 0.025, where Miche's limit is
2a/λ = 0.022), 8 periods, the amplitude fitted over the last 4. The surface η(x) at 120 points at the last
sample, less its mean and divided by the probes' mean amplitude, is held against cos(kx − ωt + ψ) (ψ from the
probes' fitted phases): a robust method gives the same shape at every depth. Reported: the amplitude against
the theory, the rms deviation of the normalised profile from the cosine, and the profile itself.

What it studies: the depth; every setting is the library's. ``--dx`` replaces the spacing at every depth,
``--depths`` picks depths. Smoke: h/λ = 0.1 at h/dx = 4, one period, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import depth_cases, SurfaceProfile, amplitude_figures, run_cost, tank_overrides

DEPTHS = {0.025: 4, 0.05: 6, 0.1: 6, 0.15: 6}
"""Particles over the depth at each h/λ."""


def run(args):
    """One row per depth."""
    cases = depth_cases(args, DEPTHS)
    periods, fit = (1.0, 1.0) if args.smoke else (8.0, 4.0)
    for ratio, dx in cases:
        scene = build_scene(load_config(overrides=tank_overrides(ratio, dx, periods, fit, settle=not args.smoke)))
        surface = SurfaceProfile()
        result = Simulation(scene, write=False, progress=False, callbacks=[surface]).run()
        k = 2 * math.pi / scene.config.wave.wavelength
        # the wave's phase at x = 0 from the probe fits: η ≈ a cos(kx − ωt + ψ), ψ = phase_j − k x_j
        psi = float(np.angle(np.mean(np.exp(1j * (result.phase - k * result.probes_x)))))
        linear = np.cos(k * surface.x - result.omega * surface.t + psi)
        normalised = (surface.eta - np.mean(surface.eta)) / result.mean_amplitude
        yield runner.stamp({
            "depth_over_wavelength": ratio, "depth_over_dx": round(ratio / dx, 6), "dx": dx,
            **amplitude_figures(result), "profile_rms_vs_cosine": float(np.sqrt(np.mean((normalised - linear) ** 2))),
            "profile_t": surface.t, "profile_x": surface.x.round(6).tolist(),
            "profile_eta_normalised": normalised.round(5).tolist(), **run_cost(result)}, scene.config)
