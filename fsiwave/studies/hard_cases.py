"""Hard cases: a tank scene run to its end or to its failure, reported as the figures of the stability table.

:func:`run_tank` never raises on a solver failure (the status says where it stopped); the energy the fluid
gains is held against the work the walls did on it (both from the solver's energy diagnostics).
"""

from __future__ import annotations

import math
import time

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY

__all__ = ["pedal_overrides", "miche_limit", "outside_domain", "run_tank", "slamming_drop", "breaking_diameter"]


def pedal_overrides(depth, wavelength, steepness, dx, periods, ramp=2.0, fit=2.0, wavelengths=1, **extra) -> list[str]:
    """``--set`` style overrides of a 2D pedal tank ``wavelengths`` wavelengths long (``wavelength`` in m),
    ``depth`` (m), wave steepness H/λ ``steepness``, spacing ``dx`` (m), ``periods`` run, ``ramp`` and ``fit``
    periods, four probes per wavelength (at λ/8, 3λ/8, ...), one thread; ``extra`` adds or replaces keys, and
    a value None (``ramp`` too) leaves that key at the library's default."""
    amplitude = 0.5 * steepness * wavelength
    probes = [round(wavelength * (i + 0.5) / 4, 6) for i in range(4 * wavelengths)]
    items = {"tank.kind": '"pedal"', "tank.depth": depth, "tank.length": wavelengths * wavelength,
             "wave.wavelength": wavelength, "wave.amplitude": amplitude, "wave.ramp_periods": ramp, "sph.dx": dx,
             "sph.threads": 1, "run.periods": periods, "output.fit_periods": fit, "output.probes_x": str(probes)}
    items.update(extra)
    return [f"{k}={v}" for k, v in items.items() if v is not None]


def miche_limit(depth: float, wavelength: float) -> float:
    """Miche's breaking steepness H/λ = 0.142 tanh(kh) (depth and wavelength in m; the config's rule uses 0.14)."""
    return 0.142 * math.tanh(2 * math.pi / wavelength * depth)


def outside_domain(params, pos) -> int:
    """Number of particles (positions ``pos`` m) outside the solver box of ``params``, periodic axes excluded."""
    lo, hi = np.asarray(params.domain_min), np.asarray(params.domain_max)
    out = np.zeros(pos.shape[0], dtype=bool)
    for axis in range(pos.shape[1]):
        if params.periodic[axis]:
            continue
        out |= (pos[:, axis] < lo[axis]) | (pos[:, axis] > hi[axis])
    return int(np.count_nonzero(out))


def run_tank(name: str, overrides, note: str = "") -> dict:
    """Run the tank scene of ``overrides`` (``--set`` strings) in memory; return its figures (never raises on
    a solver failure: ``status`` then says where it stopped)."""
    from fsiwave.analysis.harmonics import fit_harmonic
    from fsiwave.errors import SimulationError
    from fsiwave.scenes import build_scene, load_config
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
        extremes["outside"] = max(extremes["outside"], outside_domain(scene.params, p.pos))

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
            stride = max(1, times.size // 200)
            out["energy_history"] = {"time": times[::stride].tolist(),
                                     "fluid_energy_minus_start": (e - e[0])[::stride].tolist(),
                                     "wall_work": diag["energy_wall_work"][::stride].tolist()}
        if result is not None and times.size:
            # amplitude in an early and a late window of equal length, to show drift over a long run
            T = scene.period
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


def slamming_drop(dx=0.02, drop=0.1, t_end=1.0, length=2.0, depth=0.4, breadth=0.32, height=0.2, draft=0.1) -> dict:
    """A 2D box (``breadth`` x ``height`` m, floating at ``draft`` m) released from rest with its keel ``drop`` m
    above still water ``depth`` m deep in a periodic tank ``length`` m long; run to ``t_end`` s at spacing
    ``dx`` m. Returns the impact figures (never raises on a solver failure)."""
    from fsiwave.bodies import BodyRecorder
    from fsiwave.errors import SimulationError
    from fsiwave.scenes.body_tanks import box_polygon, still_tank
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
    try:
        for t in np.arange(0.01, t_end + 1e-9, 0.01):
            solver.advance(float(t))
            p = solver.particles
            outside = max(outside, outside_domain(params, p.pos))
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
    v_impact = math.sqrt(2 * GRAVITY * drop)
    return {"case": "slamming drop", "status": status, "particles": int(particles.n), "steps": int(solver.n_steps),
            "wall_s": round(wall, 1), "t_end": float(solver.t), "t_target": t_end,
            "note": f"box {breadth}x{height} m, draft {draft} m, keel {drop} m above water (impact {v_impact:.2f} m/s)",
            "impact_speed_free_fall": v_impact, "min_heave_velocity": float(np.min(rec["velocity"][:, 1])),
            "peak_force_over_weight": float(np.max(force_y) / (body.mass * GRAVITY)),
            "peak_pressure_over_rho_v2": p_max / (WATER_DENSITY * v_impact ** 2),
            "heave_end_over_draft": float(heave[-1] / draft), "max_submergence_over_draft": float(-heave.min() / draft),
            "volume_drift": abs(vol / vol0 - 1), "max_outside_domain": outside,
            "fluid_y_max": float(p.pos[fluid, 1].max()),
            "domain_y": [float(params.domain_min[1]), float(params.domain_max[1])]}


def breaking_diameter(overrides, steepness: float = 0.18) -> float:
    """Pedal orbit diameter (m) for which the linear theory of the scene of ``overrides`` predicts
    H/λ = ``steepness``.

    The linear response is proportional to the orbit, so the valid design at the scene's own amplitude
    is scaled up; the config refuses a target amplitude above Miche's limit but not a prescribed orbit.
    """
    from fsiwave.scenes import build_scene, load_config

    config = load_config(overrides=overrides)
    design = build_scene(config).theory
    scale = 0.5 * steepness * config.wave.wavelength / abs(design.response.eta)
    return round(2 * abs(design.x_b) * scale, 6)
