"""The defaults, validated: each scene names its tank, wave, spacing and body, and nothing else.

Cases (each at two or three spacings, so that every figure comes with its trend):

- ``still``: a 2D pedal tank (h = 0.2 m, L = 1 m) in still water for 20 s: the largest fluid speed after
  the first second against √(g dx) (target < 1 %) and the mean level's drift against dx (target < 0.05).
- ``box``: the 0.3 m box barge (draft 0.08 m, G 0.05 m above the keel, heave and pitch free) released
  level in the same still tank for 20 s: its heave against its draft (target < 1 %) and its pitch (target
  < 0.2°) after the first second.
- ``still3d``, ``box3d``: the same in a periodic 3D tank 0.64 m long, 0.48 m across and 0.32 m deep, at
  dx = 32 and 20 mm, the box 0.32 x 0.2 x 0.2 m at draft 0.1 m (3 and 5 spacings over it), G 0.06 m above the
  keel, heave, roll and pitch free.
- ``pedal``: the pedal tank (λ = 1 m, 8 periods fitted over the last 6) at h/λ = 0.1 (12 / 17 / 24 particles
  over the depth) and 0.15 (18 / 24 / 36) with 2a/λ = 0.042, ten particles per wave height at the finest, and
  at h/λ = 0.05 (9 / 12 / 17) with a = 2.5 mm (H/h = 0.1, 2.4 particles per wave height at the finest)
  (``--depths`` picks some): every probe against the viscous pedal theory (target 3 %) and the probes' spread (2 %).
- ``piston``: a piston tank at kh ≈ 1.5 (λ = 1 m, h ≈ 0.24 m, H/λ = 0.05, damping beach one wavelength long,
  dx = 14 and 10 mm): the incident wave at 1-2 λ from the paddle, separated from the reflected one over nine
  probes, against Biésel (target 3 %).
- ``paddle``: the same tank with a piston or a flap (``--paddle piston,flap``) at each depth ``--kh`` (default
  0.7, 1.5, 3) and steepness ``--steepness`` (H/λ, default 0.05), at dx = 10 mm unless ``--dx`` is given.
- ``rao``: the rounded-bilge box's pedal RAO point at λ/L = 3.5 (near its heave peak) against bem2d, at
  dx = 20 and 15 mm (``--dx A,B`` for others; a rerun replaces only the rows it measures).
- ``third``: a hull the scheme was not tuned on (``rao_third_hull.toml``: a barge of beam / draft 6, its
  centre of gravity at the waterline, surge free on no spring), pedal RAO points at three wavelengths
  across its heave peak, against bem2d, at dx = 20 mm (``--dx`` for others).

Usage: ``python experiments/defaults/run.py CASE [CASE ...] [--smoke] [--out DIR] [--dx A,B]`` (CASE: still,
box, still3d, box3d, pedal, piston, paddle, rao, third, or all; ``--help`` lists every option); ``--smoke`` runs each case at one coarse spacing for a few periods (a
check that the study runs, not a result). Writes ``DIR/<case>.json`` (default: ``results/`` beside this
file; ``<case>_smoke.json`` in smoke mode), one entry per spacing or point, each with its provenance
(version, commit, machine, the resolved configuration); the RAO cases' sweep folders go under
``DIR/raw/`` (not committed).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from fsiwave.analysis.reflection import separate_amplitudes
from fsiwave.constants import GRAVITY
from fsiwave.io.provenance import provenance
from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.config import dump_toml
from fsiwave.simulation import Simulation
from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import whole_spacing_depth
from fsiwave.theory import dispersion_k

HERE = Path(__file__).resolve().parent
BOX = HERE.parent / "hulls_rao" / "box_030.stl"
BOX_3D = HERE.parent / "hulls_rao" / "box_3d_032.stl"  # 0.32 m long, 0.2 m across, 0.2 m high


def _run(text: str):
    """Build and run the scene of TOML ``text``; return (scene, result, simulation, wall s)."""
    scene = build_scene(load_config(text=text))
    sim = Simulation(scene, write=False, progress=False)
    start = time.perf_counter()
    result = sim.run()
    return scene, result, sim, time.perf_counter() - start


def _cost(scene, result, wall) -> dict:
    import numba

    return {"particles": int(result.particles), "steps": int(result.steps), "wall_s": round(wall, 1),
            "threads": numba.get_num_threads(),
            "particle_steps_per_s": round(result.particles * result.steps / wall), "summary": scene.summary(),
            "settle": {k: v for k, v in scene.info.items() if k.startswith("settle")}}


STILL_2D = "[tank]\ndepth = 0.2\nlength = 1.0\n[wave]\nwavelength = 1.0\namplitude = 0.0\n"
"""The 2D still tank: 0.2 m deep, 1 m long (periodic)."""
STILL_3D = ('[tank]\ndim = 3\ndepth = 0.32\nlength = 0.64\nwidth = 0.48\nsides = "periodic"\n'
            "[wave]\nwavelength = 0.64\namplitude = 0.0\n")
"""The 3D still tank: 0.64 m long, 0.48 m across (both periodic), 0.32 m deep: whole spacings at 32, 20 and 16
mm, and three neighbour cells across at 32 mm."""


def _still_tank(dx: float, seconds: float, body: str = "", tank: str = STILL_2D, smoke: bool = False) -> str:
    """The still ``tank`` (STILL_2D or STILL_3D) at spacing ``dx`` (m) for ``seconds``, with the ``[body]`` text
    ``body``; ``smoke``: unsettled and unramped, so that a second and a half of a 3D tank runs."""
    wavelength = float(tank.split("wavelength = ")[1].split()[0])
    periods = seconds / (2 * math.pi / math.sqrt(GRAVITY * 2 * math.pi / wavelength))
    smoke_wave, smoke_sph = ("ramp_periods = 0\n", "settle = false\n") if smoke else ("", "")
    return f"""{tank}{smoke_wave}
