"""A 3D box released at its equilibrium in still water stays there (the 3D half of the still-water check).

Box 0.32 m long, 0.2 m wide, 0.2 m high (``box_mesh``), draft 0.1 m, G 0.05 m above the keel (GM_T =
0.033 m), heave, roll and pitch free, on the centreline of a 3D pedal tank with its bottom at rest
(``wave.amplitude = 0``): 1.0 m long, 0.5 m wide, both horizontal axes periodic, 0.3 m deep, dx = 25 mm,
h = 2 dx (the box is 8 spacings wide and high: two kernel supports), 4 periods of the 1 m wave (3.2 s).
Targets as in 2D: heave drift below 1 % of the draft, roll and pitch below 0.2°. With ``release`` > 0 the
box is held for that long while the fluid settles around it (``body.release``) and the drifts are measured
after the release. Writes results/body_equilibrium_3d.json (``_dx<DX>`` for another spacing,
``_release<T>`` with a release time) and the run file.
``shifting`` sets ``sph.shifting`` (``_shift<A>`` in the names).
``--sampling surface`` uses the dart-thrown surface sampling of the hull (``body.sampling``) in the old
1.0 x 0.5 m tank; the default lattice sampling (names ending ``_lattice``) sizes the tank so that the box's
faces lie halfway between fluid nodes (1.0 x 0.52 m at dx = 20 mm).
``--compact``: a 0.64 x 0.4 m tank 0.24 m deep (half a box length of water beside each end, half a box width
beside each side, 7 spacings under the keel at dx = 20 mm; names end ``_compact``), a third of the
particles, for the 20 s run; ``periods`` are then periods of the 0.64 m wave (0.646 s). ``--tight``: a
0.4 x 0.28 m tank 0.16 m deep (40 mm of water beside every face, 60 mm under the keel: one kernel support
at dx = 10 mm; names end ``_tight``), a third of the compact tank's particles, for a 20 s run at dx = 10 mm;
``periods`` of the 0.4 m wave (0.506 s).
The summary also gives the heave beside the water's own mean level (``level_relative``), which rises as
the fluid's rest lattice settles at h = 2 dx.
Run: ``python experiments/body_equilibrium_3d.py [periods [dx [threads [release [shifting]]]]] [--sampling S]
[--compact | --tight]``; ``... analyse NAME`` adds the level-relative heave to results/NAME.json from its run file.
``--cog-offset X Z`` moves G by X m along the box and Z m across it (names get ``_cog<X>_<Z>``): the box then
floats trimmed and heeled at the equilibrium the hydrostatics solve for, no longer symmetric, and roll and
pitch are measured from that attitude (a level box in these tanks keeps them by symmetry).
``--settle S``: ``body.settle = S`` (1/s), the fluid damped while the box is held (names get ``_settle<S>``).
``--walls``: walls across the tank instead of periodic sides (names get ``_walls``): in the tight tank the
box's sides are then one kernel support from a wall at dx = 10 mm, two spacings at 20 mm.
``... decay [dx [threads [duration]]]``: the heave decay check instead: the box, heave free only, released
20 % of its draft too deep in a 1.6 × 1.2 m basin 0.3 m deep with walls across (``DECAY_TANK``), 2 s; the
period between alternate zero crossings before the side walls' reflection returns, against the linear
natural period 0.825 s (Capytaine's added mass; ``NATURAL_PERIOD``).
"""

from __future__ import annotations

import json
import math
import pathlib
import sys
import time

import numpy as np

from fsiwave.bodies.hullforms import box_mesh
from fsiwave.constants import GRAVITY
from fsiwave.errors import SimulationError
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation

HERE = pathlib.Path(__file__).resolve().parent
RESULTS = HERE / "results"
MESH = HERE / "hulls_rao" / "box_3d_032.stl"
DRAFT = 0.1

SCENE = """
[tank]
kind = "pedal"
dim = 3
depth = {depth}
length = {length}
width = {width}
sides = "{sides}"
[wave]
wavelength = {length}
amplitude = 0.0
ramp_periods = 0.0
[sph]
dx = {dx}
h_factor = 2.0
shifting = {shifting}
threads = {threads}
[run]
periods = {periods}
[body]
mesh = "{mesh}"
draft = 0.1
x = {x}
cog = [{cog_x}, 0.05, {cog_z}]
dofs = {dofs}
release = {release}
settle = {settle}
heave_offset = {heave_offset}
sampling = "{sampling}"
[output]
probes_x = [{probe_a}, {probe_b}]
fit_periods = 1.0
"""


