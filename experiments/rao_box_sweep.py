"""2D box barge heave/pitch RAO sweep in pedal and paddle tanks against the 2D linear potential-flow reference.

Box 0.3 m long (x), 0.16 m high, draft 0.08 m, G 0.05 m above the keel, heave and pitch free, water
0.3 m deep, dx = 0.02 m (hull 15 x 4 spacings), steepness H/λ = 0.015 (ka = 0.047), scene
``experiments/rao_box.toml``. Pedal points: λ/L = 2, 3, 4, 5, 6 (``fsiwave rao`` into
``results/rao_box``); paddle points (piston, damping beach) at λ = 0.9 and 1.2 m (``results/rao_box_paddle``;
fewer, the tank being 4-5 wavelengths long). Sweeps already computed are only collected (each point is
stored as it finishes). Reference: ``fsiwave.theory.bem2d.section_rao`` at each point's ω — deep-water
incident wave (the pedal design) for pedal points, the finite-depth Airy wave for paddle points, both
in open water (radiation boundaries), the body's own waves in finite depth.

Writes ``results/rao_box.csv`` (SPH rows then the reference rows, the sweep CSV columns),
``results/rao_box.png`` (RAO against λ/L) and ``results/rao_box_table.md`` (accuracy and cost per point:
particle-steps and wall time of both runs, errors of |heave|/a and |pitch|/(ka) against the reference,
phase differences, incident amplitude against target, the pedal tank's returned fraction).
Run: ``cd experiments && python rao_box_sweep.py [--run] [--variant NAME]`` (NAME: h2, h2_dx01, h2_alpha002,
h2_freeslip, h2_freeslip_alpha002, h2_freeslip_alpha002_L4, h2_freeslip_alpha002_L4_ka024,
h2_freeslip_alpha002_L4_ka024_fixedbed, h2_freeslip_alpha002_L4_ka012_fixedbed_long,
h2_freeslip_alpha002_L4_ka024_fixedbed_long, h2_freeslip_alpha002_L4_ka024_fixedbed_calibrated,
h2_freeslip_alpha002_L4_ka024_fixedbed_rerun, h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep,
h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_calibrated, h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_dx03,
h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_dx01, h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep,
h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep_calibrated, h2_freeslip_alpha002_L4_ka012_fixedbed_sweep24)
(``--run`` computes
missing points, with 2 local workers or ``RAO_WORKERS``; without it only the stored points are collected; a variant runs
the same sweep with h = 2 dx at dx = 0.02 m (λ/L = 3, 4, 5), at 0.01 m (λ/L = 3, pedal only) or with
α = 0.002 (``h2_alpha002``, pedal only), with a free-slip hull in the no-slip tank (``h2_freeslip``, pedal
only; ``h2_freeslip_alpha002`` with α = 0.002 too; ``..._L4`` in a pedal tank of at least 4 m instead of
2 m; ``..._L4_ka024`` at half the steepness, ka = 0.024; ``..._fixedbed`` that on the fixed bed lattice, the
default since ``wave.bed_lattice`` exists: every other variant ran on the material lattice; ``..._long``: the
pitch resonance at ka = 0.012 and 0.024 over 12 periods; ``..._calibrated``: the fixed-bed sweep with
``sweep.calibrate``, the body-free run repeated at the amplitude that meets the target; ``..._rerun``: the fixed-bed sweep
again, uncalibrated, with the calibrated sweep's code; ``..._longsweep[_calibrated]``: all eight fixed-bed
points over 12 periods fitted over the last 6, uncalibrated and calibrated, with the paddle tank at the same
eight wavelengths; ``..._dx03``, ``..._dx01``: that sweep at λ/L = 3 and 4 at dx = 0.03 and 0.01 m, pedal and
paddle, for ``rao_speed_error.py``; ``..._ka012_fixedbed_longsweep[_calibrated]``: the 12-period sweep, both
wavemakers (the calibrated one pedal only), at ka = 0.012; ``..._ka012_fixedbed_sweep24``: its pedal points over
24 periods fitted over the last 12, beside its paddle points) and writes
``rao_box_<variant>.csv/.png/_table.md``).
"""

from __future__ import annotations