[sph]
dx = {dx}
{smoke_sph}
[run]
periods = {periods:.6g}
[output]
probes_x = [{wavelength / 4:g}]
fit_periods = 1.0
{body}"""


def _still_rows(text_of, spacings):
    for dx in spacings:
        scene, result, _, wall = _run(text_of(dx))
        t, diag = result.time, result.diagnostics
        late = t > 1.0
        level = diag["mean_level"]
        yield ({"dx": dx, "max_speed_over_sqrt_g_dx": float(np.max(diag["max_speed"][late]) / math.sqrt(GRAVITY * dx)),
                "level_drift_over_dx": float(np.max(np.abs(level - level[0])) / dx),
                **_cost(scene, result, wall), "provenance": provenance(dump_toml(scene.config))})


def still(args):
    yield from _still_rows(lambda dx: _still_tank(dx, 4.0 if args.smoke else 20.0),
                           (0.05,) if args.smoke else args.dx or (0.02, 0.01))


def still3d(args):
    yield from _still_rows(lambda dx: _still_tank(dx, 1.5 if args.smoke else 20.0, tank=STILL_3D, smoke=args.smoke),
                           (0.032,) if args.smoke else args.dx or (0.032, 0.02))


def _released_rows(text_of, spacings, draft):
    """Rows of a box released level at its ``draft`` (m) in the still tank ``text_of(dx)``."""
    for dx in spacings:
        scene, result, sim, wall = _run(text_of(dx))
        rec = sim.solver.driven[-1].recorder.arrays()
        t, motion = rec["time"], rec["motion"]
        late = t > 1.0
        # motion columns: x, y, z (m), roll, pitch, yaw (rad); pitch turns about z in 2D and 3D alike
        yield ({"dx": dx, "draft_over_dx": draft / dx,
                "heave_over_draft": float(np.max(np.abs(motion[late, 1] - motion[0, 1])) / draft),
                "pitch_deg": float(np.degrees(np.max(np.abs(motion[late, 4])))),
                "roll_deg": float(np.degrees(np.max(np.abs(motion[late, 3])))),
                **_cost(scene, result, wall), "provenance": provenance(dump_toml(scene.config))})


def box(args):
    body = f"""[body]
mesh = "{BOX.as_posix()}"
draft = 0.08
cog = [0.0, 0.05]
x = 0.5
"""
    yield from _released_rows(lambda dx: _still_tank(dx, 4.0 if args.smoke else 20.0, body),
                              (0.04,) if args.smoke else args.dx or (0.02, 0.01), 0.08)


def box3d(args):
    body = f"""[body]
mesh = "{BOX_3D.as_posix()}"
draft = 0.1
cog = [0.0, 0.06, 0.0]
x = 0.32
dofs = ["heave", "roll", "pitch"]
"""
    yield from _released_rows(lambda dx: _still_tank(dx, 1.5 if args.smoke else 20.0, body, STILL_3D, args.smoke),
                              (0.032,) if args.smoke else args.dx or (0.032, 0.02), 0.1)


def _pedal_tank(depth: float, dx: float, amplitude: float, periods: float, fit: float, smoke: bool = False) -> str:
    """The pedal tank of ``depth`` (m) at spacing ``dx`` (m), wave ``amplitude`` (m), ``periods`` run and the last
    ``fit`` fitted; ``smoke``: unsettled."""
    return f"""
