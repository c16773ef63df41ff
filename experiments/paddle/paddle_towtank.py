"""The paper's tow tank (Fig. 3b): the normalised amplitude against distance from a floor-hinged flap at three
particle diameters, and the spacing that keeps the loss below 10 % over six wavelengths, at the library's
defaults.

The paper's tank: L = 520 m, h = 40 m, λ ≈ 60 m, amplitude 2 m near the paddle, floor-hinged flap, a sloping
beach (here the damping zone over the last wavelength inside L, which reflects less and costs fewer
particles). Spacings D = 4, 2.857 and 2 m (λ/D = 15, 21, 30; H/D = 1, 1.4, 2), 16 periods (ramp 2, fit over
the last 2): the wave has reached six wavelengths and is steady there. The paper's D ≈ 0.1 m (λ/D = 600)
would need about 2 million particles and 0.9 million steps, so the spacing is extrapolated: from the loss
over six wavelengths, 1 - a(6.5λ)/a(0.5λ), the decay rate δ = -ln(1 - loss)/(6λ) is fitted as C D^p over
the spacings of the run and solved for a 10 % loss (a last row, ``fit``).

Smoke: D = 5 m for 2 periods, unsettled (no fit: one spacing).
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory

LENGTH, DEPTH, WAVELENGTH, AMPLITUDE = 520.0, 40.0, 60.0, 2.0
SPACINGS = (4.0, 40.0 / 14.0, 2.0)


def loss_over_six(x, amp) -> float:
    """1 - a(6.5 λ)/a(0.5 λ), the fitted amplitudes ``amp`` (m) at ``x`` (m) averaged over ±λ/4 around each."""
    def around(x0):
        return float(np.mean(amp[np.abs(x - x0) <= WAVELENGTH / 4]))
    return 1.0 - around(6.5 * WAVELENGTH) / around(0.5 * WAVELENGTH)


def row(dx: float, smoke: bool = False):
    """(stamped row, scene config) of the tank at spacing ``dx`` (m)."""
    text = paddle_tank_toml("flap", DEPTH, WAVELENGTH, AMPLITUDE, LENGTH, np.arange(15.0, 420.0 + 1e-9, 7.5),
                            periods=2.0 if smoke else 16.0, fit=1.0 if smoke else 2.0, dx=dx,
                            ramp=1.0 if smoke else 2.0, beach_length=WAVELENGTH, settle=False if smoke else None)
    scene, result, wall = run_in_memory(text)
    x, amp = np.asarray(result.probes_x), np.asarray(result.amplitude)
    loss = loss_over_six(x, amp)
    return runner.stamp({
        "dx": dx, "wavelength_over_D": WAVELENGTH / dx, "height_over_D": 2 * AMPLITUDE / dx,
        "loss_six_wavelengths": loss, "decay_rate_per_m": -math.log(max(1.0 - loss, 1e-12)) / (6 * WAVELENGTH),
        "near_over_biesel": float(np.mean(amp[np.abs(x - 30) <= 15]) / scene.theory_amplitude),
        "biesel_amplitude": float(scene.theory_amplitude), "stroke": float(scene.info["stroke"]),
        "x": x.tolist(), "normalised": (amp / scene.theory_amplitude).tolist(),
        "particles": int(result.particles), "steps": int(result.steps), "wall_s": round(wall, 1)},
        scene.config), scene.config


def decay_power_law(spacings, rates) -> tuple[float, float, float]:
    """Fit δ = C D^p to the decay ``rates`` (1/m) at ``spacings`` D (m): (C, p, the D in m of a 10 % loss over
    six wavelengths)."""
    p, log_c = np.polyfit(np.log(spacings), np.log(rates), 1)
    target = -math.log(0.9) / (6 * WAVELENGTH)
    return float(math.exp(log_c)), float(p), float(math.exp((math.log(target) - log_c) / p))


def run(args):
    """The tank at D = 4, 2.857, 2 m or each of ``--dx``, then the fit over them (smoke: D = 5 m, no fit)."""
    rows, configs = [], {}
    for dx in ((5.0,) if args.smoke else args.dx or SPACINGS):
        r, configs[dx] = row(dx, args.smoke)
        rows.append(r)
        yield r
    if len(rows) >= 2:
        c, p, d10 = decay_power_law([r["dx"] for r in rows], [r["decay_rate_per_m"] for r in rows])
        # stamped with the finest run's configuration: the others differ from it in sph.dx only
        yield runner.stamp({"fit": "decay rate C D^p", "spacings": [r["dx"] for r in rows], "coefficient": c,
                            "exponent_p": p, "D_for_10_percent": d10, "wavelength_over_D": WAVELENGTH / d10,
                            "height_over_D": 2 * AMPLITUDE / d10,
                            "particles_full_tank": LENGTH * DEPTH / d10 ** 2}, configs[min(configs)])
