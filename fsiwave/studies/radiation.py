"""Forced heave or pitch of a 2D box section in still water: the SPH radiation force against bem2d.

The section (beam x height, floating at its draft, G ``cog_above_keel`` above the keel, bilges optionally
rounded) is moved as ξ = A sin(ωt) (ramped over a period) in a periodic still tank. The fluid force minus
the weight-balancing mean (or the fluid moment about G) is fitted by least squares after the first (ramp)
period as F = F_s sin ωt + F_c cos ωt; linear theory gives F = (-C + ω² A) ξ - B dξ/dt with the added mass A
and damping B of :mod:`fsiwave.theory.bem2d` in the same depth and C the fluid stiffness (heave ρ g B;
pitch ρ g (I_wp + V (y_B - y_G)), gravity acting at G). The radiated wave is measured at gauges either side
(fitted once the ramped front has passed them by a period): its energy flux gives the damping the waves carry
away, B_wave = 2 ρ g |ζ|² c_g / (ω² A²) for both sides; B from the force above it is dissipated near the hull.
The vorticity near the two bilges (least-squares velocity gradient over 2.5 dx) is sampled over the last
period, with a disc of the same size away from the hull for comparison.
"""

from __future__ import annotations

import math
import time

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY

__all__ = ["fit_sin_cos", "forced_radiation", "vorticity"]

VORTICITY_RADIUS = 0.06
"""Radius (m) of the discs around each bilge (and away from the hull) over which the vorticity is sampled."""


def fit_sin_cos(t, signal, omega):
    """Least-squares (sin, cos, mean) coefficients of ``signal`` (shape (n_t,) or (n_t, n)) at times t (s,
    not necessarily uniform: the solver's step varies) at omega (rad/s): signal ≈ a sin ωt + b cos ωt + c."""
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones(len(t))])
    return np.linalg.lstsq(basis, signal, rcond=None)[0]


def _radiated_wave(t, elevation, omega, period, depth, reach):
    """Mean amplitude (m) of the radiated wave over the gauges (elevation m, shape (n_t, n_gauges)), fitted
    from when the front, ramped over a period, has passed the farthest gauge (``reach`` m away) by a period;
    also each gauge's amplitude, the window (s) and the group speed (m/s) in ``depth`` (m)."""
    from fsiwave.theory.dispersion import dispersion_k, group_speed

    k = float(dispersion_k(omega, depth, GRAVITY))
    speed = float(group_speed(k, depth, GRAVITY))
    start = 2 * period + reach / speed
    sel = t >= start
    if sel.sum() < 10:
        return {"amplitude": float("nan"), "amplitudes": [], "window": [start, float(t[-1])], "group_speed": speed}
    coef = fit_sin_cos(t[sel], elevation[sel], omega)
    amplitudes = np.hypot(coef[0], coef[1])
    return {"amplitude": float(np.mean(amplitudes)), "amplitudes": [float(a) for a in amplitudes],
            "window": [start, float(t[-1])], "group_speed": speed}


def vorticity(pos, vel, dx, centres, radius):
    """Rms vorticity (1/s) of the 2D fluid particles (positions ``pos`` m, velocities ``vel`` m/s) within
    ``radius`` (m) of each of ``centres``, from a least-squares fit of the velocity gradient over each
    particle's neighbours within 2.5 dx (m)."""
    from scipy.spatial import cKDTree

    tree = cKDTree(pos)
    out = []
    for centre in centres:
        inside = np.flatnonzero(np.hypot(*(pos - np.asarray(centre)).T) < radius)
        values = []
        for i in inside:
            near = tree.query_ball_point(pos[i], 2.5 * dx)
            gradient = np.linalg.lstsq(pos[near] - pos[i], vel[near] - vel[i], rcond=None)[0]
            values.append(gradient[0, 1] - gradient[1, 0])  # dv_y/dx - dv_x/dy
        out.append(float(np.sqrt(np.mean(np.square(values)))) if values else float("nan"))
    return out


