"""A 3D box released at its equilibrium in still water stays there, and released too deep it decays at its
natural period (the 3D half of the still-water checks).

Box 0.32 m long, 0.2 m wide, 0.2 m high (``hulls_rao/box_3d_032.stl``), draft 0.1 m, G 0.05 m above the keel
(GM_T = 0.033 m), on the centreline of a 3D pedal tank with its bottom at rest, sized so that the box's faces lie
halfway between fluid nodes (``fsiwave.studies.bodies.box3d_scene``). Three runs:

- ``level``: heave, roll and pitch free, in the compact tank (0.64 x 0.4 m at dx = 20 mm, 0.24 m deep, both
  horizontal axes periodic), 20 s. Targets as in 2D: heave drift below 1 % of the draft, roll and pitch below
  0.2°; also the heave beside the water's own mean level, which rises as the fluid's rest lattice settles.
- ``tilted``: G 3 mm forward and 1 mm aside, so that the box floats heeled 1.71° and trimmed −2.01°, in the
  tight tank (0.4 x 0.28 m, 0.16 m deep: 40 mm of water beside every face), held for 1 s while the fluid
  carved round it is damped at 20 1/s (``body.release``, ``body.settle``: what lets the tilted hull run at
  dx = 10 mm, see ``body_tilted_onset``), 20 s at dx = 10 mm; roll and pitch measured from that attitude.
- ``decay``: heave only, released 20 % of its draft too deep in a basin 1.6 x 1.2 m with walls across, 0.3 m
  deep, 2 s at dx = 20 mm: the period between alternate zero crossings before the side walls' reflection is
  back, against the linear natural period 0.825 s (Capytaine's added mass) within 5 %.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.studies import runner
from fsiwave.studies.bodies import box3d_scene

MESH = Path(__file__).resolve().parents[1] / "hulls_rao" / "box_3d_032.stl"
DRAFT = 0.1
DECAY_OFFSET = -0.02
"""Released 20 % of the draft too deep (m)."""
NATURAL_PERIOD = 0.8249
"""The box's undamped heave natural period in open water, T = 2π √((m + A33(ω))/C33), A33 from Capytaine (s)."""
RUNS = {"level": {"tank": "compact", "seconds": 20.0, "dx": 0.02},
        "tilted": {"tank": "tight", "seconds": 20.0, "dx": 0.01, "cog_offset": (0.003, 0.001), "release": 1.0,
                   "settle": 20.0},
        "decay": {"tank": "decay", "seconds": 2.0, "dx": 0.02, "heave_offset": DECAY_OFFSET}}
SMOKE = {"tilted": {"seconds": 0.23, "dx": 0.02, "release": 0.1}}
"""Smoke: the tilted box (held for 0.1 s, the fluid damped, then released) for 0.23 s at 20 mm, the fluid
unsettled; the other runs are left out (a 3D tank costs)."""


def _run(name: str, dx: float, seconds: float, settled: bool, **keys):
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.simulation import Simulation

    text = box3d_scene(MESH.as_posix(), dx, seconds, settled=settled, **keys)
    scene = build_scene(load_config(text=text))
    body = scene.driven[-1]
    start = time.perf_counter()
    result = Simulation(scene, write=False, progress=False).run()
    wall = time.perf_counter() - start
    length, width, depth = scene.config.tank.length, scene.config.tank.width, scene.config.tank.depth
    cost = {"run": name, "dx": dx, "tank": [length, width, depth], "seconds": seconds,
            "particles": int(result.particles), "steps": int(result.steps), "wall_s": round(wall, 1)}
    return scene, body, result, cost


