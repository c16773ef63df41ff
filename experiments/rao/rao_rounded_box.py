"""Is the box's missing pitch resonance flow separation at its sharp bilges? The box of ``rao_box_sweep`` with
rounded bilges.

The same section (0.3 m long, 0.16 m high, draft 0.08 m, G 0.05 m above the keel, heave and pitch free, water
0.3 m deep: ``rao_box.toml``) with its two bilge corners rounded to 0.04 m, half the draft
(``hulls_rao/rounded_box_030_r40.stl``), at the default RAO protocol (24 periods fitted over the last 12,
ka = 0.024), pedal and paddle points at λ/L = 2.5 ... 5 across its heave peak and pitch resonance, at dx = 10 mm,
against bem2d of the same rounded section. Potential flow has no separation: with its bilges rounded the SPH
box's pitch damping comes within a few per cent of bem2d's (``body_radiation``), so its pitch resonance should
too. Each row also gives the wave that reaches the body in the body run over the body-free one, the errors per
that wave, and (pedal) the RAOs over successive windows.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box.toml"
HULL = HERE.parent / "hulls_rao" / "rounded_box_030_r40.stl"
WAVELENGTHS = (0.75, 0.9, 0.975, 1.05, 1.125, 1.2, 1.35, 1.5)
WINDOWS = ((6, 12), (12, 18), (18, 24), (12, 24))
SMOKE = ["sph.settle=false", "sweep.run_periods=1", "sweep.fit_periods=1", "sweep.wavelengths=[0.9]"]


def run(args) -> Iterator[dict]:
    """One row per point, wavemaker and spacing (smoke: one pedal point at 50 mm over one period)."""
    from fsiwave.rao import load_study, point_summary, run_points, window_raos
    from fsiwave.sweep import sweep_points

    for dx in (0.05,) if args.smoke else args.dx or (0.01,):
        base = load_study(SCENE, overrides=[f'body.mesh="{HULL.as_posix()}"', f"sph.dx={dx}",
                                            f"sweep.wavelengths={list(WAVELENGTHS)}", *(SMOKE if args.smoke else [])])
        for method in ("pedal",) if args.smoke else ("pedal", "paddle"):
            out = args.out / "raw" / f"rao_rounded_box_{method}_dx{1e3 * dx:g}{'_smoke' if args.smoke else ''}"
            study = run_points(base, out, method=method)
            for point, row in zip(sweep_points(base, method), study.rows):
                summary = point_summary(row, study.reference, study.body_length)
                arriving = summary["incident_body_run_ratio"]  # pedal only: None for a paddle point
                per_body_run = {f"{dof}_error_per_body_run_wave": (row[f"{dof}_amplitude"] / arriving
                                                                   / summary[f"{dof}_ref"] - 1) if arriving else None
                                for dof in ("heave", "pitch")}
                windows = window_raos(out / "records" / f"{point.key}.npz", WINDOWS) if method == "pedal" else None
                yield runner.stamp({"dx": dx, **summary, **per_body_run, "windows_heave_pitch": windows}, base)