import json
import math
import os
import sys
import warnings
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
HULL = HERE / "hulls_rao" / "box_030.stl"
SWEEPS = {"pedal": (RESULTS / "rao_box", ["wave.bed_lattice=material"]),
          "paddle": (RESULTS / "rao_box_paddle", ["sweep.wavelengths=[0.9, 1.2]"])}
# Variants (--variant NAME): other scheme settings, their points in results/rao_box[_paddle]_NAME
VARIANTS = {"h2": ["sph.h_factor=2.0", "sweep.wavelengths=[0.9, 1.2, 1.5]"],
            "h2_dx01": ["sph.h_factor=2.0", "sph.dx=0.01", "sweep.wavelengths=[0.9]"],
            "h2_alpha002": ["sph.h_factor=2.0", "sph.alpha=0.002", "sweep.wavelengths=[0.9, 1.2, 1.5]"],
            "h2_freeslip": ["sph.h_factor=2.0", 'body.slip="free-slip"', "sweep.wavelengths=[0.9, 1.2, 1.5]"],
            "h2_freeslip_alpha002": ["sph.h_factor=2.0", "sph.alpha=0.002", 'body.slip="free-slip"',
                                     "sweep.wavelengths=[0.9, 1.2, 1.5]"],
            "h2_freeslip_alpha002_L4": ["sph.h_factor=2.0", "sph.alpha=0.002", 'body.slip="free-slip"',
                                        "tank.length=4.0", "sweep.wavelengths=[0.9, 1.2, 1.5]"],
            # the first three points were run first; the others were appended (a point is keyed by its place)
            "h2_freeslip_alpha002_L4_ka024": ["sph.h_factor=2.0", "sph.alpha=0.002", 'body.slip="free-slip"',
                                              "tank.length=4.0", "sweep.steepness=0.0075",
                                              "sweep.wavelengths=[0.9, 1.2, 1.5, 0.75, 1.05, 1.35, 1.65, 1.8]"]}
# All of the above ran on the material bed lattice, the default before wave.bed_lattice existed.
VARIANTS = {name: ["wave.bed_lattice=material"] + extra for name, extra in VARIANTS.items()}
VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"] = ["wave.bed_lattice=fixed"] + VARIANTS[
    "h2_freeslip_alpha002_L4_ka024"][1:]
# The pitch resonance at a quarter of the first steepness (ka = 0.012) and, to separate the window's
# effect, ka = 0.024 at its peak; both over 12 periods, fitted over the last 6 (a lightly damped
# resonance needs longer to settle).
LONG_WINDOW = ["sweep.run_periods=12", "sweep.fit_periods=6"]
VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_long"] = VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][:-2] + [
    "sweep.steepness=0.00375"] + LONG_WINDOW + ["sweep.wavelengths=[1.05, 1.2, 1.35]"]
VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_long"] = VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][:-1] + \
    LONG_WINDOW + ["sweep.wavelengths=[1.2]"]
# The same sweep with the wavemaker calibrated on its body-free wave (sweep.calibrate).
VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_calibrated"] = VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][:-1] + [
    "sweep.calibrate=true", VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][-1]]
# The fixed-bed sweep again, uncalibrated, with the code of the calibrated one (the points' run-to-run scatter).
VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_rerun"] = list(VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"])
# The whole fixed-bed sweep over 12 periods fitted over the last 6, uncalibrated and calibrated: the pair's
# differences are the scatter of a point with the longer window (the 4-period fits scatter by about ±5 points).
VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep"] = VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][:-1] + \
    LONG_WINDOW + VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][-1:]
VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_calibrated"] = \
    VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep"][:-1] + ["sweep.calibrate=true"] + \
    VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed"][-1:]
# The whole sweep at a quarter of the first steepness (ka = 0.012), 12 periods fitted over 6: the heave
# deficit at ka = 0.024 grows with the motion (docs/archive/rao_measurements.md), so the smallest steepness is its linear limit.
VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"] = [
    "sweep.steepness=0.00375" if o.startswith("sweep.steepness") else o
    for o in VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep"]]
VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep_calibrated"] = \
    VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"][:-1] + ["sweep.calibrate=true"] + \
    VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"][-1:]
