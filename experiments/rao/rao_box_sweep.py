"""The 2D box barge's heave and pitch RAOs in the pedal and paddle tanks against the 2D linear reference.

Box 0.3 m long, 0.16 m high, draft 0.08 m, G 0.05 m above the keel, heave and pitch free, water 0.3 m deep
(``rao_box.toml``: the tank, wave sweep, spacing and body only, so the RAO protocol is the default: ka =
0.024, pedal points 24 periods fitted over the last 12, a relaxation zone half a tank from the body, paddle
points a piston tank fitted until the paddle's re-reflection is back), at dx = 20 mm (hull 15 x 4 spacings).
Pedal points at λ/L = 2, 3, 4, 5, 6; paddle points at λ/L = 3 and 4 (the paddle tank is 4-5 wavelengths long).
Reference: ``fsiwave.theory.bem2d`` at each point's ω, with the deep-profile incident wave for the pedal
points and the Airy wave for the paddle ones (``fsiwave.rao.reference_errors``).

``--variant`` adds a sweep at a setting that is not the default: ``calibrated`` (``sweep.calibrate = true``:
the pedal tank's body-free run repeated at the amplitude that meets the target; pedal points only) or ``ka012``
(``sweep.steepness = 0.00375``, half the default ka: the linear limit, since the heave deficit grows with the
motion). Writes the figure ``rao_box_sweep.png`` (the default sweep at the first spacing, RAO against λ/L with
the dense reference curve).
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box.toml"
PADDLE_WAVELENGTHS = (0.9, 1.2)
VARIANTS = {"calibrated": ["sweep.calibrate=true"], "ka012": ["sweep.steepness=0.00375"]}
WINDOWS = ((6, 12), (12, 18), (18, 24), (12, 24))
"""Periods from the start over which each pedal point's RAOs are also fitted (``windows_heave_pitch``): a lightly
damped pitch resonance still building up shows as RAOs that move from window to window."""
SMOKE = ["sph.dx=0.05", "sph.settle=false", "sweep.run_periods=1", "sweep.fit_periods=1", "sweep.wavelengths=[0.9]"]
"""Smoke: one pedal point at λ = 0.9 m, 50 mm, one period, the fluid unsettled."""


def folder(method: str, dx: float, wavelengths, tag: str = "") -> str:
    """The raw sweep folder of one setting (the points of a folder are resumed by a rerun, so its name holds
    everything that sets them)."""
    return f"rao_box_{method}_dx{1e3 * dx:g}_L{'-'.join(f'{w:g}' for w in wavelengths)}{tag}"


def sweep(args, dx: float, variant: str | None = None) -> tuple[list, list]:
    """Rows (one per point, stamped) of the sweep at spacing ``dx`` (m), with the overrides of ``variant``;
    and the (study, base) of each wavemaker, for the figure."""
    from fsiwave.rao import load_study, point_summary, run_points, window_raos
    from fsiwave.sweep import sweep_points

    extra = VARIANTS[variant] if variant else []
    runs = [("pedal", [])] if args.smoke or variant == "calibrated" else \
        [("pedal", []), ("paddle", [f"sweep.wavelengths={list(PADDLE_WAVELENGTHS)}"])]
    rows, parts = [], []
    for method, wavelengths in runs:
        base = load_study(SCENE, overrides=[f"sph.dx={dx}", *extra, *wavelengths, *(SMOKE if args.smoke else [])])
        tag = (f"_{variant}" if variant else "") + ("_smoke" if args.smoke else "")
        out = args.out / "raw" / folder(method, dx, base.sweep.wavelengths, tag)
        study = run_points(base, out, method=method)
        parts.append((study, base))
        for point, row in zip(sweep_points(base, method), study.rows):
            windows = window_raos(out / "records" / f"{point.key}.npz", WINDOWS) if method == "pedal" else None
            rows.append(runner.stamp({"dx": dx, "variant": variant or "default",
                                      **point_summary(row, study.reference, study.body_length),
                                      "windows_heave_pitch": windows}, base))
    return rows, parts


def figure(parts, dx: float, path: Path, dense: bool) -> None:
    """RAO against λ/L of the sweep ``parts`` ((study, base) per wavemaker) with bem2d at the points' ω, or
    (``dense``) on a dense frequency grid; the commit in the title."""
    from fsiwave.analysis.rao import CSV_COLUMNS, RAOPoint
    from fsiwave.analysis.rao_plots import plot_rao
    from fsiwave.io.provenance import git_commit
    from fsiwave.rao import reference_inputs, reference_points

    points = []
    for study, base in parts:
        points += [RAOPoint(**{c: r[c] for c in CSV_COLUMNS}) for r in study.rows]
        if dense:
            method = study.rows[0]["method"]
            omegas = [r["omega"] for r in study.rows]
            inputs, _ = reference_inputs(base, method)
            grid = np.geomspace(min(omegas) * 0.85, max(omegas) * 1.15, 30)
            incident, name = ("deep", "bem2d-pedal") if method == "pedal" else ("airy", "bem2d")
            points += reference_points(inputs, grid, base.tank.depth, incident, name)
        else:
            points += study.reference
    body_length = parts[0][0].body_length
    plot_rao(points, body_length, path=path, reference_methods=("bem2d", "bem2d-pedal"),
             title=f"2D box barge at the defaults, dx = {1e3 * dx:g} mm (commit {git_commit()[:12]})")


def run(args) -> Iterator[dict]:
    """One row per point, wavemaker, spacing and variant (``--variant``); the figure of the first spacing's
    default sweep (smoke: one pedal point, its figure against bem2d at that point only)."""
    spacings = (0.05,) if args.smoke else args.dx or (0.02,)
    for i, dx in enumerate(spacings):
        for variant in (None, *([] if args.smoke else getattr(args, "variant", None) or [])):
            rows, parts = sweep(args, dx, variant)
            yield from rows
            if i == 0 and variant is None:
                figure(parts, dx, args.out / f"rao_box_sweep{'_smoke' if args.smoke else ''}.png", not args.smoke)
