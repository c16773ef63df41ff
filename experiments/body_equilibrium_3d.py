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
Run: ``python experiments/body_equilibrium_3d.py [periods [dx [threads [release [shifting]]]]]``.
"""

from __future__ import annotations

import json
import pathlib
import sys
import time

import numpy as np

from fsiwave.bodies.hullforms import box_mesh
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
depth = 0.3
length = 1.0
width = 0.5
sides = "periodic"
[wave]
wavelength = 1.0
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
x = 0.5
cog = [0.0, 0.05, 0.0]
dofs = ["heave", "roll", "pitch"]
release = {release}
[output]
probes_x = [0.25, 0.75]
fit_periods = 1.0
"""


def main(periods: float = 4.0, dx: float = 0.025, threads: int = 1, release: float = 0.0, shifting: float = 0.0):
    if not MESH.exists():
        MESH.parent.mkdir(parents=True, exist_ok=True)
        box_mesh(0.32, 0.2, 0.2).export(MESH)
    scene = build_scene(load_config(text=SCENE.format(periods=periods, mesh=MESH.as_posix(), dx=dx, threads=threads,
                                                      release=release, shifting=shifting)))
    name = "body_equilibrium_3d" if dx == 0.025 else f"body_equilibrium_3d_dx{dx:g}"
    name += (f"_release{release:g}" if release > 0 else "") + (f"_shift{shifting:g}" if shifting > 0 else "")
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
    summary = {"periods": periods, "dx": dx, "threads": threads, "release": release, "shifting": shifting, "t_end": float(t[-1]), "particles": result.particles, "steps": result.steps,
               "wall_seconds": wall, "max_abs_heave_over_draft": float(np.max(np.abs(heave[free])) / DRAFT),
               "max_abs_roll_deg": float(np.degrees(np.max(np.abs(motion[free, 3])))),
               "max_abs_pitch_deg": float(np.degrees(np.max(np.abs(motion[free, 4])))),
               "mean_Fy_over_weight": float(np.mean(data["fluid_force"][t > 0.2, 1]) / (body.mass * 9.81)),
               "heave_series": [[float(a), float(b)] for a, b in zip(t[::10], heave[::10])]}
    (RESULTS / f"{name}.json").write_text(json.dumps(summary, indent=1))
    print({k: v for k, v in summary.items() if k != "heave_series"})


if __name__ == "__main__":
    args = sys.argv[1:]
    main(float(args[0]) if args else 4.0, float(args[1]) if len(args) > 1 else 0.025,
         int(args[2]) if len(args) > 2 else 1, float(args[3]) if len(args) > 3 else 0.0,
         float(args[4]) if len(args) > 4 else 0.0)
