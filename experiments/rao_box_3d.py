"""RAO experiment (b): a 3D box barge in head seas in the pedal tank, six DOFs with surge softly moored,
against the linear potential-flow reference (Capytaine, ``pip install -e ".[bem]"``).

Box 0.3 m long (along the wave), 0.2 m wide, 0.2 m high, draft 0.1 m, G 0.05 m above the keel, inertia of
the solid box about G; all six DOFs free, surge on a spring of natural period 4 s (far below the wave
frequencies); water 0.3 m deep; dx = 25 mm (the box is 12 x 8 spacings in plan, 4 under water), h = 2 dx;
steepness H/λ = 0.015 (ka = 0.047), as in the 2D sweep.

Each point is :func:`fsiwave.rao.run_rao_point`, the 2D sweep's pedal point extruded across the
tank: three wavelengths along x (periodic), the deep-water pedal design at ω = √(gk), warm start inside
the pedal wave, relaxation zone half a tank from the body; 0.5 m across (periodic: the box and 0.15 m of
water on each side, the faces on lattice cell faces), 6 periods, fitted over the last 3. The incident
wave comes from a body-free run of the same tank 14 spacings wide (the narrowest periodic width of this
kernel support; the wave does not vary across).

Reference: :func:`fsiwave.theory.bem3d.hull_rao` for the same mesh, mass, G, inertia (taken from the SPH
body) and surge spring, surge, heave and pitch free (sway, roll and yaw stay zero by symmetry in head
seas), at the runs' ω, in open water 0.3 m deep. Two differences from the tank, measured and reported
rather than corrected: (1) the periodic width makes the tank a row of boxes 0.5 m apart (``--width``
changes it); ``--rows 1 3 5 7`` solves finite rows of boxes that far apart, all moving together, to show
how much the images move the reference (an infinite row, the tank's own, would need a periodic Green
function); (2) the pedal wave at ω = √(gk) has the deep-water profile e^{ky} and wavenumber ω²/g, the
reference's Airy wave of the same ω the finite-depth one; its size is measured on the box's 2D section
with the 2D reference, which has both incident waves (``fsiwave.theory.bem2d.section_rao``,
``incident="deep"`` vs ``"airy"``): the column ``deep_over_airy_2d``.

Writes results/rao_box_3d/<setting>_L<λ/L>.json (one per point, atomically: a rerun skips the finished
ones), the points' tank records under results/rao_box_3d/records_<setting>/ and the table
results/rao_box_3d_<setting>.csv, <setting> = dx<DX>_W<W>_T<periods>[_alpha<α>][_<slip>]. The table gives
each point's heave and pitch RAO against the reference, and how far they move when fitted over other
windows (the last 2 periods, either half of the fit window): a slow free oscillation shows there.
Run: ``python experiments/rao_box_3d.py [λ/L ...] [--dx DX] [--width W] [--periods N] [--alpha A]
[--slip tank|no-slip|free-slip] [--threads N] [--reference-only]`` (default λ/L = 2.5 3 4, α = 0.01, the
tank's no-slip hull; 0.4 to 0.9 h of one core per point). ``--reference-only`` rewrites the table from the
finished points.
"""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from fsiwave.bodies.hullforms import box_mesh
from fsiwave.constants import WATER_DENSITY
from fsiwave.rao import RELAXED_MIN_WAVELENGTHS, hull_length, point_config, run_rao_point
from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.body import scene_body
from fsiwave.sweep import SweepPoint
from paddle_common import RESULTS, write_rows

LENGTH, BREADTH, HEIGHT, DRAFT, COG_ABOVE_KEEL = 0.3, 0.2, 0.2, 0.1, 0.05
DEPTH = 0.3
SURGE_PERIOD = 4.0
MESH = RESULTS.parent / "hulls_rao" / "box_3d_030.stl"

SCENE = """
[tank]
kind = "pedal"
dim = 3
depth = {depth}
length = 2.0
width = {width}
sides = "periodic"
[wave]
ramp_periods = {ramp}  # pedal points start inside their steady wave; the window only has to follow it
[sph]
dx = {dx}
h_factor = 2.0
alpha = {alpha}
threads = {threads}
[run]
periods = {periods}
[output]
fit_periods = {fit_periods}
[body]
mesh = "{mesh}"
draft = {draft}
cog = [0.0, {cog}, 0.0]
slip = "{slip}"
dofs = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
spring = {{surge = {spring}}}
[sweep]
steepness = 0.015
"""