DECAY_TANK = (1.6, 1.2, 0.3)
"""(length, width, depth) m of the heave decay basin: the box's faces a whole number of 20 mm spacings from
the edges, 0.5 m of water beside each side (the side walls' reflection is back at the box after about
1.5 s, twice the natural period), 0.64 m beyond each end (periodic along x: the image box's wave after 2.5 s)."""
DECAY_OFFSET = -0.02
"""Released 20 % of the draft too deep (m)."""
NATURAL_PERIOD = 0.8249
"""The box's undamped heave natural period in open water, T = 2π √((m + A33(ω))/C33), A33 from Capytaine
(experiments/bem3d_reference.py, results/bem3d_box.csv), s."""


def take_option(args: list, name: str, count: int = 1):
    """The ``count`` values after option ``name`` in the argument list ``args``, removed from it with the
    option; None when the option is absent."""
    if name not in args:
        return None
    k = args.index(name)
    values = args[k + 1:k + 1 + count]
    del args[k:k + 1 + count]
    return values


def tank_size(dx: float, sampling: str, tank: str = "default") -> tuple:
    """(length, width, depth) m of the tank: with the lattice sampling, about 1.0 x 0.5 m (``tank`` =
    "compact": 0.64 x 0.4 m; "tight": 0.4 x 0.28 m, 0.16 m deep) with the box's faces halfway between fluid lattice nodes (a whole number of spacings from
    the tank's edges) where the box's side is a whole number of spacings, as in 2D; the surface-sampled runs
    kept the 1.0 x 0.5 m tank."""
    def aligned(side, margin):  # a whole number of spacings of fluid beside a side that is one too
        n = side / dx
        return side + 2 * dx * round(margin / dx) if abs(n - round(n)) < 1e-6 else side + 2 * margin

    if sampling == "surface":
        return 1.0, 0.5, 0.3
    if tank == "tight":
        return aligned(0.32, 0.04), aligned(0.2, 0.04), 0.16
    if tank == "compact":
        return aligned(0.32, 0.16), aligned(0.2, 0.1), 0.24
    return aligned(0.32, 0.34), aligned(0.2, 0.15), 0.3


def scene_text(periods, dx, threads, release=0.0, shifting=0.0, sampling="lattice", tank="default", decay=False,
               cog_offset=(0.0, 0.0), settle=0.0, walls=False):
    """The scene of the run: the equilibrium tank, or (``decay``) the heave decay basin."""
    if not MESH.exists():
        MESH.parent.mkdir(parents=True, exist_ok=True)
        box_mesh(0.32, 0.2, 0.2).export(MESH)
    length, width, depth = DECAY_TANK if decay else tank_size(dx, sampling, tank)
    return SCENE.format(periods=periods, mesh=MESH.as_posix(), dx=dx, threads=threads, release=release, settle=settle,
                        shifting=shifting, sampling=sampling, length=round(length, 9), width=round(width, 9),
                        depth=depth, probe_a=round(length / 4, 9), probe_b=round(3 * length / 4, 9),
                        x=round(length / 2, 9), sides="walls" if decay or walls else "periodic",
                        dofs='["heave"]' if decay else '["heave", "roll", "pitch"]',
                        heave_offset=DECAY_OFFSET if decay else 0.0, cog_x=cog_offset[0],
                        cog_z=cog_offset[1]), (length, width, depth)


