"""The wave a pedal RAO point's body meets: the body-free tank's wave along the whole tank, window by window.

A pedal RAO point holds the pedal theory's wave in a relaxation zone that covers the tank except a gap of half
a wavelength beyond each end of the hull; the RAO is per the body-free run's wave at the body centre, in the
middle of that gap. This case reruns such a body-free run, that of the rounded-bilge box's point
(``hulls_rao/rounded_box_030_r40.stl`` in ``rao_box.toml``, at the default RAO protocol: ka = 0.024, 24
periods) at λ = 0.75 m (λ/L = 2.5, where its heave misses by the most), with probes every λ/8 along the tank,
and fits the wave amplitude and the mean level at every probe over successive 6-period windows 3 periods
apart. The setting studied is the relaxation zone: ``zone`` (the RAO point's tank) and ``nozone`` (the bare
periodic pedal tank, warm-started as the RAO points are), at dx = 20 and 10 mm.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box.toml"
HULL = HERE.parent / "hulls_rao" / "rounded_box_030_r40.stl"
WAVELENGTH = 0.75
SMOKE = ["sph.settle=false", "sweep.run_periods=2", "sweep.fit_periods=1"]


def body_free_run(base, zone: bool) -> dict:
    """The body-free tank of the pedal RAO point of ``base`` (one wavelength in its sweep), as
    :func:`fsiwave.rao.run_rao_point` builds it, with probes every λ/8 (with its relaxation zone when
    ``zone``); its records: time (s), eta (n_t, n_probes) (m), probes (m), omega (rad/s), target amplitude (m),
    body_x, zone_half_width, tank_length, half_body (m), periods, particles, steps, the run's config."""
    from fsiwave.rao import (RELAXATION_RATE, RELAXED_MIN_WAVELENGTHS, hull_length, hull_on_cell_faces, point_config,
                             relaxation_half_width)
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.body import add_pedal_relaxation, hull_half_length, scene_body, start_with_pedal_wave
    from fsiwave.scenes.config import BodyConfig
    from fsiwave.simulation import Simulation
    from fsiwave.sweep import sweep_points

    config, fig = point_config(base, sweep_points(base, "pedal")[0], RELAXED_MIN_WAVELENGTHS, hull_length(base))
    length, lam = config.tank.length, fig["wavelength"]
    half_body = hull_half_length(scene_body(build_scene(config.with_values({"sph.settle": False}))))
    x_b = hull_on_cell_faces(fig["body_x"], half_body, config.sph.dx)  # where run_rao_point puts it
    probes = [round(float(x), 6) for x in np.arange(0.0, length - 1e-9, lam / 8)]
    free = config.replace(body=BodyConfig()).with_values({"output.probes_x": probes})
    scene = start_with_pedal_wave(build_scene(free))
    half_width = relaxation_half_width(length, half_body, lam, base.sweep.relaxation_gap)
    if zone:
        scene = add_pedal_relaxation(scene, half_width, RELAXATION_RATE * fig["omega"],
                                     centre=(x_b + 0.5 * length) % length)
    result = Simulation(scene, write=False, progress=False).run()
    return {"time": result.time, "eta": result.eta, "probes": np.asarray(probes), "omega": fig["omega"],
            "wavelength": lam, "target": float(scene.theory_amplitude), "body_x": x_b, "zone_half_width": half_width,
            "tank_length": length, "half_body": half_body, "periods": free.run.periods,
            "particles": result.particles, "steps": result.steps, "config": free}


def windows(run: dict, zone: bool) -> list:
    """Per 6-period window 3 periods apart (the whole run when shorter): amplitude over target at the body
    centre, its extremes in the gap and in the zone, the tank-average mean level (mm) and the amplitude
    over target at every probe."""
    from fsiwave.analysis.harmonics import fit_harmonic

    probes, target, omega = run["probes"], run["target"], run["omega"]
    x_b, length = run["body_x"], run["tank_length"]
    period = 2 * np.pi / omega
    # periodic distance from the body centre: the gap is |d| < half_body + gap λ, the zone the rest
    distance = np.abs((probes - x_b + 0.5 * length) % length - 0.5 * length)
    in_gap = distance < 0.5 * length - run["zone_half_width"] if zone else np.ones(probes.size, dtype=bool)
    periods = int(round(run["periods"]))
    spans = [(s, s + 6) for s in range(3, periods - 5, 3)] or [(0, periods)]
    out = []
    for a, b in spans:
        fit = fit_harmonic(run["time"], run["eta"], omega, t_start=a * period, t_end=b * period)
        amplitude = np.abs(np.asarray(fit.complex_amplitude)) / target
        outside = amplitude[~in_gap] if np.any(~in_gap) else amplitude
        out.append({"periods": [a, b], "at_body": float(np.interp(x_b, probes, amplitude)),
                    "gap_min_max": [float(amplitude[in_gap].min()), float(amplitude[in_gap].max())],
                    "zone_min_max": [float(outside.min()), float(outside.max())] if zone else None,
                    "mean_level_mm": float(1e3 * np.mean(fit.mean)),
                    "amplitude_over_target": [round(float(v), 5) for v in amplitude]})
    return out


def run(args) -> Iterator[dict]:
    """One row per tank (zone, nozone) and spacing (smoke: both at 50 mm over two periods)."""
    from fsiwave.rao import load_study

    for dx in (0.05,) if args.smoke else args.dx or (0.02, 0.01):
        base = load_study(SCENE, overrides=[f'body.mesh="{HULL.as_posix()}"', f"sph.dx={dx}",
                                            f"sweep.wavelengths=[{WAVELENGTH}]", *(SMOKE if args.smoke else [])])
        for zone in (True, False):
            result = body_free_run(base, zone)
            yield runner.stamp({"dx": dx, "tank": "zone" if zone else "nozone", "wavelength": result["wavelength"],
                                "lambda_over_L": result["wavelength"] / 0.3, "tank_length": result["tank_length"],
                                "body_x": result["body_x"], "target_mm": 1e3 * result["target"],
                                "zone_half_width": result["zone_half_width"] if zone else None,
                                "probes_x": result["probes"].tolist(), "windows": windows(result, zone),
                                "particles": int(result["particles"]), "steps": int(result["steps"])},
                               result["config"])