def forced_radiation(omega: float, mode: str = "heave", amplitude: float | None = None, beam: float = 0.32,
                     height: float = 0.2, draft: float = 0.1, depth: float = 0.4, cog_above_keel: float | None = None,
                     bilge_radius: float = 0.0, periods: float = 3.0, length: float = 3.0, dx: float = 0.02,
                     gauge_offsets=(-0.9, -0.6, 0.6, 0.9), **numerics) -> dict:
    """Force the section in ``mode`` ("heave", amplitude m, default 5 mm; or "pitch" about G, amplitude rad,
    default 0.05) at ``omega`` (rad/s) for ``periods`` (at least 3) in a periodic still tank ``length`` m long
    and ``depth`` m deep at spacing ``dx`` (m); G ``cog_above_keel`` m above the keel (None: half the height);
    gauges at ``gauge_offsets`` (m from the hull's centre). ``numerics`` go to
    :func:`fsiwave.scenes.body_tanks.still_tank` (alpha, h_factor, slip, body_slip, shifting, delta, threads).
    Returns the SPH and bem2d added mass and damping of the mode (keys ``sph_A33``/``bem_B55``...), the
    damping the radiated wave carries, the bilge vorticity and the run's cost."""
    from fsiwave.bodies import ForcedOscillation
    from fsiwave.bodies.hullforms import rounded_box_outline
    from fsiwave.scenes.body_tanks import box_polygon, still_tank
    from fsiwave.simulation import run_body
    from fsiwave.sph import FLUID
    from fsiwave.theory.bem2d import hydrostatics, section_rao

    if mode not in ("heave", "pitch"):
        raise ValueError(f"mode: must be 'heave' or 'pitch', got {mode!r}")
    if not periods >= 3:
        raise ValueError(f"periods: at least 3 (one ramp period and two to fit), got {periods}")
    cog_above_keel = height / 2 if cog_above_keel is None else cog_above_keel
    amplitude = (0.005 if mode == "heave" else 0.05) if amplitude is None else float(amplitude)
    outline = (rounded_box_outline(beam, height, bilge_radius, arc_points=16) if bilge_radius > 0
               else box_polygon(beam, height))
    section = outline - np.array([0.0, draft])  # tank axes, still water at y = 0
    y_g = cog_above_keel - draft  # G relative to the still water line (m)
    statics = hydrostatics(section, (0.0, y_g), rho=WATER_DENSITY, g=GRAVITY)
    mass = WATER_DENSITY * statics["area"]
    r = section_rao(section, omega, depth, mass, (0.0, y_g), mass * (beam ** 2 + height ** 2) / 12)
    index = 1 if mode == "heave" else 2
    added, damping = float(r.added_mass[index, index]), float(r.damping[index, index])
    stiffness = float(statics["stiffness"][index, index])
    motion = ForcedOscillation(mode, amplitude, omega, ramp_periods=1.0)
    particles, params, body = still_tank(outline, dx=dx, length=length, depth=depth, draft=draft,
                                         cog=(0.0, cog_above_keel), dofs=(mode,), prescribed=motion, **numerics)
    period = 2 * math.pi / omega
    gauges = body.x[0] + np.array(gauge_offsets)
    gauge_t, gauge_eta = [], []
    snapshot_times = [periods * period - k * period / 4 for k in (3, 2, 1)]
    centres = [(body.x[0] - beam / 2, -draft), (body.x[0] + beam / 2, -draft), (body.x[0] + beam / 2 + 0.6, -draft)]
    vorticity_samples = []

    def fluid_vorticity(solver):
        state = solver.particles
        fluid = state.kind == FLUID
        return vorticity(state.pos[fluid], state.vel[fluid], dx, centres, VORTICITY_RADIUS)

    def record(solver):
        if solver.n_steps % 4 == 0:
            gauge_t.append(solver.t)
            gauge_eta.append(solver.surface_elevation(gauges % length))
        if snapshot_times and solver.t >= snapshot_times[0]:
            snapshot_times.pop(0)
            vorticity_samples.append(fluid_vorticity(solver))

    start = time.perf_counter()
    t, _, force, solver = run_body(particles, params, body, periods * period, every=2, callback=record)
    wall = time.perf_counter() - start
    vorticity_samples.append(fluid_vorticity(solver))
    vorticity_rms = np.sqrt(np.mean(np.square(vorticity_samples), axis=0))
    window = t >= period
    wave = _radiated_wave(np.array(gauge_t), np.array(gauge_eta), omega, period, depth,
                          max(abs(o) for o in gauge_offsets))
    wave_damping = 2 * WATER_DENSITY * GRAVITY * wave["amplitude"] ** 2 * wave["group_speed"] / (omega * amplitude) ** 2
    load = (force[window, 1] - mass * GRAVITY if mode == "heave"
            else body.recorder.arrays()["fluid_moment"][window, 1])
    coef = fit_sin_cos(t[window], load, omega)
    tag = "33" if mode == "heave" else "55"
    return {"omega": omega, "mode": mode, "amplitude": amplitude, "dx": dx, "periods": periods, "tank_length": length,
            "h_factor": params.h_factor, "alpha": params.alpha, "delta": params.delta, "shifting": params.shifting,
            "slip": params.slip, "body_slip": params.body_slip,
            f"bem_A{tag}": added, f"bem_B{tag}": damping, f"C{tag}": stiffness,
            f"sph_A{tag}": float((coef[0] / amplitude + stiffness) / omega ** 2),
            f"sph_B{tag}": float(-coef[1] / (omega * amplitude)), "fit_sin": float(coef[0]), "fit_cos": float(coef[1]),
            "expected_sin": (-stiffness + omega ** 2 * added) * amplitude, "expected_cos": -damping * omega * amplitude,
            "gauge_offsets": list(gauge_offsets), "gauge_amplitudes": wave["amplitudes"],
            "wave_window_s": wave["window"], f"wave_B{tag}": float(wave_damping),
            "bilge_vorticity_rms": [float(v) for v in vorticity_rms[:2]],
            "background_vorticity_rms": float(vorticity_rms[2]),
            "particles": int(particles.n), "steps": int(solver.n_steps), "wall_seconds": wall}