[tank]
depth = {depth}
length = 1.0
[wave]
wavelength = 1.0
amplitude = {amplitude}
[sph]
dx = {dx:.8g}
{"settle = false" if smoke else ""}
[run]
periods = {periods}
[output]
probes_x = [0.125, 0.375, 0.625, 0.875]
fit_periods = {fit}
"""


def pedal(args):
    # 2a/λ = 0.042 at h/λ = 0.1 and 0.15: ten particles per wave height at 24 and 36 particles over the depth.
    # At h/λ = 0.05 that wave would be at the breaking limit; a = 2.5 mm (H/h = 0.1) keeps it weakly nonlinear
    # (Ursell number H λ²/h³ = 40), and ten particles per wave height would take 400 over the depth.
    # Particles over the depth: a whole number of spacings over the depth and over the 1 m tank.
    for ratio, amplitude, resolutions in ((0.05, 0.0025, (9, 12, 17)), (0.1, 0.021, (12, 17, 24)),
                                          (0.15, 0.021, (18, 24, 36))):
        if args.depths and ratio not in args.depths:
            continue
        if args.smoke and ratio != 0.1:
            continue
        for n in ((6,) if args.smoke else resolutions):
            dx = ratio / n
            scene, result, _, wall = _run(_pedal_tank(ratio, dx, amplitude, 2 if args.smoke else 8, 1 if args.smoke else 6,
                                                      args.smoke))
            errors = result.amplitude / result.theory_amplitude - 1
            yield ({"depth_over_wavelength": ratio, "depth_over_dx": n, "dx": dx, "H_over_dx": 2 * amplitude / dx,
                    "theory_mm": 1e3 * result.theory_amplitude, "probes_mm": (1e3 * result.amplitude).tolist(),
                    "mean_error": float(result.mean_amplitude / result.theory_amplitude - 1),
                    "worst_probe_error": float(errors[np.argmax(np.abs(errors))]),
                    "probe_spread": float(result.probe_spread), **_cost(scene, result, wall),
                    "provenance": provenance(dump_toml(scene.config))})


def _paddle_rows(paddle_type: str, kh: float, steepness: float, spacings, smoke: bool):
    """Rows of a ``paddle_type`` tank (λ = 1 m, depth for ``kh``, H/λ = ``steepness``, damping beach one
    wavelength long, 3.5 m long): the incident wave at 1-2 λ from the paddle, separated from the reflected one
    over nine probes, against Biésel, at each spacing of ``spacings`` (m)."""
    wavelength = 1.0
    for dx in spacings:
        depth = whole_spacing_depth(kh, wavelength, dx)  # kh at λ's deep-water k
        probes = [round(wavelength * (1.0 + i / 8), 4) for i in range(9)]
        text = f"""