def scene_text(dx, width, periods, threads, alpha=0.01, slip="tank"):
    """The sweep scene of the experiment (the wavelength is set per point)."""
    if not MESH.exists():
        MESH.parent.mkdir(parents=True, exist_ok=True)
        box_mesh(LENGTH, BREADTH, HEIGHT).export(MESH)
    mass = WATER_DENSITY * LENGTH * BREADTH * DRAFT
    spring = mass * (2 * math.pi / SURGE_PERIOD) ** 2
    return SCENE.format(ramp=min(1.5, periods / 2), depth=DEPTH, width=width, dx=dx, threads=threads, periods=periods,
                        fit_periods=periods / 2, mesh=MESH.as_posix(), draft=DRAFT, cog=COG_ABOVE_KEEL,
                        spring=round(spring, 6), alpha=alpha, slip=slip)


def reference_body(text):
    """The reference's hull and its loads, from the SPH body of the experiment's scene: the box mesh at its
    draft (keel at y = -DRAFT, centred on x = z = 0), mass (kg), inertia tensor about G (kg m²) and the
    springs {dof: stiffness}."""
    config = load_config(text=text).with_values({"wave.wavelength": 1.0, "body.x": 1.0})
    body = scene_body(build_scene(config))
    mesh = box_mesh(LENGTH, BREADTH, HEIGHT).apply_translation((0.0, -DRAFT, 0.0))
    return mesh, float(body.mass), np.asarray(body.inertia_tank, dtype=float), dict(config.body.spring_stiffness)


def reference(text, omegas):
    """Capytaine's surge/heave/pitch RAOs of the SPH body (mass, G, inertia from its scene) at ``omegas``
    (rad/s) and the 2D section's deep-over-Airy incident-wave ratio of heave and pitch RAO."""
    from fsiwave.theory.bem2d import rectangle, section_rao
    from fsiwave.theory.bem3d import hull_rao

    mesh, mass, inertia, spring = reference_body(text)
    y_g = -DRAFT + COG_ABOVE_KEEL
    res = hull_rao(mesh, omegas, DEPTH, mass, (0.0, y_g, 0.0), inertia, dofs=("surge", "heave", "pitch"),
                   springs=spring, panel_size=0.025)
    section = rectangle(LENGTH, DRAFT, freeboard=HEIGHT - DRAFT)
    mass_2d, inertia_2d = mass / BREADTH, float(inertia[2, 2]) / BREADTH
    ratios = {}
    for incident in ("deep", "airy"):
        r2 = section_rao(section, omegas, DEPTH, mass_2d, (0.0, y_g), inertia_2d, dofs=("surge", "heave", "pitch"),
                         springs={"surge": spring["surge"] / BREADTH}, incident=incident)
        ratios[incident] = (np.asarray(r2.heave_rao), np.asarray(r2.pitch_rao_per_ka))
    return res, ratios


def variant(args):
    """Name of a run setting: resolution, width, run length, and α and hull slip where not the defaults."""
    name = f"dx{args.dx:g}_W{args.width:g}_T{args.periods:g}"
    return name + (f"_alpha{args.alpha:g}" if args.alpha != 0.01 else "") + (f"_{args.slip}" if args.slip != "tank" else "")


