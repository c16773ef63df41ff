"""Paddle efficiency ε = a/s = H/S (a the radiated amplitude, s = S/2 the paddle's displacement amplitude at
the still-water level) against h/λ for a piston and a floor-hinged flap: SPH at three depths against
Biésel's transfer function, at the library's defaults.

λ = 1 m, H/λ = 0.04 (less for the shallow flap, whose stroke would otherwise exceed 0.7 h), h/λ = 0.08,
0.24, 0.6 at λ/dx = 100, 50, 40 (h/dx = 8, 12, 24). The generated amplitude is the fit a0 e^{-δx} over
λ/2..1.5 λ extrapolated to the paddle, which removes the scheme's decay along the tank; the raw mean over
λ..1.5 λ is given too. Draws ``paddle_efficiency.png`` (Biésel's curves over 0.02 <= h/λ <= 1 and the
points of this run).

Smoke: the piston at h/λ = 0.24, dx = 40 mm, 2 periods, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.analysis.paddle_decay import decay_fit
from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory, whole_spacing_depth
from fsiwave.theory import flap_height_to_stroke, piston_height_to_stroke

WAVELENGTH = 1.0
DEPTHS = ((0.08, 100), (0.24, 50), (0.6, 40))
"""(h/λ, λ/dx) of the three tanks."""


def biesel(paddle: str, h_over_lambda):
    """Biésel's H/S of a ``paddle`` (piston, or flap hinged at the floor) at depth / wavelength ``h_over_lambda``."""
    kh = 2 * math.pi * np.asarray(h_over_lambda, dtype=float)
    return piston_height_to_stroke(kh) if paddle == "piston" else flap_height_to_stroke(kh, 0.0)


def row(paddle: str, h_over_lambda: float, dx: float, smoke: bool = False) -> dict:
    """The stamped row of one ``paddle`` in water ``h_over_lambda`` wavelengths deep at spacing ``dx`` (m)."""
    depth = whole_spacing_depth(2 * math.pi * h_over_lambda, WAVELENGTH, dx)
    k = 2 * math.pi / WAVELENGTH
    cg_over_c = 0.5 * (1 + 2 * k * depth / math.sinh(2 * k * depth))
    periods = 2.0 if smoke else float(math.ceil(3.5 + 1.5 / cg_over_c))  # the ramped wave has passed 1.5 λ
    # H/λ = 0.04, or less where that stroke would exceed 0.7 h (the scene refuses S > h): the shallow flap
    amplitude = min(0.02 * WAVELENGTH, 0.35 * depth * float(biesel(paddle, depth / WAVELENGTH)))
    text = paddle_tank_toml(paddle, depth, WAVELENGTH, amplitude, 2.25 * WAVELENGTH,
                            np.arange(0.25, 1.5001, 0.05) * WAVELENGTH, periods=periods, fit=1.0 if smoke else 2.0,
                            dx=dx, ramp=1.0 if smoke else 1.5, beach_length=0.75 * WAVELENGTH,
                            settle=False if smoke else None)
    scene, result, wall = run_in_memory(text)
    x, amp = np.asarray(result.probes_x), np.asarray(result.amplitude)
    a0, delta = decay_fit(x, amp, 0.5 * WAVELENGTH, 1.5 * WAVELENGTH)
    half_stroke = 0.5 * scene.info["stroke"]
    raw = float(np.mean(amp[(x >= WAVELENGTH) & (x <= 1.5 * WAVELENGTH)]))
    return runner.stamp({
        "paddle": paddle, "h_over_lambda": depth / WAVELENGTH, "kh": k * depth, "dx": dx, "depth_over_dx": depth / dx,
        "wave_height_over_dx": 2 * amplitude / dx, "stroke": 2 * half_stroke,
        "efficiency_biesel": scene.info["height_to_stroke"], "efficiency_sph_x0": a0 / half_stroke,
        "efficiency_sph_1_1p5": raw / half_stroke, "error_x0": a0 / scene.theory_amplitude - 1,
        "error_1_1p5": raw / scene.theory_amplitude - 1, "decay_per_wavelength": delta * WAVELENGTH,
        "particles": int(result.particles), "steps": int(result.steps), "wall_s": round(wall, 1)}, scene.config)


def plot(rows, path) -> None:
    """Biésel's efficiency curves and the SPH points of ``rows``, written to ``path``."""
    from matplotlib.figure import Figure

    grid = np.geomspace(0.02, 1.0, 200)
    fig = Figure(figsize=(6, 4))
    ax = fig.subplots()
    for paddle, colour in (("piston", "C0"), ("flap", "C1")):
        ax.plot(grid, biesel(paddle, grid), color=colour, label=f"{paddle}: Biésel")
        mine = [r for r in rows if r["paddle"] == paddle]
        if mine:
            hl = [r["h_over_lambda"] for r in mine]
            ax.plot(hl, [r["efficiency_sph_x0"] for r in mine], "o", color=colour,
                    label=f"{paddle}: SPH (extrapolated to the paddle)")
            ax.plot(hl, [r["efficiency_sph_1_1p5"] for r in mine], "x", color=colour,
                    label=f"{paddle}: SPH (mean over λ..1.5λ)")
    ax.set_xscale("log")
    ax.set_xlabel("h / λ")
    ax.set_ylabel("ε = a / s = H / S")
    ax.legend(fontsize=7)
    stamp = rows[0]["provenance"]
    ax.set_title(f"paddle_efficiency: fsiwave {stamp['version']}, commit {stamp['commit'][:12]}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def run(args):
    """Each paddle of ``--paddle`` at each depth, at the depth's spacing or each of ``--dx`` (smoke: the
    piston at h/λ = 0.24, dx = 40 mm); draws ``paddle_efficiency.png`` in ``--out``."""
    rows = []
    for paddle in (("piston",) if args.smoke else args.paddle):
        for h_over_lambda, per_wavelength in (DEPTHS[1:2] if args.smoke else DEPTHS):
            for dx in ((0.04,) if args.smoke else args.dx or (WAVELENGTH / per_wavelength,)):
                rows.append(row(paddle, h_over_lambda, dx, args.smoke))
                yield rows[-1]
    plot(rows, args.out / f"paddle_efficiency{'_smoke' if args.smoke else ''}.png")
