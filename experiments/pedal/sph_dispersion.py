"""The SPH free wave's dispersion and damping: a progressive Airy wave in a periodic tank, with no forcing.

A 2D pedal tank one wavelength long (λ = 1 m) with its bottom held still starts inside a linear Airy progressive
wave of amplitude a = 5 mm (2a/λ = 0.01): every fluid particle is displaced, given the Airy velocity and the
Lagrangian pressure (:func:`fsiwave.scenes.pedal.steady_wave_particles` with :func:`fsiwave.theory.airy`), so
that nothing but the free wave is present; c₀ = 10 √(g (h + 2a + dx)), the column the start holds. Over 3
periods the four probes are fitted with mean + e^{−γt}(A cos ωt + B sin ωt), one (ω, γ) for all
(:func:`fsiwave.analysis.pedal_waves.fit_decaying_wave`). ω is held against the inviscid √(gk tanh kh) and
Re ω of the viscous no-slip free wave (:func:`fsiwave.theory.viscous_free_wave_omega`) at ν_eff = α h c₀/8, γ
against −Im ω of the same root and Lamb's deep-water 2νk² (the free-slip runs' references are the inviscid ω
and Lamb's γ): γ_SPH/γ_theory ≈ 1 says α h c₀/8 is the viscosity this scheme really has for waves.

What it studies: the smoothing length ``sph.h_factor`` (1.3 dx, the former default, 1.5, 1.7 and 2 dx, the
library's) and, at h/λ = 0.15, the bed's wall condition (no-slip, free-slip); every other setting is the
library's. ``--depths`` picks depths; ``--dx`` replaces the spacings of every case. Smoke: h/λ = 0.1, h/dx = 5
at 2 dx, one period, unsettled.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from fsiwave.analysis.pedal_waves import fit_decaying_wave
from fsiwave.constants import GRAVITY
from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.pedal import steady_wave_particles
from fsiwave.simulation import Simulation
from fsiwave.sph import sound_speed
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import run_cost, tank_overrides
from fsiwave.theory import airy, dispersion_omega, viscous_free_wave_omega

WAVELENGTH, AMPLITUDE, PERIODS = 1.0, 0.005, 3.0
CASES = ([(h_factor, "no-slip", ratio, n) for h_factor in (1.3, 2.0)
          for ratio, n in ((0.05, 5), (0.1, 5), (0.1, 10), (0.1, 20), (0.15, 6))]
         + [(h_factor, "no-slip", 0.1, 5) for h_factor in (1.5, 1.7)]
         + [(2.0, "no-slip", 0.15, n) for n in (12, 18, 24)] + [(2.0, "free-slip", 0.15, n) for n in (12, 24)])
"""(h_factor, bed wall condition, h/λ, h/dx) of every run."""


def free_wave_scene(ratio: float, dx: float, h_factor: float, slip: str, periods: float, settle: bool = True):
    """The periodic tank of h/λ = ``ratio`` at spacing ``dx`` (m), smoothing length ``h_factor`` dx and bed wall
    ``slip``, its bottom still, started inside the Airy wave of amplitude AMPLITUDE, run for ``periods`` of
    the linear free wave; returns (scene, linear ω in rad/s, c₀ in m/s)."""
    h = ratio * WAVELENGTH
    k = 2 * math.pi / WAVELENGTH
    omega = float(dispersion_omega(k, h, GRAVITY))
    c0 = sound_speed(h + 2 * AMPLITUDE + dx, 2 * AMPLITUDE * omega, GRAVITY)
    # the rest lattice (settled where asked), then displaced into the free wave
    overrides = tank_overrides(ratio, dx, periods, 1.0, steepness=2 * AMPLITUDE / WAVELENGTH, wavelength=WAVELENGTH,
                               settle=settle, **{"wave.start": '"rest"', "wave.ramp_periods": 0.0, "sph.c0": repr(c0),
                                                  "sph.h_factor": h_factor})
    scene = build_scene(load_config(overrides=overrides))
    particles = steady_wave_particles(scene.particles, airy(h, k, AMPLITUDE, g=GRAVITY), k, WAVELENGTH, c0)
    still = tuple(dataclasses.replace(g, x_b=0j, y_b=0j) for g in scene.driven)
    period = 2 * math.pi / omega
    scene = dataclasses.replace(scene, particles=particles, driven=still, omega=omega, period=period,
                                t_end=periods * period, theory_amplitude=AMPLITUDE, target_amplitude=AMPLITUDE,
                                params=dataclasses.replace(scene.params, slip=slip))
    return scene, omega, c0


def run(args):
    """One row per case."""
    depths = getattr(args, "depths", None)
    if args.smoke:
        cases, periods = [(2.0, "no-slip", 0.1, 0.1 / 5)], 1.0
    else:
        cases = [(f, slip, ratio, dx) for f, slip, ratio, n in CASES if depths is None or ratio in depths
                 for dx in args.dx or [ratio * WAVELENGTH / n]]
        periods = PERIODS
    k = 2 * math.pi / WAVELENGTH
    for h_factor, slip, ratio, dx in cases:
        scene, omega, c0 = free_wave_scene(ratio, dx, h_factor, slip, periods, settle=not args.smoke)
        result = Simulation(scene, write=False, progress=False).run()
        t, eta = np.asarray(result.time), np.asarray(result.eta)
        sel = t >= 0.25 * scene.period  # past the discretisation's first adjustment
        w, gamma, amplitudes = fit_decaying_wave(t[sel], eta[sel], omega)
        nu = scene.info["nu_effective"]
        viscous = viscous_free_wave_omega(k, ratio * WAVELENGTH, nu, GRAVITY)
        yield runner.stamp({
            "h_factor": h_factor, "slip": slip, "depth_over_wavelength": ratio,
            "depth_over_dx": round(ratio * WAVELENGTH / dx, 6), "dx": dx, "omega_sph": w, "omega_linear": omega,
            "omega_viscous": viscous.real, "omega_error": w / omega - 1, "omega_error_viscous": w / viscous.real - 1,
            "gamma_sph": gamma, "gamma_viscous": -viscous.imag, "gamma_lamb": 2 * nu * k * k,
            "gamma_ratio": gamma / -viscous.imag, "amplitude_start_mm": 1e3 * float(np.mean(amplitudes)),
            "nu_effective": nu, "c0": c0, **run_cost(result)}, scene.config)
