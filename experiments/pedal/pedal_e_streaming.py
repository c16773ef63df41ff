"""(e, continued) 30 periods of a pedal tank: the mean level, the fluid volume and the streaming mean current.

2D, λ = 1 m, h/λ = 0.1, h/dx = 4, deep-water design at ω̄ = 1, 2a/λ = 0.01, 30 periods. A column of 8 velocity
probes at x = λ/2 records u(t); the Eulerian mean current is the mean of u over each block of 5 periods after
the first 5, held against the surface Stokes drift of deep water a²ωk, the order of the mean flows a viscous
orbital motion drives. Also: the volume change, the mean level at the start and at the end, and the amplitude
over the last 4 periods. The histories (time, volume, mean level, the first probe) go to
``raw/pedal_e_streaming.npz``.

What it studies: the long run; every setting is the library's. Smoke: 2 periods in blocks of one, unsettled.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides

RATIO = 0.1


def run(args):
    """One row per spacing (default h/dx = 4)."""
    periods, block, fit = (2, 1, 1.0) if args.smoke else (30, 5, 4.0)
    for dx in args.dx or [RATIO / 4]:
        scene = build_scene(load_config(overrides=tank_overrides(RATIO, dx, float(periods), fit, profile_points=8,
                                                                 settle=not args.smoke)))
        result = Simulation(scene, write=False, progress=False).run()
        t, period = result.time, scene.period
        u = result.profile["vel"][:, :, 0]
        a, omega = result.theory_amplitude, result.omega
        stokes = a * a * omega * 2 * math.pi / scene.config.wave.wavelength
        blocks = []
        for start in range(block, periods, block):
            sel = (t >= start * period) & (t < (start + block) * period)
            blocks.append({"from_period": start, "to_period": start + block,
                           "u_mean_over_stokes": (np.nanmean(u[sel], axis=0) / stokes).tolist()})
        late = np.nanmean(u[t >= (periods - block) * period], axis=0)
        vol, level = result.diagnostics["volume"], result.diagnostics["mean_level"]
        raw = args.out / "raw"
        raw.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(raw / f"pedal_e_streaming_dx{1e3 * dx:g}mm{'_smoke' if args.smoke else ''}.npz",
                            time=t, volume=vol, mean_level=level, eta_probe0=result.eta[:, 0],
                            profile_y=result.profile["y"], profile_u=u)
        yield runner.stamp({
            "depth_over_wavelength": RATIO, "depth_over_dx": round(RATIO / dx, 6), "dx": dx, "periods": periods,
            **amplitude_figures(result), "volume_change": float(vol[-1] / vol[0] - 1),
            "mean_level_start_mm": 1e3 * float(level[0]), "mean_level_end_mm": 1e3 * float(level[-1]),
            "leaked": int(result.diagnostics["leaked"].max()), "stokes_drift_mm_s": 1e3 * stokes,
            "profile_y": np.asarray(result.profile["y"]).tolist(), "blocks": blocks,
            "late_u_mean_min_mm_s": 1e3 * float(np.nanmin(late)), "late_u_mean_max_mm_s": 1e3 * float(np.nanmax(late)),
            **run_cost(result)}, scene.config)
