"""(d) The paper's λ = 60 m case: 8 bottom segments, a 0.88 m pedalling diameter, 1 m particles.

The paper (Fig. 4b) reports a 2 m wave from a 0.88 m-diameter pedalling motion at λ = 60 m and f = 0.8 Hz, but
f = 0.8 Hz is the deep-water frequency of λ = g/(2π f²) = 2.44 m, not of 60 m (√(gk)/2π = 0.161 Hz); the depth
is not given. Here h = 6 m (h/λ = 0.1, the paper's Fig. 6 depth) and the orbit is prescribed
(``wave.pedal_diameter = 0.88``), so the linear pedal theory (at the scheme's ν) predicts the amplitude and the
SPH run measures it, at three forcing frequencies: the deep-water ω̄ = 1 (on 8 plates and on the continuous
bottom), the printed 0.8 Hz, and the ω̄ below resonance at which the inviscid theory gives the reported gain
2 m / 0.44 m. 10 periods, fitted over the last 4.

What it studies: the paper's case (a prescribed orbit, the segmented bottom, the forcing frequency); every
scheme setting is the library's. ``--dx`` replaces the spacing. Smoke: ω̄ = 1 on the plates, one period,
unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides
from fsiwave.theory import dispersion_omega, inviscid_pedal_gain

WAVELENGTH, DEPTH, DIAMETER, DX, HEIGHT = 60.0, 6.0, 0.88, 1.0, 2.0


def omega_bar_for_gain(gain: float, kh: float) -> float:
    """The ω̄ below resonance at which the inviscid gain |η/y_b| = 1/|cosh kh − sinh kh/ω̄²| equals ``gain``."""
    return math.sqrt(math.sinh(kh) / (math.cosh(kh) - 1.0 / gain))


def run(args):
    """One row per forcing frequency and bottom."""
    k = 2 * math.pi / WAVELENGTH
    kh = k * DEPTH
    omega_deep = math.sqrt(GRAVITY * k)
    cases = [("deep-water ω̄ = 1", 1.0, "segments"), ("deep-water ω̄ = 1", 1.0, "continuous"),
             ("f = 0.8 Hz as printed", 2 * math.pi * 0.8 / omega_deep, "segments"),
             ("ω̄ for the reported gain", omega_bar_for_gain(HEIGHT / (0.5 * DIAMETER), kh), "segments")]
    spacings = [DX] if args.smoke else args.dx or [DX]
    periods, fit = (1.0, 1.0) if args.smoke else (10.0, 4.0)
    for name, omega_bar, bottom in cases[:1] if args.smoke else cases:
        for dx in spacings:
            # the amplitude is the scene's nominal one only: the prescribed orbit sets the wave
            scene = build_scene(load_config(overrides=tank_overrides(
                DEPTH / WAVELENGTH, dx, periods, fit, steepness=HEIGHT / WAVELENGTH, wavelength=WAVELENGTH,
                settle=not args.smoke, **{"wave.pedal_diameter": DIAMETER, "wave.omega_bar": omega_bar,
                                          "wave.bottom": f'"{bottom}"', "wave.segments": 8})))
            result = Simulation(scene, write=False, progress=False).run()
            inviscid = float(inviscid_pedal_gain(kh, omega_bar)) * 0.5 * DIAMETER
            yield runner.stamp({
                "case": name, "bottom": bottom, "omega_bar": omega_bar, "dx": dx, "f_hz": result.omega / (2 * math.pi),
                "f_free_wave_hz": float(dispersion_omega(k, DEPTH)) / (2 * math.pi), "inviscid_theory_m": inviscid,
                "viscous_theory_m": result.theory_amplitude, "sph_m": result.mean_amplitude,
                "sph_gain_eta_over_D": result.mean_amplitude / DIAMETER,
                "theory_gain_eta_over_D": result.theory_amplitude / DIAMETER, **amplitude_figures(result),
                "steady": bool(np.all(result.fit.steady)), **run_cost(result)}, scene.config)