# The ka = 0.012 sweep over 24 periods fitted over the last 12 (the resonances first): round the pitch
# resonance the response is still changing in a 12-period run's last 6 periods (docs/archive/rao_measurements.md).
VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_sweep24"] = [
    o for o in VARIANTS["h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"][:-1] if o not in LONG_WINDOW] + [
    "sweep.run_periods=24", "sweep.fit_periods=12", "sweep.wavelengths=[1.05, 1.2, 1.35, 0.75, 0.9, 1.5, 1.65, 1.8]"]
# Speed against error at the best setting: the 12-period sweep at λ/L = 3 and 4 at coarser and finer particles,
# pedal and paddle (at dx = 0.02 m the 12-period sweep itself; a paddle point's run length and tank are set by
# the re-reflection, not by run.periods or the bed lattice).
for _dx in ("0.03", "0.01"):
    VARIANTS[f"h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_dx{_dx[2:]}"] = \
        VARIANTS["h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep"][:-1] + [f"sph.dx={_dx}", "sweep.wavelengths=[0.9, 1.2]"]
WITH_PADDLE = {"h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_dx03", "h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_dx01",
               "h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep", "h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"}
# The paddle points of a variant are at λ = 0.9 and 1.2 m, except for the 12-period sweeps: all eight of
# their wavelengths, so that their figures show both wavemakers across the resonances.
PADDLE_ALL_POINTS = {"h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep", "h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"}
# A variant whose paddle points are another's: the paddle's run is set by its re-reflection, not by run.periods,
# so the 24-period pedal sweep shares the 12-period sweep's paddle points.
PADDLE_FROM = {"h2_freeslip_alpha002_L4_ka012_fixedbed_sweep24": "h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep"}
VARIANT_TITLES = {"": "dx = 0.02 m, h = 1.3 dx", "h2": "dx = 0.02 m, h = 2 dx", "h2_dx01": "dx = 0.01 m, h = 2 dx",
                  "h2_alpha002": "dx = 0.02 m, h = 2 dx, α = 0.002",
                  "h2_freeslip": "dx = 0.02 m, h = 2 dx, free-slip hull",
                  "h2_freeslip_alpha002": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002",
                  "h2_freeslip_alpha002_L4": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, tank ≥ 4 m",
                  "h2_freeslip_alpha002_L4_ka024": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, tank ≥ 4 m, "
                                                   "ka = 0.024",
                  "h2_freeslip_alpha002_L4_ka024_fixedbed": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, "
                                                            "tank ≥ 4 m, ka = 0.024, fixed bed lattice",
                  "h2_freeslip_alpha002_L4_ka012_fixedbed_long": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, "
                                                                 "tank ≥ 4 m, ka = 0.012, fixed bed, 12 periods",
                  "h2_freeslip_alpha002_L4_ka024_fixedbed_long": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, "
                                                                 "tank ≥ 4 m, ka = 0.024, fixed bed, 12 periods",
                  "h2_freeslip_alpha002_L4_ka024_fixedbed_calibrated": "dx = 0.02 m, h = 2 dx, free-slip hull, "
                                                                       "α = 0.002, tank ≥ 4 m, ka = 0.024, fixed bed, "
                                                                       "calibrated wavemaker",
                  "h2_freeslip_alpha002_L4_ka024_fixedbed_rerun": "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, "
                                                                  "tank ≥ 4 m, ka = 0.024, fixed bed, rerun",
                  "h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep": "dx = 0.02 m, h = 2 dx, free-slip hull, "
                                                                      "α = 0.002, tank ≥ 4 m, ka = 0.024, fixed bed, "
                                                                      "12 periods",
                  "h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_calibrated":
                      "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, tank ≥ 4 m, ka = 0.024, fixed bed, "
                      "12 periods, calibrated wavemaker",
                  "h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep": "dx = 0.02 m, h = 2 dx, free-slip hull, "
                                                                      "α = 0.002, tank ≥ 4 m, ka = 0.012, fixed bed, "
                                                                      "12 periods",
                  "h2_freeslip_alpha002_L4_ka012_fixedbed_longsweep_calibrated":
                      "dx = 0.02 m, h = 2 dx, free-slip hull, α = 0.002, tank ≥ 4 m, ka = 0.012, fixed bed, "
                      "12 periods, calibrated wavemaker",
                  "h2_freeslip_alpha002_L4_ka012_fixedbed_sweep24": "dx = 0.02 m, h = 2 dx, free-slip hull, "
                                                                        "α = 0.002, tank ≥ 4 m, ka = 0.012, fixed bed, "
                                                                        "pedal 24 periods",
                  **{f"h2_freeslip_alpha002_L4_ka024_fixedbed_longsweep_dx{d}": f"dx = 0.{d} m, h = 2 dx, free-slip hull, "
                     "α = 0.002, tank ≥ 4 m, ka = 0.024, fixed bed, 12 periods" for d in ("03", "01")}}


