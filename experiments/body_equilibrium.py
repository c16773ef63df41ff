"""Full check: a 2D box released at its equilibrium in still water stays there.

Box 0.32 m x 0.2 m (x, y), draft 0.1 m, G at mid-height, heave and pitch free, in a periodic
tank 2.0 m long and 0.4 m deep, dx = 0.02 m, for 3 s.  Targets: heave drift below 1 % of the
draft, pitch below 0.2 degrees.  Runs the given artificial viscosities (default 0.02 and 0.1);
writes experiments/results/body_equilibrium_<alpha>.json.
Usage: python experiments/body_equilibrium.py [--dx DX] [--h-factor H] [--release T] [--shifting A]
[t_end [alpha ...]]; a
run with --dx or --h-factor writes body_equilibrium_<alpha>_dx<DX>_h<H>.json (``_release<T>`` added when the
body is held for the first T seconds while the fluid settles; drifts are then measured after the release;
``--shifting A`` sets ``SPHParams.shifting`` and adds ``_shift<A>``; ``--cog-x X`` moves G X m towards +x, so
that the box floats trimmed at the equilibrium the hydrostatics solve for (names get ``_cogx<X>``): the
box is then not symmetric and the pitch drift, measured from that trim, is a real test).
"""

import json
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fsiwave.constants import GRAVITY  # noqa: E402
from fsiwave.scenes.body_tanks import box_polygon, still_tank  # noqa: E402
from fsiwave.simulation import run_body as run  # noqa: E402

RESULTS = pathlib.Path(__file__).resolve().parent / "results"


def case(alpha, t_end, draft=0.1, dx=0.02, h_factor=None, release=0.0, shifting=0.0, cog_x=0.0):
    particles, params, body = still_tank(box_polygon(0.32, 0.2), dx=dx, length=2.0, depth=0.4, draft=draft,
                                         cog=(cog_x, 0.1), alpha=alpha, h_factor=h_factor, shifting=shifting,
                                         release_time=release)
    start = time.time()
    t, motion, force, solver = run(particles, params, body, t_end, every=20)
    wall = time.time() - start
    y0 = body.hydrostatics.cog_position[1]
    free = t >= release
    heave = motion[:, 1] - y0
    trim = np.degrees(body.hydrostatics.trim)  # 0 for the level box
    pitch = np.degrees(motion[:, 4]) - trim
    energy = solver.energy()
    return {"alpha": alpha, "t_end": t_end, "release": release, "shifting": shifting, "cog_x": cog_x,
            "equilibrium_trim_deg": float(trim), "dx": dx, "h_factor": params.h_factor, "particles": int(particles.n), "steps": int(solver.n_steps),
            "wall_seconds": wall, "max_abs_heave_over_draft": float(np.max(np.abs(heave[free])) / draft),
            "max_abs_pitch_deg": float(np.max(np.abs(pitch[free]))),
            "mean_Fy_over_weight": float(np.mean(force[t > 0.2, 1]) / (body.mass * GRAVITY)),
            "fluid_kinetic_energy_end": float(energy["kinetic"]),
            "heave_series": [[float(a), float(b)] for a, b in zip(t[::5], heave[::5])],
            "pitch_series_deg": [[float(a), float(b)] for a, b in zip(t[::5], pitch[::5])]}


if __name__ == "__main__":
    from cli_options import float_option, options

    (dx, h_factor, suffix), args = options(sys.argv[1:])
    release, release_suffix, args = float_option(args, "--release", "release")
    shifting, shifting_suffix, args = float_option(args, "--shifting", "shift")
    cog_x, cog_suffix, args = float_option(args, "--cog-x", "cogx")
    suffix += release_suffix + shifting_suffix + cog_suffix
    t_end = float(args[0]) if args else 3.0
    alphas = [float(a) for a in args[1:]] or [0.02, 0.1]
    for alpha in alphas:
        r = case(alpha, t_end, dx=dx, h_factor=h_factor, release=release, shifting=shifting, cog_x=cog_x)
        RESULTS.mkdir(exist_ok=True)
        (RESULTS / f"body_equilibrium_{alpha:g}{suffix}.json").write_text(json.dumps(r, indent=1))
        print(f"alpha={r['alpha']}: max|heave|/draft = {r['max_abs_heave_over_draft']:.4f} (target < 0.01), "
              f"max|pitch| = {r['max_abs_pitch_deg']:.3f} deg (target < 0.2), mean Fy/mg = "
              f"{r['mean_Fy_over_weight']:.4f}, fluid KE at end {r['fluid_kinetic_energy_end']:.4f} J/m, "
              f"{r['particles']} particles, {r['steps']} steps, {r['wall_seconds']:.0f} s")
