"""Is the box's missing RAO peak flow separation at its sharp bilges? The box of ``rao_box_sweep.py`` with
rounded bilges.

The same section (0.3 m long, 0.16 m high, draft 0.08 m, G 0.05 m above the keel, heave and pitch free,
water 0.3 m deep, dx = 0.02 m, h = 2 dx, ka = 0.047, free-slip hull in the no-slip pedal tank) with its two
bilge corners rounded to a radius of ``--radius`` (default 0.04 m, half the draft), pedal points at
λ/L = 3, 4, 5 (``fsiwave rao``; mass solved from the draft, inertia from the mesh), against the 2D linear
reference of the same rounded section. Potential flow has no separation, so if the sharp box's shortfall
(docs/archive/rao_measurements.md) were separation at its corners, the rounded hull would come closer to its reference.

Writes ``results/rao_rounded_box_r<radius mm>/`` (the sweep) and ``results/rao_rounded_box_r<mm>_table.md``.
Run: ``cd experiments && python rao_rounded_box.py [--radius 0.04] [--best | --long | --resonance [--periods N] [--wavelengths A,B]] [--calibrated] [--dx DX] [--method pedal|paddle|both] [--gap G] [--workers N]``
(``--dx``: particle spacing DX m instead of 0.02; names get ``_dx<mm>``)
(``--calibrated``: ``sweep.calibrate``, the wavemaker scaled on its body-free wave; names end ``_calibrated``)
(``--method``: which wavemakers, default pedal; the paddle points go into the same folder, so a pedal sweep
rerun with ``both`` adds the paddle tank's points beside its stored pedal ones; a ``paddle`` run's table is
``..._paddle_table.md``)
(``--workers N``: sweep points run at a time, default 2)
(``--gap G``: ``sweep.relaxation_gap``, G wavelengths of free water between the hull's ends and the pedal
tank's relaxation zone instead of 0.5; names get ``_gap<G>``).
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
BEST = ["--set", "sph.alpha=0.002", "--set", "tank.length=4.0", "--set", "sweep.steepness=0.0075",
        "--set", "sweep.wavelengths=[0.9, 1.05, 1.2]"]
"""``--best``: the sharp box's best setting (docs/archive/rao_measurements.md: α 0.002, pedal tank of at least 4 m, ka 0.024, fixed
bed lattice) at λ/L = 3, 3.5, 4 (names end ``_best``)."""
LONG = ["--set", "sph.alpha=0.002", "--set", "tank.length=4.0", "--set", "sweep.steepness=0.00375",
        "--set", "sweep.run_periods=12", "--set", "sweep.fit_periods=6",
        "--set", "sweep.wavelengths=[0.9, 1.2, 1.5, 0.75, 1.05, 1.35, 1.65, 1.8, 0.975, 1.125]"]
"""``--long``: the sharp box's 12-period sweep at ka = 0.012 (fitted over the last 6 periods) at its eight
wavelengths, λ/L = 2.5 ... 6, and at λ/L = 3.25 and 3.75 either side of the rounded section's pitch
resonance (names end ``_long``)."""


def resonance(periods: int, wavelengths=(0.975, 1.05, 1.125, 1.2)) -> list:
    """``--resonance [--periods N] [--wavelengths A,B,...]``: the ``--long`` setting over N periods (default
    24) fitted over the last N/2 at λ/L = 3.25 ... 4 (or the given wavelengths, m), round the pitch resonance
    (names end ``_resonance``, ``_resonance<N>`` for N ≠ 24): the pitch response there is still changing in a
    12-period run's last 6 periods."""
    return LONG[:6] + ["--set", f"sweep.run_periods={periods}", "--set", f"sweep.fit_periods={periods / 2:g}",
                       "--set", f"sweep.wavelengths=[{', '.join(f'{w:g}' for w in wavelengths)}]"]


def rounded_hull(radius: float) -> Path:
    """The rounded-bilge box's STL (0.3 x 0.16 m profile with bilge radius ``radius`` m, 0.12 m across),
    written under ``hulls_rao/`` if it is missing."""
    from fsiwave.bodies.hullforms import prism_mesh, rounded_box_outline

    hull = HERE / "hulls_rao" / f"rounded_box_030_r{round(1e3 * radius)}.stl"
    if not hull.exists():
        hull.parent.mkdir(parents=True, exist_ok=True)
        prism_mesh(rounded_box_outline(0.3, 0.16, radius, arc_points=16), 0.12).export(hull)
    return hull