def row_reference(text, omegas, counts, width, panel=0.05):
    """The reference for rows of ``counts`` boxes (odd numbers) ``width`` m apart across the waves, all
    moving together (the periodic tank's images, cut off): Capytaine's surge/heave/pitch RAOs of the row as
    one body (the boxes lie on the pitch axis, so the row's pitch inertia is the boxes' sum) at ``omegas``
    (rad/s), panels ``panel`` m; writes results/rao_box_3d_rows_W<width>.csv. A row of one box is the open-water
    reference at the same panels."""
    import trimesh

    from fsiwave.theory.bem3d import hull_rao

    one, mass, inertia, springs = reference_body(text)
    spring = springs["surge"]
    rows = []
    for n in counts:
        side = (n - 1) // 2
        mesh = trimesh.util.concatenate([one.copy().apply_translation((0.0, 0.0, width * j))
                                         for j in range(-side, side + 1)])
        start = time.perf_counter()
        res = hull_rao(mesh, omegas, DEPTH, n * mass, (0.0, -DRAFT + COG_ABOVE_KEEL, 0.0), n * inertia,
                       dofs=("surge", "heave", "pitch"), springs={"surge": n * spring}, panel_size=panel)
        wall = time.perf_counter() - start
        for i, omega in enumerate(omegas):
            rows.append({"boxes": n, "omega": float(omega), "heave": float(res.heave_rao[i]),
                         "pitch_per_ka": float(res.pitch_rao_per_ka[i]), "surge": float(abs(res.rao[i, 0])),
                         "panels": res.panels, "wall_seconds": wall})
        print(f"row of {n}: heave {np.round(res.heave_rao, 3)}, pitch {np.round(res.pitch_rao_per_ka, 3)} "
              f"({res.panels} panels, {wall:.0f} s)", flush=True)
    write_rows(RESULTS / f"rao_box_3d_rows_W{width:g}.csv", rows)
    return rows


def records_dir(args):
    """Folder of the points' tank records (one per setting)."""
    return RESULTS / "rao_box_3d" / f"records_{variant(args)}"


def window_spread(path, fit_periods):
    """How far the fitted |heave| and |pitch| of a point's records (``path``, .npz) move when the fit
    window is the last 2 periods, or either half of the last ``fit_periods``, instead of all of them:
    {dof: (lowest, highest) / the full window's - 1}. A slow free oscillation (pitch near its lightly
    damped resonance, started by the body's release into the moving wave) shows here."""
    from fsiwave.analysis.harmonics import fit_harmonic

    records = np.load(path)
    t, motion = records["motion_time"], records["motion"]
    omega, t_end = float(records["fig_omega"]), float(records["fig_window_end"])
    period = 2 * math.pi / omega
    windows = [(fit_periods, 0.0), (2.0, 0.0), (fit_periods, fit_periods / 2), (fit_periods / 2, 0.0)]
    spread = {}
    for name, j in (("heave", 1), ("pitch", 4)):
        amps = [abs(fit_harmonic(t, motion[:, j], omega, t_start=t_end - a * period, t_end=t_end - b * period,
                                 drift=True).complex_amplitude) for a, b in windows]
        spread[name] = (min(amps[1:]) / amps[0] - 1, max(amps[1:]) / amps[0] - 1)
    return spread


