"""A 3D box barge in head seas in the pedal tank, six DOFs with surge softly moored, against Capytaine.

The scene ``rao_box_3d.toml`` (box 0.3 m long, 0.2 m wide, draft 0.1 m, G 0.05 m above the keel, surge on a
spring of natural period 4 s, a tank 0.5 m wide, periodic across, 0.3 m deep, dx = 25 mm), λ/L = 2.5, 3, 4,
each point the 2D sweep's pedal point extruded across the tank (``fsiwave.rao.run_rao_point``) at the default
RAO protocol; the incident wave from a body-free run of the same tank 14 spacings wide (the wave does not vary
across). Reference: ``fsiwave.theory.bem3d`` (Capytaine, ``pip install -e ".[bem]"``) for the same mesh,
mass, G, inertia and spring in open water 0.3 m deep, with the finite-depth Airy wave. Two differences from the
tank are measured and reported rather than corrected: the periodic width makes the tank a row of boxes 0.5 m
apart; and the pedal wave has the deep-water profile e^{ky} where the reference's has the finite-depth one, its
effect measured on the box's 2D section with bem2d, which has both (``heave_deep_over_airy_2d``,
``pitch_deep_over_airy_2d``). Each row also gives how far heave and pitch move when fitted over other windows
(the last 2 periods, either half of the fit window): a slow free oscillation shows there.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box_3d.toml"
LENGTH, BREADTH, HEIGHT, DRAFT, COG_ABOVE_KEEL = 0.3, 0.2, 0.2, 0.1, 0.05
SMOKE = ["sph.dx=0.075", "tank.width=1.05", "sph.settle=false", "sweep.run_periods=1", "sweep.fit_periods=1",
         "sweep.wavelengths=[0.45]", 'body.dofs=["heave"]']
"""Smoke: one point at 75 mm in a tank 1.05 m wide (three neighbour cells across), one period of a 0.45 m wave
(a short period and tank), heave only, the fluid unsettled, no Capytaine reference (its set-up alone outlasts
the runs)."""


def deep_over_airy(base, omegas) -> list:
    """Per ω (rad/s): the 2D section's heave and pitch RAO with the deep-profile incident wave over those
    with the Airy wave (bem2d), mass and inertia per metre of the 3D box's."""
    from fsiwave.rao import reference_inputs
    from fsiwave.theory.bem2d import rectangle, section_rao

    inputs, _ = reference_inputs(base)
    y_g = -DRAFT + COG_ABOVE_KEEL
    section = rectangle(LENGTH, DRAFT, freeboard=HEIGHT - DRAFT)
    mass, inertia = inputs["mass"] / BREADTH, float(inputs["inertia"][2, 2]) / BREADTH
    spring = {"surge": inputs["springs"]["surge"] / BREADTH}
    r = {incident: section_rao(section, omegas, base.tank.depth, mass, (0.0, y_g), inertia,
                               dofs=("surge", "heave", "pitch"), springs=spring, incident=incident)
         for incident in ("deep", "airy")}
    return [[float(r["deep"].heave_rao[i] / r["airy"].heave_rao[i]),
             float(r["deep"].pitch_rao_per_ka[i] / r["airy"].pitch_rao_per_ka[i])] for i in range(len(omegas))]


def window_spread(path: Path, fit_periods: float) -> dict:
    """How far the fitted |heave| and |pitch| of a point's records (``path``, .npz) move when the fit window is
    the last 2 periods, or either half of the last ``fit_periods``, instead of all of them: {dof: [lowest,
    highest] / the full window's − 1}; without a held dof, empty when the fit window is under two periods."""
    from fsiwave.analysis.harmonics import fit_harmonic

    with np.load(path) as records:
        t, motion = records["motion_time"], records["motion"]
        omega, t_end = float(records["fig_omega"]), float(records["fig_window_end"])
    period = 2 * math.pi / omega
    windows = [(fit_periods, 0.0), (2.0, 0.0), (fit_periods, fit_periods / 2), (fit_periods / 2, 0.0)]
    windows = [w for w in windows if w[0] - w[1] >= 1.0]  # a fit needs a whole period
    spread = {}
    for name, j in (("heave", 1), ("pitch", 4)) if len(windows) > 1 else ():
        amps = [abs(fit_harmonic(t, motion[:, j], omega, t_start=t_end - a * period, t_end=t_end - b * period,
                                 drift=True).complex_amplitude) for a, b in windows]
        if amps[0] > 0:  # a held dof has nothing to spread
            spread[name] = [float(min(amps[1:]) / amps[0] - 1), float(max(amps[1:]) / amps[0] - 1)]
    return spread


def run(args) -> Iterator[dict]:
    """One row per point and spacing (smoke: :data:`SMOKE`)."""
    from fsiwave.rao import load_study, point_summary, run_points
    from fsiwave.sweep import sweep_points

    for dx in (0.075,) if args.smoke else args.dx or (0.025,):
        base = load_study(SCENE, overrides=[f"sph.dx={dx}", *(SMOKE if args.smoke else [])])
        free_width = 14 * dx if 14 * dx < base.tank.width else None  # the narrowest periodic width of the kernel
        out = args.out / "raw" / f"rao_box_3d_dx{1e3 * dx:g}{'_smoke' if args.smoke else ''}"
        study = run_points(base, out, method="pedal", free_width=free_width, reference=not args.smoke)
        ratios = deep_over_airy(base, [r["omega"] for r in study.rows])
        for point, row, ratio in zip(sweep_points(base, "pedal"), study.rows, ratios):
            summary = {"dx": dx, "width": base.tank.width, "free_width": free_width,
                       **point_summary(row, study.reference, study.body_length)}
            spread = window_spread(out / "records" / f"{point.key}.npz", base.sweep.fit_periods)
            yield runner.stamp({**summary, "heave_deep_over_airy_2d": ratio[0], "pitch_deep_over_airy_2d": ratio[1],
                                "heave_window_spread": spread.get("heave"),
                                "pitch_window_spread": spread.get("pitch")}, base)
