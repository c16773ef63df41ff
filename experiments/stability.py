"""Hard cases for the SPH tank: steep, breaking, resonant, very shallow and deep pedal waves, a steep
paddle wave, a 100-period pedal run, a body pitching in steep waves, and a box dropped onto the water.

Each case runs to its end or stops with the solver's diagnosis (``SimulationError``: NaN, a particle out
of the domain); either way the script records whether every particle stayed inside the solver box, the
fitted steady amplitude against the target and the linear theory, the relative drift of the fluid
volume Σm/ρ, the mean surface level, and the energy budget (fluid energy gained vs. work done by the
moving walls: the difference is what the scheme dissipated). Results go to
``experiments/results/stability.json`` (one entry per case, written as each case ends) and the Markdown
table ``experiments/results/stability.md`` that ``docs/stability.md`` quotes.

Usage: ``python experiments/stability.py [--reduced] [case ...]`` (default: all cases at full size;
``--reduced`` uses the tiny sizes of ``tests/test_hard_cases.py``).
"""

from __future__ import annotations

import json
import math
import pathlib
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
RESULTS = HERE / "results"
sys.path.insert(0, str(HERE))

G = 9.81


def pedal_overrides(depth, wavelength, steepness, dx, periods, ramp=2.0, fit=2.0, **extra):
    """``--set`` style overrides of a 2D pedal tank one wavelength long (SI units)."""
    amplitude = 0.5 * steepness * wavelength
    probes = [round(wavelength * f, 6) for f in (0.125, 0.375, 0.625, 0.875)]
    items = {"tank.kind": '"pedal"', "tank.depth": depth, "tank.length": wavelength, "wave.wavelength": wavelength,
             "wave.amplitude": amplitude, "wave.ramp_periods": ramp, "sph.dx": dx, "sph.threads": 1,
             "run.periods": periods, "output.fit_periods": fit, "output.probes_x": str(probes)}
    items.update(extra)
    return [f"{k}={v}" for k, v in items.items()]


def miche_limit(depth, wavelength):
    """Miche's breaking steepness H/λ = 0.142 tanh(kh) (the config's rule uses 0.14)."""
    return 0.142 * math.tanh(2 * math.pi / wavelength * depth)


def inside_domain(params, pos) -> int:
    """Number of particles outside the solver box (periodic axes excluded)."""
    lo, hi = np.asarray(params.domain_min), np.asarray(params.domain_max)
    out = np.zeros(pos.shape[0], dtype=bool)
    for axis in range(pos.shape[1]):
        if params.periodic[axis]:
            continue
        out |= (pos[:, axis] < lo[axis]) | (pos[:, axis] > hi[axis])
    return int(np.count_nonzero(out))