def run_point(ratio, args, text):
    """One sweep point at λ/L = ``ratio``, cached as results/rao_box_3d/<setting>_L<ratio>.json."""
    out = RESULTS / "rao_box_3d"
    out.mkdir(parents=True, exist_ok=True)
    point = SweepPoint("pedal", 0, wavelength=round(ratio * LENGTH, 9))
    path = out / f"{variant(args)}_L{ratio:g}.json"
    if path.exists():
        return json.loads(path.read_text())
    start = time.perf_counter()
    row = run_rao_point(point, load_config(text=text, sweep_base=True), relaxation=True, records_dir=records_dir(args),
                        free_width=14 * args.dx)
    row.update({"wavelength_over_length": ratio, "dx": args.dx, "width": args.width, "alpha": args.alpha,
                "slip": args.slip,
                "total_wall_seconds": time.perf_counter() - start, "threads": args.threads})
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(row, indent=1, default=float))
    tmp.replace(path)
    print(f"λ/L {ratio:g}: heave {row['heave_amplitude']:.3f}, pitch {row['pitch_amplitude']:.3f}, incident "
          f"{100 * row['incident_error']:+.1f} % vs target, {row['particles']} particles, {row['steps']} steps, "
          f"{row['wall_seconds']:.0f} s + {row['wall_seconds_free']:.0f} s body-free", flush=True)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ratios", nargs="*", type=float, default=[2.5, 3.0, 4.0], help="λ/L of the points")
    parser.add_argument("--dx", type=float, default=0.025)
    parser.add_argument("--width", type=float, default=0.5, help="periodic tank width (m)")
    parser.add_argument("--periods", type=float, default=6.0, help="run length in wave periods (fit: last half)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--alpha", type=float, default=0.01, help="artificial viscosity (sph.alpha)")
    parser.add_argument("--slip", default="tank", help="hull wall condition (body.slip)")
    parser.add_argument("--reference-only", action="store_true", help="only the table of the finished points")
    parser.add_argument("--rows", type=int, nargs="*", default=[],
                        help="also the reference of rows of these (odd) numbers of boxes --width apart")
    args = parser.parse_args()
    text = scene_text(args.dx, args.width, args.periods, args.threads, args.alpha, args.slip)
    base = load_config(text=text)
    for ratio in args.ratios:  # every point's scene is checked before any runs
        point_config(base, SweepPoint("pedal", 0, wavelength=ratio * LENGTH), RELAXED_MIN_WAVELENGTHS, hull_length(base))
    rows = []
    for ratio in args.ratios:
        path = RESULTS / "rao_box_3d" / f"{variant(args)}_L{ratio:g}.json"
        if args.reference_only:
            if path.exists():
                rows.append(json.loads(path.read_text()))
            continue
        rows.append(run_point(ratio, args, text))
    if not rows:
        return
    omegas = np.array([r["omega"] for r in rows])
    res, ratios = reference(text, omegas)
    table = []
    for i, r in enumerate(rows):
        ref_heave, ref_pitch = float(res.heave_rao[i]), float(res.pitch_rao_per_ka[i])
        ref_surge = float(abs(res.rao[i, 0]))
        deep_airy = [float(ratios["deep"][j][i] / ratios["airy"][j][i]) for j in (0, 1)]
        point_key = SweepPoint("pedal", 0, wavelength=round(r["wavelength_over_length"] * LENGTH, 9)).key
        spread = window_spread(records_dir(args) / f"{point_key}.npz", args.periods / 2)
        table.append({
            "wavelength_over_length": r["wavelength_over_length"], "omega": r["omega"], "dx": r["dx"],
            "width": r["width"], "incident_mm": 1e3 * r["incident_amplitude"],
            "incident_error_pct": 100 * r["incident_error"],
            "heave": r["heave_amplitude"], "heave_ref": ref_heave, "heave_error_pct": 100 * (r["heave_amplitude"] / ref_heave - 1),
            "heave_phase": r["heave_phase"], "heave_phase_ref": math.degrees(np.angle(res.rao[i, 1])),
            "pitch": r["pitch_amplitude"], "pitch_ref": ref_pitch, "pitch_error_pct": 100 * (r["pitch_amplitude"] / ref_pitch - 1),
            "pitch_phase": r["pitch_phase"], "pitch_phase_ref": math.degrees(np.angle(res.rao[i, 4])),
            "heave_window_low_pct": 100 * spread["heave"][0], "heave_window_high_pct": 100 * spread["heave"][1],
            "pitch_window_low_pct": 100 * spread["pitch"][0], "pitch_window_high_pct": 100 * spread["pitch"][1],
            "surge": r.get("surge_amplitude", math.nan), "surge_ref": ref_surge,
            "heave_deep_over_airy_2d": deep_airy[0], "pitch_deep_over_airy_2d": deep_airy[1],
            "returned_fraction": r["returned_fraction"], "fit_residual": r["fit_residual"],
            "particles": r["particles"], "steps": r["steps"], "wall_seconds": r["wall_seconds"],
            "particles_free": r["particles_free"], "steps_free": r["steps_free"],
            "wall_seconds_free": r["wall_seconds_free"], "panels": res.panels})
    write_rows(RESULTS / f"rao_box_3d_{variant(args)}.csv", table)
    if args.rows:
        row_reference(text, omegas, args.rows, args.width)
    for t in table:
        print(f"λ/L {t['wavelength_over_length']:g}: heave {t['heave']:.3f} vs {t['heave_ref']:.3f} "
              f"({t['heave_error_pct']:+.1f} %), pitch {t['pitch']:.3f} vs {t['pitch_ref']:.3f} "
              f"({t['pitch_error_pct']:+.1f} %; other windows {t['pitch_window_low_pct']:+.0f}…{t['pitch_window_high_pct']:+.0f} %), surge {t['surge']:.3f} vs {t['surge_ref']:.3f}; "
              f"2D deep/Airy heave {t['heave_deep_over_airy_2d']:.3f} pitch {t['pitch_deep_over_airy_2d']:.3f}")


if __name__ == "__main__":
    main()