def error_table(out: Path) -> str:
    """Markdown table of each SPH point stored in the sweep folder ``out`` against its bem2d reference (the
    ``rao.csv`` rows at the nearest ω: pedal points against the deep-profile incident wave, paddle points
    against the Airy wave), with the point's incident wave against its target, the fraction of the radiated
    wave that came back round the pedal tank, the wave that reaches the body in the body run over the body-free
    one, and the cost of both of its runs; the points re-analysed from their records. Points of a method the
    folder's last sweep did not run (so ``rao.csv`` holds no reference for it) are left out."""
    import rao_box_sweep

    with open(out / "rao.csv") as fh:
        reference = list(csv.DictReader(fh))
    reference_of = {"pedal": "bem2d-pedal", "paddle": "bem2d"}
    points = rao_box_sweep.stored_rows(out)
    lines = ["| method | λ/L | heave | ref | err % | pitch | ref | err % | incident vs target % | returned % "
             "| body-run / body-free incident | heave / pitch err % per the body-run wave | particles | particle-steps "
             "| wall s |", "|" + "---|" * 15]
    referenced = {p["method"] for p in reference}
    for r in sorted(points, key=lambda r: (r["method"] != "pedal", r["wavelength"])):
        if reference_of[r["method"]] not in referenced:
            continue
        near = min((p for p in reference if p["method"] == reference_of[r["method"]]),
                   key=lambda p: abs(float(p["omega"]) - r["omega"]))
        cells, errors = [r["method"], f"{r['wavelength'] / 0.3:.3g}"], []
        returned, arriving = r["returned_fraction"], r["incident_body_run_ratio"]  # NaN for paddle points
        for dof in ("heave", "pitch"):
            a, b = r[f"{dof}_amplitude"], float(near[f"{dof}_amplitude"])
            cells += [f"{a:.3g}", f"{b:.3g}", f"{100 * (a / b - 1):+.1f}"]
            errors.append(f"{100 * (a / arriving / b - 1):+.1f}")
        cells += [f"{100 * r['incident_error']:+.1f}", "–" if math.isnan(returned) else f"{100 * returned:.1f}",
                  "–" if math.isnan(arriving) else f"{arriving:.3f}", "–" if math.isnan(arriving) else " / ".join(errors),
                  f"{r['particles']}", f"{r['particles'] * r['steps'] + r['particles_free'] * r['steps_free']:.3g}",
                  f"{r['wall_seconds'] + r['wall_seconds_free']:.0f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main():
    import os

    from fsiwave.cli import main as cli

    os.chdir(HERE)
    radius = float(sys.argv[sys.argv.index("--radius") + 1]) if "--radius" in sys.argv else 0.04
    setting = next((f"_{name}" for name in ("best", "long", "resonance") if f"--{name}" in sys.argv), "")
    periods = int(sys.argv[sys.argv.index("--periods") + 1]) if "--periods" in sys.argv else 24
    wavelengths = [float(w) for w in sys.argv[sys.argv.index("--wavelengths") + 1].split(",")] \
        if "--wavelengths" in sys.argv else [0.975, 1.05, 1.125, 1.2]
    dx = sys.argv[sys.argv.index("--dx") + 1] if "--dx" in sys.argv else None
    calibrated = "--calibrated" in sys.argv
    method = sys.argv[sys.argv.index("--method") + 1] if "--method" in sys.argv else "pedal"
    gap = sys.argv[sys.argv.index("--gap") + 1] if "--gap" in sys.argv else None
    suffix = setting + (str(periods) if setting == "_resonance" and periods != 24 else "")
    suffix += (f"_dx{1e3 * float(dx):g}" if dx else "") + (f"_gap{float(gap):g}" if gap else "")
    suffix += "_calibrated" if calibrated else ""
    tag = f"rao_rounded_box_r{round(1e3 * radius)}{suffix}"
    hull = rounded_hull(radius)
    out = RESULTS / tag
    workers = sys.argv[sys.argv.index("--workers") + 1] if "--workers" in sys.argv else "2"
    code = cli(["rao", "--config", "rao_box.toml", "--out", str(out), "--method", method, "--workers", workers,
                "--quiet", "--set", f'body.mesh="{hull.relative_to(HERE)}"', "--set", "sph.h_factor=2.0",
                "--set", 'body.slip="free-slip"']
               + {"_best": BEST, "_long": LONG, "_resonance": resonance(periods, wavelengths)}.get(
                   setting, ["--set", "sweep.wavelengths=[0.9, 1.2, 1.5]"])
               + (["--set", "sweep.calibrate=true"] if calibrated else [])
               + (["--set", f"sph.dx={dx}"] if dx else [])
               + (["--set", f"sweep.relaxation_gap={gap}"] if gap else []))
    if code != 0:
        raise SystemExit(code)
    text = error_table(out)
    (RESULTS / f"{tag}{'_paddle' if method == 'paddle' else ''}_table.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