def run_tank(name, overrides, note=""):
    """Run one tank scene in memory; return its figures (never raises on a solver failure)."""
    from fsiwave.errors import SimulationError
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.config import load_config
    from fsiwave.simulation import Simulation
    from fsiwave.sph.state import FLUID

    config = load_config(overrides=overrides)
    scene = build_scene(config)
    extremes = {"y_max": -math.inf, "y_min": math.inf, "outside": 0}

    def watch(sim, t):
        p = sim.solver.particles
        fluid = p.pos[p.kind == FLUID]
        extremes["y_max"] = max(extremes["y_max"], float(fluid[:, 1].max()))
        extremes["y_min"] = min(extremes["y_min"], float(fluid[:, 1].min()))
        extremes["outside"] = max(extremes["outside"], inside_domain(scene.params, p.pos))

    sim = Simulation(scene, write=False, progress=False, callbacks=[watch])
    start = time.perf_counter()
    status, result = "complete", None
    try:
        result = sim.run()
    except SimulationError as exc:
        status = f"stopped: {exc}"
    except ValueError as exc:  # e.g. a fit window the stopped record cannot fill
        status = f"stopped: {exc}"
    wall = time.perf_counter() - start
    diag = {k: np.asarray(v, dtype=float) for k, v in sim._diag.items()}
    times = np.asarray(sim._times, dtype=float)
    out = {"case": name, "note": note, "status": status, "particles": int(scene.particles.n),
           "steps": int(sim.solver.n_steps) if sim.solver is not None else 0, "wall_s": round(wall, 1),
           "t_end": float(times[-1]) if times.size else 0.0, "t_target": float(scene.t_end),
           "period": float(scene.period), "c0": float(scene.params.c0), "target_amplitude": float(scene.target_amplitude),
           "theory_amplitude": float(scene.theory_amplitude),
           "steepness_target": 2 * float(scene.target_amplitude) / config.wave.wavelength,
           "miche_limit": miche_limit(config.tank.depth, config.wave.wavelength),
           "fluid_y_max": extremes["y_max"], "fluid_y_min": extremes["y_min"],
           "max_outside_domain": extremes["outside"], "domain_y": [float(scene.params.domain_min[1]),
                                                                    float(scene.params.domain_max[1])]}
    recorders = [g.recorder for g in (sim.solver.driven if sim.solver is not None else [])
                 if getattr(g, "recorder", None) is not None]
    if recorders:
        motion = recorders[0].arrays()["motion"]
        if motion.size:
            pitch = np.degrees(motion[:, 4])
            out.update(body_pitch_max_deg=float(np.max(np.abs(pitch))),
                       body_heave_range=float(np.ptp(motion[:, 1])))
    if result is not None:
        out["amplitude"] = float(np.mean(result.amplitude))
        out["probe_spread"] = float(result.probe_spread)
    if "volume" in diag and diag["volume"].size:
        vol = diag["volume"]
        out["volume_drift"] = float(np.max(np.abs(vol / vol[0] - 1)))
    if "mean_level" in diag and diag["mean_level"].size:
        level = diag["mean_level"]
        per = max(1, int(round(scene.period / sim.sample_dt)))
        out["mean_level_end"] = float(np.mean(level[-per:]))
        out["mean_level_start"] = float(np.mean(level[:per]))
    if "leaked" in diag and diag["leaked"].size:
        out["leaked_max"] = int(np.max(diag["leaked"]))
    if "energy_wall_work" in diag and diag["energy_wall_work"].size:
        e = diag["energy_kinetic"] + diag["energy_potential"] + diag["energy_elastic"]
        gained, work = float(e[-1] - e[0]), float(diag["energy_wall_work"][-1])
        out.update(energy_gained=gained, wall_work=work,
                   dissipated_fraction=(work - gained) / work if work > 0 else math.nan)
        if times.size > 1:
            out["energy_history"] = {"time": times[:: max(1, times.size // 200)].tolist(),
                                     "fluid_energy_minus_start": (e - e[0])[:: max(1, times.size // 200)].tolist(),
                                     "wall_work": diag["energy_wall_work"][:: max(1, times.size // 200)].tolist()}
        if result is not None and times.size:
            # amplitude in an early and a late window of equal length, to show drift over a long run
            T = scene.period
            from fsiwave.analysis.harmonics import fit_harmonic

            windows = {}
            for label, t0 in (("early", config.wave.ramp_periods * T), ("late", times[-1] - 3 * T)):
                sel = (times >= t0) & (times <= t0 + 3 * T)
                if np.count_nonzero(sel) > 10:
                    try:
                        fit = fit_harmonic(times[sel], result.eta[sel], scene.omega)
                        windows[label] = float(np.mean(np.atleast_1d(fit.amplitude)))
                    except Exception:  # the windowed fit is a report, not a requirement
                        pass
            out["amplitude_windows"] = windows
    return out


def slamming_drop(dx=0.02, drop=0.1, t_end=1.0, length=2.0, depth=0.4, breadth=0.32, height=0.2, draft=0.1):
    """A 2D box (breadth x height m, floating draft m) released with its keel ``drop`` m above still water."""
    from body_tank import box_polygon, still_tank

    from fsiwave.bodies import BodyRecorder
    from fsiwave.errors import SimulationError
    from fsiwave.sph import Solver
    from fsiwave.sph.state import FLUID

    particles, params, body = still_tank(box_polygon(breadth, height), dx=dx, length=length, depth=depth,
                                         draft=draft, cog=(0.0, height / 2), heave_offset=draft + drop,
                                         headroom=drop + height + 0.2, threads=1)
    body.recorder = BodyRecorder(every=5)
    y_eq = float(body.hydrostatics.cog_position[1])
    solver = Solver(particles, params, driven=[body])
    fluid0 = particles.kind == FLUID
    vol0 = float(np.sum(particles.mass[fluid0] / particles.rho[fluid0]))
    start = time.perf_counter()
    status = "complete"
    outside, p_max = 0, 0.0
    t_samples = np.arange(0.01, t_end + 1e-9, 0.01)
    try:
        for t in t_samples:
            solver.advance(float(t))
            p = solver.particles
            outside = max(outside, inside_domain(params, p.pos))
            p_max = max(p_max, float(np.max(p.pressure[p.kind == FLUID])))
    except SimulationError as exc:
        status = f"stopped: {exc}"
    wall = time.perf_counter() - start
    rec = body.recorder.arrays()
    p = solver.particles
    fluid = p.kind == FLUID
    vol = float(np.sum(p.mass[fluid] / p.rho[fluid]))
    heave = rec["motion"][:, 1] - y_eq
    force_y = rec["fluid_force"][:, 1]
    v_impact = math.sqrt(2 * G * drop)
    return {"case": "slamming drop", "status": status, "particles": int(particles.n), "steps": int(solver.n_steps),
            "wall_s": round(wall, 1), "t_end": float(solver.t), "t_target": t_end,
            "note": f"box {breadth}x{height} m, draft {draft} m, keel {drop} m above water (impact {v_impact:.2f} m/s)",
            "impact_speed_free_fall": v_impact, "min_heave_velocity": float(np.min(rec["velocity"][:, 1])),
            "peak_force_over_weight": float(np.max(force_y) / (body.mass * G)),
            "peak_pressure_over_rho_v2": p_max / (1000.0 * v_impact ** 2),
            "heave_end_over_draft": float(heave[-1] / draft), "max_submergence_over_draft": float(-heave.min() / draft),
            "volume_drift": abs(vol / vol0 - 1), "max_outside_domain": outside,
            "fluid_y_max": float(p.pos[fluid, 1].max()),
            "domain_y": [float(params.domain_min[1]), float(params.domain_max[1])]}


def breaking_diameter(overrides, steepness=0.18):
    """Pedal orbit diameter (m) for which the linear theory of the scene predicts H/λ = ``steepness``.

    The linear response is proportional to the orbit, so the valid design at the scene's own amplitude
    is scaled up; the config refuses a target amplitude above Miche's limit but not a prescribed orbit.
    """
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.config import load_config

    config = load_config(overrides=overrides)
    design = build_scene(config).theory
    scale = 0.5 * steepness * config.wave.wavelength / abs(design.response.eta)
    return round(2 * abs(design.x_b) * scale, 6)


def cases(reduced: bool):
    """(name, callable) of every hard case at full or reduced size."""
    s = 0.5 if reduced else 1.0  # resolution factor: reduced runs use twice the spacing
    per = 4.0 if reduced else 8.0
    shallow_depth, deep_depth = 0.05, 0.5
    body = ["body.mesh=\"" + str(HERE / "hulls_rao" / "box_030.stl") + "\"", "body.draft=0.08", "body.cog=[0.0, 0.05]",
            "body.x=0.5"]
    return [
        ("pedal steep H/λ=0.10", lambda: run_tank(
            "pedal steep H/λ=0.10", pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, per), "deep-water design, h/λ = 0.5")),
        ("pedal steep H/λ=0.10, 24 periods", lambda: run_tank(
            "pedal steep H/λ=0.10, 24 periods", pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, 3 * per, fit=3.0),
            "as above, run three times longer: the deep-water response builds up over the viscous time 1/(2νk²)")),
        ("pedal breaking", lambda: run_tank(
            "pedal breaking", pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, per, **{"wave.pedal_diameter": breaking_diameter(
                pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, per))}),
            "prescribed circular orbit for which linear theory predicts H/λ = 0.18 > Miche 0.142")),
        ("pedal at resonance", lambda: run_tank(
            "pedal at resonance", pedal_overrides(0.1, 1.0, 0.02, 0.025, per, **{
                "wave.omega_bar": round(math.sqrt(math.tanh(2 * math.pi * 0.1)), 9), "wave.mode": '"free-wave"'}),
            "ω² = gk tanh kh, free-wave orbit design, h/λ = 0.1")),
        ("pedal very shallow h/λ=0.025", lambda: run_tank(
            "pedal very shallow h/λ=0.025", pedal_overrides(shallow_depth, 2.0, 0.005, 0.0125, 3.0 if reduced else per,
                                                           ramp=1.0 if reduced else 2.0, fit=1.0 if reduced else 2.0),
            "h = 0.05 m, λ = 2 m, a/h = 0.1")),
        ("pedal deep h/λ=0.5", lambda: run_tank(
            "pedal deep h/λ=0.5", pedal_overrides(deep_depth, 1.0, 0.02, 0.025 / s, per), "H/λ = 0.02")),
        ("pedal 100 periods", lambda: run_tank(
            "pedal 100 periods", pedal_overrides(0.1, 1.0, 0.01, 0.025, 20.0 if reduced else 100.0, ramp=2.0,
                                                 fit=3.0), "coarse: h/dx = 4, λ/dx = 40")),
        ("paddle steep H/λ=0.10", lambda: run_tank(
            "paddle steep H/λ=0.10", ["tank.kind=\"paddle\"", "tank.depth=0.5", "tank.length=3.0",
                                      "wave.wavelength=1.0", "wave.amplitude=0.05", "wave.ramp_periods=2.0",
                                      f"sph.dx={0.05 / s:g}" if reduced else "sph.dx=0.025", "sph.threads=1",
                                      f"run.periods={per}", "output.fit_periods=2.0",
                                      "output.probes_x=[0.75, 1.0, 1.25]", "paddle.type=\"piston\""],
            "piston, damping beach one wavelength long, h/λ = 0.5")),
        ("body in steep waves", lambda: run_tank(
            "body in steep waves", pedal_overrides(0.3, 1.0, 0.08, 0.02 if not reduced else 0.025, per, **{
                "tank.length": 2.0, "output.probes_x": "[0.25, 1.25, 1.75]"}) + body,
            "box 0.3 m x draft 0.08 m, heave + pitch, h = 0.3 m, λ = 1 m, H/λ = 0.08")),
        ("slamming drop", lambda: slamming_drop(dx=0.04 if reduced else 0.02, t_end=0.6 if reduced else 1.0)),
    ]


def table(results) -> str:
    """The Markdown table of ``docs/stability.md``."""
    lines = ["| case | particles | ran to (s) | status | in domain | amplitude / target (theory) | volume drift | "
             "mean level end (mm) | energy: gained / wall work | wall s |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        status = r["status"] if r["status"] == "complete" else "stopped: " + r["status"].split(":", 1)[1][:90]
        amp = ""
        if "amplitude" in r:
            amp = (f"{r['amplitude'] * 1e3:.2f} / {r['target_amplitude'] * 1e3:.2f} "
                   f"({r['theory_amplitude'] * 1e3:.2f}) mm")
        elif "peak_force_over_weight" in r:
            amp = (f"peak Fy/mg {r['peak_force_over_weight']:.2f}, max sink {r['max_submergence_over_draft']:.2f} "
                   f"draft, end heave {r['heave_end_over_draft']:+.3f} draft")
        if "body_pitch_max_deg" in r:
            amp += f"; pitch max {r['body_pitch_max_deg']:.1f}°, heave range {r['body_heave_range'] * 1e3:.1f} mm"
        energy = ""
        if "wall_work" in r:
            energy = f"{r['energy_gained']:.3g} / {r['wall_work']:.3g} J/m"
        level = f"{r['mean_level_end'] * 1e3:+.2f}" if "mean_level_end" in r else ""
        inside = "yes" if r.get("max_outside_domain", 0) == 0 else f"no ({r['max_outside_domain']})"
        lines.append(f"| {r['case']} | {r['particles']} | {r['t_end']:.2f} / {r['t_target']:.2f} | {status} | "
                     f"{inside} | {amp} | {r.get('volume_drift', math.nan):.2e} | {level} | {energy} | {r['wall_s']} |")
    return "\n".join(lines) + "\n"


def main(argv):
    """Run the named cases (all by default); ``--part=NAME`` keeps their results in a file of their own
    (``stability_NAME.json``) so that groups of cases can run side by side; the table merges all parts."""
    reduced = "--reduced" in argv
    part = next((a.split("=", 1)[1] for a in argv if a.startswith("--part=")), "")
    wanted = [a for a in argv if not a.startswith("--")]
    RESULTS.mkdir(exist_ok=True)
    stem = "stability_reduced" if reduced else "stability"
    path = RESULTS / (f"{stem}_{part}.json" if part else f"{stem}.json")
    done = json.loads(path.read_text()) if path.exists() else []
    for name, fn in cases(reduced):
        if wanted and not any(w in name for w in wanted):
            continue
        print(f"--- {name}", flush=True)
        r = fn()
        done = [d for d in done if d["case"] != name] + [r]
        path.write_text(json.dumps(done, indent=1))
        print({k: v for k, v in r.items() if k != "energy_history"}, flush=True)
    merged = {}
    for file in sorted(RESULTS.glob(f"{stem}*.json")):
        if reduced or "reduced" not in file.name:
            for d in json.loads(file.read_text()):
                merged[d["case"]] = d
    order = [n for n, _ in cases(reduced)]
    results = sorted(merged.values(), key=lambda d: order.index(d["case"]) if d["case"] in order else 99)
    (RESULTS / f"{stem}.md").write_text(table(results))
    print(table(results))


if __name__ == "__main__":
    main(sys.argv[1:])
