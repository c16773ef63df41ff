"""(a) No decay along the tank: the steady amplitude at 16 probes along a pedal tank four wavelengths long.

2D, λ = 1 m, h/λ = 0.1, h/dx = 5 (dx = 20 mm), deep-water design at ω̄ = 1, 2a/λ = 0.01, 10 periods, the
amplitude fitted over the last 4 at every probe. A paddle tank's wave decays with the distance from the
paddle; here the wave is forced everywhere, so the amplitude along the tank should be flat up to the probes'
scatter: a linear fit a(x) = a0 (1 + s x) measures any systematic growth or decay. Draws the amplitude along
the tank (``pedal_a_decay.png`` in the result folder).

What it studies: the tank's length (four wavelengths); every other setting is the library's. Smoke: h/dx = 4,
one period, unsettled.
"""

from __future__ import annotations

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.analysis.stamped_figure import save_figure
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides

RATIO, WAVELENGTHS = 0.1, 4


def run(args):
    """One row per spacing (default 20 mm), and the figure of the first."""
    spacings = [RATIO / 4] if args.smoke else args.dx or [0.02]
    periods, fit = (1.0, 1.0) if args.smoke else (10.0, 4.0)
    for i, dx in enumerate(spacings):
        scene = build_scene(load_config(overrides=tank_overrides(RATIO, dx, periods, fit, wavelengths=WAVELENGTHS,
                                                                 settle=not args.smoke)))
        result = Simulation(scene, write=False, progress=False).run()
        x, a = np.asarray(result.probes_x), np.asarray(result.amplitude)
        slope, intercept = np.polyfit(x, a, 1)
        row = runner.stamp({"depth_over_wavelength": RATIO, "depth_over_dx": round(RATIO / dx, 6), "dx": dx,
                            "wavelengths": WAVELENGTHS, "probes_x": x.tolist(), **amplitude_figures(result),
                            "probes_phase_rad": np.asarray(result.phase).tolist(),
                            "trend_per_m": float(slope / intercept), **run_cost(result)}, scene.config)
        if i == 0:
            _figure(row, args.out / f"pedal_a_decay{'_smoke' if args.smoke else ''}.png")
        yield row


def _figure(row: dict, path) -> None:
    """The amplitude along the tank against the theory, stamped with the commit."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stamp = row["provenance"]
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.plot(row["probes_x"], row["probes_mm"], "o-", label="SPH steady amplitude")
    ax.axhline(row["theory_mm"], color="k", ls="--", label="viscous pedal theory")
    ax.set_ylim(0, 1.5 * max(max(row["probes_mm"]), row["theory_mm"]))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("amplitude (mm)")
    ax.set_title(f"pedal tank of {row['wavelengths']} wavelengths, h/dx = {row['depth_over_dx']:g}", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, stamp)