def released(name: str, dx: float, seconds: float, settled: bool = True, **keys) -> dict:
    """The box released at its equilibrium (held ``release`` s first): its largest heave over the draft, roll
    and pitch from its equilibrium attitude once free, and the heave beside the water's mean level."""
    scene, body, result, cost = _run(name, dx, seconds, settled, **keys)
    data = body.recorder.arrays()
    t, motion = data["time"], data["motion"]
    release = keys.get("release", 0.0)
    free = t >= release
    heave = motion[:, 1] - motion[0, 1]
    weight = body.mass * GRAVITY
    # the mean level (average surface elevation clear of the hull) drifts as the rest lattice settles, and a
    # floating box rises with it: the draft change is the heave beside it
    level = np.interp(t, result.time, result.diagnostics["mean_level"] - result.diagnostics["mean_level"][0])
    relative = heave - level
    later = t >= release + min(2.0, 0.5 * (seconds - release))  # past the start-up transient
    row = {**cost, "release": release, "settle": keys.get("settle", 0.0),
           "cog_offset": list(keys.get("cog_offset", (0.0, 0.0))),
           "equilibrium_roll_pitch_deg": [float(np.degrees(a)) for a in motion[0, 3:5]],
           "max_abs_heave_over_draft": float(np.max(np.abs(heave[free])) / DRAFT),
           "mean_heave_over_draft": float(np.mean(heave[free]) / DRAFT),
           "max_abs_roll_deg": float(np.degrees(np.max(np.abs(motion[free, 3] - motion[0, 3])))),
           "max_abs_pitch_deg": float(np.degrees(np.max(np.abs(motion[free, 4] - motion[0, 4])))),
           "end_roll_pitch_deg": [float(np.degrees(motion[-1, k] - motion[0, k])) for k in (3, 4)],
           # None where the tank leaves no surface station clear of the hull (no mean level)
           "max_abs_heave_minus_level_over_draft": float(np.max(np.abs(relative[later])) / DRAFT)
           if later.any() and np.all(np.isfinite(relative[later])) else None,
           "mean_Fy_over_weight": float(np.mean(data["fluid_force"][t > 0.1 * seconds, 1]) / weight),
           "heave_series": [[round(float(a), 4), float(b)] for a, b in zip(t[::10], heave[::10])]}
    return runner.stamp(row, scene.config)


def decay(dx: float, seconds: float, settled: bool = True) -> dict:
    """The box, heave free, released 20 % of its draft too deep in the walled basin: the period between
    alternate zero crossings of its heave before the side walls' reflection is back, against
    :data:`NATURAL_PERIOD`."""
    from fsiwave.theory.dispersion import dispersion_k, group_speed

    scene, body, result, cost = _run("decay", dx, seconds, settled, tank="decay", heave_offset=DECAY_OFFSET)
    length, width, depth = cost["tank"]
    data = body.recorder.arrays()
    t = data["time"]
    # the hull carved 20 mm deep took that much more water out than it displaces at rest: the level, and the
    # box's equilibrium with it, end lower by the extra volume over the free surface
    waterplane = 0.32 * 0.2
    level_drop = waterplane * abs(DECAY_OFFSET) / (length * width - waterplane)
    heave = data["motion"][:, 1] - (body.hydrostatics.cog_position[1] - level_drop)
    sign = np.sign(heave)
    k = np.flatnonzero(sign[1:] * sign[:-1] < 0)
    crossings = t[k] - heave[k] * (t[k + 1] - t[k]) / (heave[k + 1] - heave[k])
    omega_n = 2 * math.pi / NATURAL_PERIOD
    reflection_back = (width - 0.2) / float(group_speed(dispersion_k(omega_n, depth), depth))  # to a wall and back
    periods = [float(crossings[i + 2] - crossings[i]) for i in range(len(crossings) - 2)]
    clean = [p for i, p in enumerate(periods) if crossings[i + 2] < reflection_back]
    period = float(np.mean(clean)) if clean else None
    row = {**cost, "offset_m": DECAY_OFFSET, "level_drop_m": level_drop, "crossings_s": crossings.tolist(),
           "periods_from_crossings_s": periods, "reflection_back_s": reflection_back,
           "period_before_reflection_s": period, "natural_period_linear_s": NATURAL_PERIOD,
           "period_error": period / NATURAL_PERIOD - 1 if period else None,
           "heave_series": [[round(float(a), 4), float(b)] for a, b in zip(t[::10], heave[::10])]}
    return runner.stamp(row, scene.config)


def run(args) -> Iterator[dict]:
    """One row per run of :data:`RUNS` and spacing (``--dx`` for every run; smoke: :data:`SMOKE`)."""
    for name, keys in RUNS.items():
        if args.smoke and name not in SMOKE:
            continue
        keys = {**keys, **(SMOKE[name] if args.smoke else {})}
        seconds, spacing = keys.pop("seconds"), keys.pop("dx")
        for dx in (spacing,) if args.smoke else args.dx or (spacing,):
            if name == "decay":
                yield decay(dx, seconds)
            else:
                yield released(name, dx, seconds, settled=not args.smoke, **keys)