def main(periods: float = 4.0, dx: float = 0.025, threads: int = 1, release: float = 0.0, shifting: float = 0.0,
         sampling: str = "lattice", tank: str = "default", cog_offset=(0.0, 0.0), settle: float = 0.0,
         walls: bool = False):
    text, (length, width, depth) = scene_text(periods, dx, threads, release, shifting, sampling, tank,
                                              cog_offset=cog_offset, settle=settle, walls=walls)
    scene = build_scene(load_config(text=text))
    name = "body_equilibrium_3d" if dx == 0.025 else f"body_equilibrium_3d_dx{dx:g}"
    name += (f"_release{release:g}" if release > 0 else "") + (f"_shift{shifting:g}" if shifting > 0 else "")
    name += "_lattice" if sampling == "lattice" else ""
    name += "" if tank == "default" else f"_{tank}"
    name += f"_cog{cog_offset[0]:g}_{cog_offset[1]:g}" if any(cog_offset) else ""
    name += f"_settle{settle:g}" if settle > 0 else ""
    name += "_walls" if walls else ""
    body = scene.driven[-1]
    y0 = float(body.x[1])
    start = time.perf_counter()
    RESULTS.mkdir(exist_ok=True)
    try:
        result = Simulation(scene, out_path=RESULTS / f"{name}.h5", progress=False).run()
    except SimulationError as exc:  # keep the record of a run that stopped (e.g. a particle through the bed)
        (RESULTS / f"{name}.json").write_text(json.dumps({"periods": periods, "dx": dx, "status": str(exc),
                                                          "wall_seconds": time.perf_counter() - start}, indent=1))
        raise
    wall = time.perf_counter() - start
    data = body.recorder.arrays()
    t, motion = data["time"], data["motion"]
    heave = motion[:, 1] - y0
    free = t >= release
    weight = body.mass * GRAVITY
    held_force = {f"{lo:g}-{hi:g} s": float(np.mean(data["fluid_force"][(t > lo) & (t < hi) & ~free, 1]) / weight)
                  for lo, hi in ((0.1, 0.2), (0.2, 0.4), (0.4, 0.8)) if np.any((t > lo) & (t < hi) & ~free)}
    summary = {"periods": periods, "dx": dx, "threads": threads, "release": release, "settle": settle, "walls": walls,
               "shifting": shifting,
               "sampling": sampling, "length": length, "width": width, "depth": depth, "t_end": float(t[-1]),
               "particles": result.particles, "steps": result.steps, "wall_seconds": wall,
               "mean_Fy_over_weight": float(np.mean(data["fluid_force"][t > 0.2, 1]) / weight),
               "held_Fy_over_weight": held_force}
    if np.any(free):
        summary.update({"max_abs_heave_over_draft": float(np.max(np.abs(heave[free])) / DRAFT),
                        "mean_heave_over_draft_free": float(np.mean(heave[free]) / DRAFT),
                        "equilibrium_roll_pitch_deg": [float(np.degrees(a)) for a in motion[0, 3:5]],
                        "max_abs_roll_deg": float(np.degrees(np.max(np.abs(motion[free, 3] - motion[0, 3])))),
                        "max_abs_pitch_deg": float(np.degrees(np.max(np.abs(motion[free, 4] - motion[0, 4])))),
                        "end_roll_pitch_deg": [float(np.degrees(motion[-1, k] - motion[0, k])) for k in (3, 4)],
                        "heave_series": [[float(a), float(b)] for a, b in zip(t[::10], heave[::10])]})
        summary.update(level_relative(RESULTS / f"{name}.h5", release))
    (RESULTS / f"{name}.json").write_text(json.dumps(summary, indent=1))
    print({k: v for k, v in summary.items() if k != "heave_series"})


def decay(dx: float = 0.02, threads: int = 1, duration: float = 2.0):
    """Release the box 20 % of its draft too deep in the heave decay basin and compare the period of its
    first oscillations with the linear natural period; writes results/body_heave_decay_3d[_dx<DX>].json."""
    from fsiwave.theory.dispersion import dispersion_k, group_speed

    wave_period = 2 * math.pi / math.sqrt(GRAVITY * 2 * math.pi / DECAY_TANK[0])  # the scene's (idle) wave: λ = length
    text, (length, width, depth) = scene_text(duration / wave_period, dx, threads, decay=True)
    scene = build_scene(load_config(text=text))
    body = scene.driven[-1]
    start = time.perf_counter()
    name = "body_heave_decay_3d" + ("" if dx == 0.02 else f"_dx{dx:g}")
    result = Simulation(scene, out_path=RESULTS / f"{name}.h5", progress=False).run()
    wall = time.perf_counter() - start
    data = body.recorder.arrays()
    t = data["time"]
    # the hull carved 20 mm deep took that much more water out than it displaces at rest: the level, and
    # the box's equilibrium with it, end lower by the extra volume over the free surface
    waterplane = 0.32 * 0.2
    level_drop = waterplane * abs(DECAY_OFFSET) / (length * width - waterplane)
    heave = data["motion"][:, 1] - (body.hydrostatics.cog_position[1] - level_drop)
    sign = np.sign(heave)
    k = np.flatnonzero(sign[1:] * sign[:-1] < 0)
    crossings = t[k] - heave[k] * (t[k + 1] - t[k]) / (heave[k + 1] - heave[k])
    extrema = [float(heave[i]) for i in range(1, len(heave) - 1)
               if abs(heave[i]) >= abs(heave[i - 1]) and abs(heave[i]) > abs(heave[i + 1]) and abs(heave[i]) > 1e-4
               and np.sign(heave[i - 1]) == np.sign(heave[i + 1])]
    omega_n = 2 * math.pi / NATURAL_PERIOD
    reflection_back = (width - 0.2) / float(group_speed(dispersion_k(omega_n, depth), depth))  # to a wall and back
    periods = [float(crossings[i + 2] - crossings[i]) for i in range(len(crossings) - 2)]
    clean = [p for i, p in enumerate(periods) if crossings[i + 2] < reflection_back]
    summary = {"dx": dx, "threads": threads, "tank": [length, width, depth], "offset_m": DECAY_OFFSET,
               "particles": result.particles, "steps": result.steps, "wall_seconds": wall,
               "level_drop_m": level_drop, "crossings_s": [float(c) for c in crossings],
               "periods_from_crossings_s": periods, "reflection_back_s": reflection_back,
               "period_before_reflection_s": float(np.mean(clean)) if clean else float("nan"),
               "natural_period_linear_s": NATURAL_PERIOD,
               "period_error": float(np.mean(clean)) / NATURAL_PERIOD - 1 if clean else float("nan"),
               "extrema_m": extrema,
               "heave_series": [[float(a), float(b)] for a, b in zip(t[::10], heave[::10])]}
    (RESULTS / f"{name}.json").write_text(json.dumps(summary, indent=1))
    print({k: v for k, v in summary.items() if k != "heave_series"})