def use_variant(name: str):
    """Point SWEEPS at the folders of variant ``name`` (its pedal points; paddle points where given)."""
    SWEEPS["pedal"] = (RESULTS / f"rao_box_{name}", VARIANTS[name])
    paddle = PADDLE_FROM.get(name, name)
    extra = VARIANTS[paddle]
    wavelengths = extra[-1] if paddle in PADDLE_ALL_POINTS else "sweep.wavelengths=[0.9, 1.2]"
    SWEEPS["paddle"] = (RESULTS / f"rao_box_paddle_{paddle}", extra[:-1] + [wavelengths])
BODY_LENGTH = 0.3


def ensure_hull():
    """Write the box STL (0.3 x 0.16 m profile, 0.12 m across) if it is missing."""
    if not HULL.exists():
        from fsiwave.bodies.hullforms import box_mesh

        HULL.parent.mkdir(parents=True, exist_ok=True)
        box_mesh(0.3, 0.12, 0.16).export(HULL)


def run_sweeps(methods=("pedal", "paddle")):
    from fsiwave.cli import main

    for method in methods:
        out, overrides = SWEEPS[method]
        args = ["rao", "--config", str(HERE / "rao_box.toml"), "--out", str(out), "--method", method,
                "--workers", os.environ.get("RAO_WORKERS", "2"), "--quiet"]
        for o in overrides:
            args += ["--set", o]
        code = main(args)
        if code != 0:
            raise SystemExit(code)


def stored_rows(out: Path) -> list:
    """Every point stored in the sweep folder ``out``, re-analysed from its records with the current analysis
    (the JSON rows were computed by the code of the day they ran); a point without records keeps its JSON row."""
    from fsiwave.rao import analyse_point

    rows = []
    for path in sorted((out / "points").glob("*.json")) if (out / "points").exists() else []:
        record = out / "records" / f"{path.stem}.npz"
        if record.exists():
            with np.load(record) as data:
                records = {k: data[k] for k in data.files if not k.startswith("fig_")}
                figures = {k[4:]: data[k].item() for k in data.files if k.startswith("fig_")}
            rows.append(analyse_point(records, figures))
        else:
            rows.append(json.loads(path.read_text())["result"])
    return rows


def collect():
    """Every stored point of the variant's sweeps (:func:`stored_rows`)."""
    return [row for out, _ in SWEEPS.values() for row in stored_rows(out)]


def wrap(deg):
    return (deg + 180.0) % 360.0 - 180.0