[tank]
kind = "paddle"
depth = {depth:.6g}
length = 3.5
[wave]
wavelength = {wavelength}
amplitude = {0.5 * steepness * wavelength}
[paddle]
type = "{paddle_type}"
[sph]
dx = {dx}
{"settle = false" if smoke else ""}
[run]
periods = {4 if smoke else 11}
[output]
probes_x = {probes}
fit_periods = {1 if smoke else 3}
"""
        scene, result, _, wall = _run(text)
        k = float(dispersion_k(result.omega, depth, GRAVITY))
        split = separate_amplitudes(np.asarray(probes), result.amplitude * np.exp(1j * result.phase), k)
        yield ({"dx": dx, "paddle": paddle_type, "steepness": steepness, "kh": k * depth,
                "H_over_dx": steepness * wavelength / dx,
                "biesel_mm": 1e3 * result.theory_amplitude, "probes_mm": (1e3 * result.amplitude).tolist(),
                "incident_mm": 1e3 * abs(split.incident), "reflected_mm": 1e3 * abs(split.reflected),
                "incident_error": float(abs(split.incident) / result.theory_amplitude - 1),
                "probe_mean_error": float(result.mean_amplitude / result.theory_amplitude - 1),
                **_cost(scene, result, wall), "provenance": provenance(dump_toml(scene.config))})


def piston(args):
    yield from _paddle_rows("piston", 1.5, 0.05, (0.02,) if args.smoke else args.dx or (0.014, 0.01), args.smoke)


def paddle(args):
    """Piston and flap (``--paddle``) at each ``--kh`` and ``--steepness`` (H/λ), at ``--dx`` (smoke: a flap
    at kh 1.5, dx = 30 mm; the ``piston`` case's smoke checks the piston)."""
    cases = [(p, kh, s) for p in args.paddle for kh in args.kh for s in args.steepness]
    for paddle_type, kh, steepness in ([("flap", 1.5, 0.05)] if args.smoke else cases):
        yield from _paddle_rows(paddle_type, kh, steepness, (0.03,) if args.smoke else args.dx or (0.01,), args.smoke)


def _rao_rows(study, base, wall):
    for row in study.rows:
        # each wavemaker's points against the reference with its own incident wave (bem2d-pedal: deep water)
        ref = min((r for r in study.reference if r.method == f"bem2d-{row['method']}"),
                  key=lambda r: abs(r.omega - row["omega"]))
        yield ({"dx": base.sph.dx, "wavelength": row["wavelength"], "omega": row["omega"],
                "heave": row["heave_amplitude"], "heave_bem2d": ref.heave_amplitude,
                "heave_error": row["heave_amplitude"] / ref.heave_amplitude - 1,
                "heave_phase_diff_deg": (row["heave_phase"] - ref.heave_phase + 180) % 360 - 180,
                "pitch": row["pitch_amplitude"], "pitch_bem2d": ref.pitch_amplitude,
                "pitch_error": row["pitch_amplitude"] / ref.pitch_amplitude - 1,
                "pitch_phase_diff_deg": (row["pitch_phase"] - ref.pitch_phase + 180) % 360 - 180,
                "incident_error": row.get("incident_error"),
                "incident_body_run_ratio": row.get("incident_body_run_ratio"),
                "steps": int(row["steps"]), "particles": int(row["particles"]),
                "wall_s": round(wall, 1), "provenance": provenance(dump_toml(base))})


def rao(args):
    """The rounded-bilge box (rao_rounded_box.toml) at λ = 1.05 m (λ/L = 3.5, between its heave peak and its
    pitch resonance), pedal point at the default RAO protocol, against bem2d's reference at the point's ω."""
    from fsiwave.rao import load_study, run_study

    for dx in ((0.03,) if args.smoke else args.dx or (0.02, 0.015)):
        base = load_study(HERE / "rao_rounded_box.toml", overrides=[f"sph.dx={dx}", "sweep.wavelengths=[1.05]"]
                          + (["sweep.run_periods=3", "sweep.fit_periods=1"] if args.smoke else []))
        start = time.perf_counter()
        study = run_study(base, args.out / "raw" / f"rao_dx{round(1e3 * dx)}{'_smoke' if args.smoke else ''}",
                          method="pedal", progress=False)
        yield from _rao_rows(study, base, time.perf_counter() - start)


def third(args):
    """The third hull (rao_third_hull.toml) at its three wavelengths, at the defaults."""
    from fsiwave.rao import load_study, run_study

    for dx in ((0.03,) if args.smoke else args.dx or (0.02,)):
        base = load_study(HERE / "rao_third_hull.toml", overrides=[f"sph.dx={dx}"] + (
            ["sweep.wavelengths=[1.2]", "sweep.run_periods=3", "sweep.fit_periods=1"] if args.smoke else []))
        start = time.perf_counter()
        study = run_study(base, args.out / "raw" / f"third_dx{round(1e3 * dx)}{'_smoke' if args.smoke else ''}",
                          method="pedal", workers=1 if args.smoke else 2, progress=False)
        yield from _rao_rows(study, base, time.perf_counter() - start)


CASES = {"still": still, "box": box, "still3d": still3d, "box3d": box3d, "pedal": pedal, "piston": piston,
         "paddle": paddle, "rao": rao, "third": third}


IDENTITY = ("dx", "wavelength", "depth_over_wavelength", "paddle", "kh", "steepness")
"""What a result row is of, so that a rerun of it replaces it."""


def parse(argv) -> argparse.Namespace:
    """The command line: the cases to run and the options of the paddle case."""
    parser = runner.parser(__doc__.split("\n")[0], CASES, HERE / "results")
    parser.add_argument("--paddle", type=lambda t: tuple(t.split(",")), default=("piston", "flap"),
                        help="paddle case: piston,flap")
    parser.add_argument("--kh", type=runner.numbers, default=(0.7, 1.5, 3.0), help="paddle case: depths as kh")
    parser.add_argument("--steepness", type=runner.numbers, default=(0.05,), help="paddle case: wave steepness H/λ")
    parser.add_argument("--depths", type=runner.numbers, help="pedal case: only these depths h/λ (0.05, 0.1, 0.15)")
    args = parser.parse_args(argv)
    if not set(args.paddle) <= {"piston", "flap"}:
        parser.error(f"--paddle: piston or flap, got {','.join(args.paddle)}")
    return args


if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parse(sys.argv[1:]), IDENTITY))