def level_relative(path, release: float = 0.0, window: float = 2.0) -> dict:
    """The box's heave beside the water's own mean level, from run file ``path``: the mean level (m, the
    average surface elevation at the stations clear of the hull, ``/diagnostics/mean_level``) drifts as the
    fluid's rest lattice settles, and a floating box rises with it. Returns, per ``window`` seconds after the
    release, the mean heave and mean level (mm), and the largest |heave - level| over the draft after the
    first window (the draft change once the start-up transient has passed)."""
    import h5py

    with h5py.File(path, "r") as f:
        t_body, heave = f["body/time"][()], f["body/motion"][:, 1] - f["body/motion"][0, 1]
        t_level, level = f["time"][()], f["diagnostics/mean_level"][()]
    level_at_body = np.interp(t_body, t_level, level)
    windows = []
    for lo in np.arange(release, t_body[-1] - 1e-9, window):
        sel = (t_body >= lo) & (t_body < lo + window)
        windows.append([float(lo), float(lo + window), float(1e3 * np.mean(heave[sel])),
                        float(1e3 * np.mean(level_at_body[sel]))])
    later = t_body >= release + window
    relative = heave[later] - level_at_body[later]
    return {"windows_s_heave_mm_level_mm": windows,
            "max_abs_heave_minus_level_over_draft_after_first_window":
                float(np.max(np.abs(relative)) / DRAFT) if np.any(later) else float("nan")}


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["analyse"]:  # add the level-relative heave to an existing result: analyse NAME [release]
        path = RESULTS / f"{args[1]}.json"
        summary = json.loads(path.read_text())
        summary.update(level_relative(RESULTS / f"{args[1]}.h5", summary.get("release", 0.0)))
        path.write_text(json.dumps(summary, indent=1))
        print({k: v for k, v in summary.items() if k != "heave_series"})
        sys.exit()
    if args[:1] == ["decay"]:  # decay [dx [threads [duration]]]
        decay(*(float(a) if i != 1 else int(a) for i, a in enumerate(args[1:])))
        sys.exit()
    tank = "default"
    for option in ("--compact", "--tight"):
        if option in args:
            args.remove(option)
            tank = option[2:]
    cog_offset = tuple(float(v) for v in take_option(args, "--cog-offset", 2) or (0.0, 0.0))
    walls = "--walls" in args
    if walls:
        args.remove("--walls")
    settle = float((take_option(args, "--settle") or [0.0])[0])
    sampling = (take_option(args, "--sampling") or ["lattice"])[0]
    main(float(args[0]) if args else 4.0, float(args[1]) if len(args) > 1 else 0.025,
         int(args[2]) if len(args) > 2 else 1, float(args[3]) if len(args) > 3 else 0.0,
         float(args[4]) if len(args) > 4 else 0.0, sampling, tank, cog_offset, settle, walls)