def compare_with_reference(rows):
    """The bem2d reference of the box (30 dense frequencies per method, as RAOPoints) and one table row per
    SPH point: errors of |heave|/a and |pitch|/(ka) against the reference at the point's ω (pedal points
    against the deep-water incident wave, paddle points against the Airy wave), phase differences, the
    incident wave, and the cost of both runs of the point (particle-steps, wall seconds)."""
    from fsiwave.constants import WATER_DENSITY
    from fsiwave.rao import reference_points

    mass = WATER_DENSITY * 0.3 * 0.08
    inputs = {"polygon": np.array([[0.15, -0.08], [0.15, 0.08], [-0.15, 0.08], [-0.15, -0.08]]), "mass": mass,
              "cog": np.array([0.0, -0.03]),
              "inertia_pitch": mass * (0.3 ** 2 + 0.16 ** 2) / 12 + mass * 0.03 ** 2, "dofs": ("heave", "pitch")}
    reference, table = [], []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for method, incident, name in (("pedal", "deep", "bem2d-pedal"), ("paddle", "airy", "bem2d")):
            omegas = sorted(r["omega"] for r in rows if r["method"] == method)
            if not omegas:
                continue
            dense = np.geomspace(min(omegas) * 0.85, max(omegas) * 1.15, 30)
            reference += reference_points(inputs, dense, 0.3, incident, name)
            at = reference_points(inputs, omegas, 0.3, incident, name)
            for r in sorted((r for r in rows if r["method"] == method), key=lambda r: r["omega"]):
                ref = min(at, key=lambda p: abs(p.omega - r["omega"]))
                particle_steps = r["particles"] * r["steps"] + r["particles_free"] * r["steps_free"]
                table.append({
                    "method": method, "lambda_over_L": r["wavelength"] / BODY_LENGTH, "period_s": r["period"],
                    "heave": r["heave_amplitude"], "heave_ref": ref.heave_amplitude,
                    "heave_err_pct": 100 * (r["heave_amplitude"] / ref.heave_amplitude - 1),
                    "heave_dphase_deg": wrap(r["heave_phase"] - ref.heave_phase),
                    "pitch": r["pitch_amplitude"], "pitch_ref": ref.pitch_amplitude,
                    "pitch_err_pct": 100 * (r["pitch_amplitude"] / ref.pitch_amplitude - 1),
                    "pitch_dphase_deg": wrap(r["pitch_phase"] - ref.pitch_phase),
                    "incident_mm": 1e3 * r["incident_amplitude"], "incident_err_pct": 100 * r["incident_error"],
                    "returned_pct": 100 * r["returned_fraction"], "fit_residual": r["fit_residual"],
                    "steady": r["steady"], "particles": r["particles"],
                    "particle_steps": particle_steps, "wall_s": r["wall_seconds"] + r["wall_seconds_free"],
                })
    table.sort(key=lambda t: (t["method"] != "pedal", t["lambda_over_L"]))
    return reference, table


def main():
    os.chdir(HERE)
    ensure_hull()
    variant = sys.argv[sys.argv.index("--variant") + 1] if "--variant" in sys.argv else ""
    if variant:
        use_variant(variant)
    tag = f"_{variant}" if variant else ""
    if "--run" in sys.argv:
        pedal_only = variant.startswith(("h2_dx01", "h2_alpha002", "h2_freeslip")) and variant not in WITH_PADDLE
        run_sweeps(("pedal",) if pedal_only else ("pedal", "paddle"))
    rows = collect()
    if not rows:
        raise SystemExit("no RAO points stored yet: run with --run")
    from fsiwave.analysis.rao import CSV_COLUMNS, RAOPoint, write_rao_csv
    from fsiwave.analysis.rao_plots import plot_rao

    reference, table = compare_with_reference(rows)
    rows.sort(key=lambda r: (r["method"] != "pedal", r["wavelength"]))
    points = [RAOPoint(**{c: r[c] for c in CSV_COLUMNS}) for r in rows] + reference
    write_rao_csv(RESULTS / f"rao_box{tag}.csv", points)
    plot_rao(points, BODY_LENGTH, path=RESULTS / f"rao_box{tag}.png", reference_methods=("bem2d", "bem2d-pedal"),
             title=f"2D box barge, water 0.3 m deep, {VARIANT_TITLES[variant]}"
                   + ("" if "ka =" in VARIANT_TITLES[variant] else ", ka = 0.047"))
    header = ["method", "λ/L", "T (s)", "heave", "ref", "err %", "Δφ (°)", "pitch", "ref", "err %", "Δφ (°)",
              "a_inc (mm)", "a_inc vs target %", "returned %", "fit resid.", "steady", "particles",
              "particle-steps", "wall (s)"]
    keys = ["method", "lambda_over_L", "period_s", "heave", "heave_ref", "heave_err_pct", "heave_dphase_deg",
            "pitch", "pitch_ref", "pitch_err_pct", "pitch_dphase_deg", "incident_mm", "incident_err_pct",
            "returned_pct", "fit_residual", "steady", "particles", "particle_steps", "wall_s"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for t in table:
        cells = []
        for k in keys:
            v = t[k]
            if isinstance(v, bool) or isinstance(v, str):
                cells.append(str(v))
            elif k in ("particles",):
                cells.append(f"{v:d}")
            elif k == "particle_steps":
                cells.append(f"{v:.3g}")
            elif k == "wall_s":
                cells.append(f"{v:.0f}")
            elif isinstance(v, float) and math.isnan(v):
                cells.append("–")
            else:
                cells.append(f"{v:.3g}" if abs(v) < 100 else f"{v:.0f}")
        lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    (RESULTS / f"rao_box{tag}_table.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
