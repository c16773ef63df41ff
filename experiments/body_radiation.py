"""Forced heave (or pitch) oscillation of a 2D box (prescribed motion): SPH radiation force against bem2d.

Box 0.32 m x 0.2 m, draft 0.1 m, heaving ξ = A sin(ωt) (A = 5 mm, ramp 1 period) in a periodic tank
3.0 m long and 0.4 m deep, dx = 0.02 m.  The fluid force minus the weight-balancing mean is fitted by
least squares after the first (ramp) period as F = F_s sin ωt + F_c cos ωt; linear theory gives
F = (-C33 + ω² A33) ξ - B33 dξ/dt with A33, B33 from fsiwave.theory.bem2d in the same depth.
Writes experiments/results/body_radiation.json (``_a<alpha>_dx<DX>_h<H>[_free-slip]`` for other settings).
Usage: python experiments/body_radiation.py [omega [alpha]] [--dx DX] [--h-factor H] [--slip free-slip]
[--periods N] [--tank-length L] [--rao-box] [--pitch THETA] (N periods, default 3; tank L m, default 3;
names get ``_T<N>``, ``_L<L>``); ``--rao-box`` forces the box of ``rao_box_sweep.py`` instead (0.3 m x
0.16 m, draft 0.08 m, G 0.05 m above the keel, water 0.3 m deep; names get ``_raobox_w<omega>``). ``--pitch THETA``
forces pitch about G instead, amplitude THETA (rad; names get ``_pitch<THETA>``): the fluid moment about G,
M = (-C55 + ω² A55) θ - B55 dθ/dt, with C55 = ρ g (I_wp + V (y_B - y_G)) (gravity acts at G), against
bem2d's A55 and B55. ``--bilge-radius R`` rounds the two bilges to radius R (m; names get ``_r<R>``), the
reference being the same rounded section. The radiated wave is also measured, at gauges 0.6 and 0.9 m to
either side of the box (fitted once the ramped front has passed them by a period): its energy flux gives the damping the waves carry away, B_wave =
2 ρ g |ζ|² c_g / (ω² A²) for both sides, A the forced amplitude; B from the force above it is dissipated near
the hull rather than radiated. The fluid's vorticity (least-squares velocity gradient over each particle's
neighbours within 2.5 dx) is sampled a quarter period apart over the last period: its rms within 0.06 m of the
two bilges and, for comparison, in a disc of the same size at the keel's depth 0.6 m from the box (potential
flow and the waves have none). ``--shifting A`` sets ``SPHParams.shifting`` (names get ``_shift<A>``),
``--delta D`` the density diffusion coefficient (default 0.1; names get ``_delta<D>``).
"""

import json
import math
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from body_tank import G, RHO0, box_polygon, float_option, options, run, slip_option, still_tank  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_radiation.json"
BEAM, HEIGHT, DRAFT, DEPTH, AMPLITUDE = 0.32, 0.2, 0.1, 0.4, 0.005
COG_ABOVE_KEEL = None  # None: half the height
BILGE_RADIUS = 0.0  # m; > 0 rounds the two bilges (``--bilge-radius``)
GAUGE_OFFSETS = (-0.9, -0.6, 0.6, 0.9)  # m from the box centre


def fit_sin_cos(t, signal, omega):
    """Least-squares (sin, cos, mean) coefficients of ``signal`` (shape (n_t,) or (n_t, n)) at times t (s,
    not necessarily uniform: the solver's step varies) at omega (rad/s): signal ≈ a sin ωt + b cos ωt + c."""
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones(len(t))])
    return np.linalg.lstsq(basis, signal, rcond=None)[0]


def radiated_wave(t, elevation, omega, period, depth):
    """Amplitude (m) of the wave radiated to the gauges: a sin/cos/mean least-squares fit of each gauge's
    elevation (m, shape (n_t, n_gauges), at times t s) at omega (rad/s) over the window from when the
    front, ramped over a period, has passed the farthest gauge by a period to the end; the mean over the
    gauges, each gauge's amplitude, the window (s) and the group speed (m/s) of the wave in ``depth`` (m)."""
    from fsiwave.theory.dispersion import dispersion_k, group_speed

    k = float(dispersion_k(omega, depth, G))
    speed = float(group_speed(k, depth, G))
    start = 2 * period + max(abs(o) for o in GAUGE_OFFSETS) / speed
    sel = t >= start
    if sel.sum() < 10:
        return {"amplitude": float("nan"), "amplitudes": [], "window": [start, float(t[-1])],
                "group_speed": speed}
    coef = fit_sin_cos(t[sel], elevation[sel], omega)
    amplitudes = np.hypot(coef[0], coef[1])
    return {"amplitude": float(np.mean(amplitudes)), "amplitudes": [float(a) for a in amplitudes],
            "window": [start, float(t[-1])], "group_speed": speed}


VORTICITY_RADIUS = 0.06  # m around each bilge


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


def main(omega=6.7, alpha=0.02, periods=3.0, dx=0.02, h_factor=None, slip="no-slip", out=OUT, pitch=None,
         length=3.0, shifting=0.0, delta=0.1):
    """Force the box in heave (amplitude AMPLITUDE, m) or, with ``pitch`` (rad), in pitch about G at ``omega``
    (rad/s) in a periodic still tank ``length`` (m) long (particle shifting coefficient ``shifting``, density
    diffusion ``delta``); fit the fluid force (moment about G) over all but the first (ramp) period of
    ``periods`` (at least 3) and return the SPH and bem2d added mass and damping of that mode, the damping
    carried by the radiated wave and the vorticity near the bilges."""
    from fsiwave.bodies import ForcedOscillation
    from fsiwave.bodies.hullforms import rounded_box_outline
    from fsiwave.theory.bem2d import hydrostatics, section_rao

    cog_above_keel = HEIGHT / 2 if COG_ABOVE_KEEL is None else COG_ABOVE_KEEL
    outline = (rounded_box_outline(BEAM, HEIGHT, BILGE_RADIUS, arc_points=16) if BILGE_RADIUS > 0
               else box_polygon(BEAM, HEIGHT))
    section = outline - np.array([0.0, DRAFT])  # tank axes, still water at y = 0
    y_g = cog_above_keel - DRAFT  # G relative to the still water line (m)
    statics = hydrostatics(section, (0.0, y_g), rho=RHO0, g=G)
    mass = RHO0 * statics["area"]
    r = section_rao(section, omega, DEPTH, mass, (0.0, y_g), mass * (BEAM ** 2 + HEIGHT ** 2) / 12)
    mode, dof, amplitude = (1, "heave", AMPLITUDE) if pitch is None else (2, "pitch", float(pitch))
    added, damping = float(r.added_mass[mode, mode]), float(r.damping[mode, mode])
    # fluid stiffness: heave ρ g B; pitch ρ g (I_wp + V (y_B − y_G)), the buoyancy's moment about G
    stiffness = float(statics["stiffness"][mode, mode])
    motion = ForcedOscillation(dof, amplitude, omega, ramp_periods=1.0)
    particles, params, body = still_tank(outline, dx=dx, length=length, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, cog_above_keel), dofs=(dof,), alpha=alpha, prescribed=motion,
                                         h_factor=h_factor, slip=slip, shifting=shifting,
                                         delta=delta)
    period = 2 * math.pi / omega
    gauges = body.x[0] + np.array(GAUGE_OFFSETS)
    gauge_t, gauge_eta = [], []
    snapshot_times = [periods * period - k * period / 4 for k in (3, 2, 1)]
    bilges = [(body.x[0] - BEAM / 2, -DRAFT), (body.x[0] + BEAM / 2, -DRAFT)]
    background = [(body.x[0] + BEAM / 2 + 0.6, -DRAFT)]
    vorticity_samples = []

    def record_gauges(solver):
        if solver.n_steps % 4 == 0:
            gauge_t.append(solver.t)
            gauge_eta.append(solver.surface_elevation(gauges % length))
        if snapshot_times and solver.t >= snapshot_times[0]:
            snapshot_times.pop(0)
            vorticity_samples.append(fluid_vorticity(solver))

    def fluid_vorticity(solver):
        from fsiwave.sph import FLUID

        state = solver.particles
        fluid = state.kind == FLUID
        return vorticity(state.pos[fluid], state.vel[fluid], dx, bilges + background, VORTICITY_RADIUS)

    start = time.time()
    t, _, force, solver = run(particles, params, body, periods * period, every=2, callback=record_gauges)
    wall = time.time() - start
    vorticity_samples.append(fluid_vorticity(solver))
    vorticity_rms = np.sqrt(np.mean(np.square(vorticity_samples), axis=0))
    window = t >= period
    wave = radiated_wave(np.array(gauge_t), np.array(gauge_eta), omega, period, DEPTH)
    wave_damping = 2 * RHO0 * G * wave["amplitude"] ** 2 * wave["group_speed"] / (omega * amplitude) ** 2
    if pitch is None:
        load = force[window, 1] - mass * G
    else:
        load = body.recorder.arrays()["fluid_moment"][window, 1]
    coef = fit_sin_cos(t[window], load, omega)
    expected_sin = (-stiffness + omega ** 2 * added) * amplitude
    expected_cos = -damping * omega * amplitude
    sph_added = (coef[0] / amplitude + stiffness) / omega ** 2
    sph_damping = -coef[1] / (omega * amplitude)
    tag = "33" if pitch is None else "55"
    result = {"omega": omega, "alpha": alpha, "dx": dx, "periods": periods, "tank_length": length,
              "h_factor": params.h_factor, "slip": slip, "shifting": shifting, "delta": delta, "mode": dof,
              "amplitude": amplitude, f"bem_A{tag}": added, f"bem_B{tag}": damping, f"C{tag}": stiffness,
              f"sph_A{tag}": float(sph_added), f"sph_B{tag}": float(sph_damping), "fit_sin": float(coef[0]),
              "fit_cos": float(coef[1]), "expected_sin": expected_sin, "expected_cos": expected_cos,
              "gauge_offsets": list(GAUGE_OFFSETS), "gauge_amplitudes": wave["amplitudes"],
              "wave_window_s": wave["window"], f"wave_B{tag}": float(wave_damping),
              "bilge_vorticity_rms": [float(v) for v in vorticity_rms[:2]],
              "background_vorticity_rms": float(vorticity_rms[2]),
              "particles": int(particles.n), "steps": int(solver.n_steps), "wall_seconds": wall}
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    print(f"omega {omega}: A{tag} SPH {sph_added:.4g} vs bem2d {added:.4g} ({100 * (sph_added / added - 1):+.1f} %); "
          f"B{tag} SPH {sph_damping:.4g} vs bem2d {damping:.4g} ({100 * (sph_damping / damping - 1):+.1f} %); "
          f"in-phase fit {coef[0]:.4g} vs {expected_sin:.4g}; radiated-wave B{tag} {wave_damping:.4g} "
          f"({100 * (wave_damping / damping - 1):+.1f} %); vorticity rms at the bilges "
          f"{vorticity_rms[0]:.3g} / {vorticity_rms[1]:.3g} 1/s, away {vorticity_rms[2]:.3g} 1/s; "
          f"{particles.n} particles, {solver.n_steps} steps, {wall:.0f} s")
    return result


if __name__ == "__main__":
    (dx, h_factor, suffix), argv = options(sys.argv[1:])
    slip, slip_suffix, argv = slip_option(argv)
    suffix += slip_suffix
    pitch_amplitude, pitch_suffix, argv = float_option(argv, "--pitch", "pitch", None)
    periods, periods_suffix, argv = float_option(argv, "--periods", "T", 3.0)
    length, length_suffix, argv = float_option(argv, "--tank-length", "L", 3.0)
    BILGE_RADIUS, bilge_suffix, argv = float_option(argv, "--bilge-radius", "r", 0.0)
    shifting, shifting_suffix, argv = float_option(argv, "--shifting", "shift", 0.0)
    delta, delta_suffix, argv = float_option(argv, "--delta", "delta", 0.1)
    if "--rao-box" in argv:
        argv.remove("--rao-box")
        BEAM, HEIGHT, DRAFT, DEPTH, COG_ABOVE_KEEL = 0.3, 0.16, 0.08, 0.3, 0.05
        suffix += f"_raobox_w{float(argv[0]) if argv else 6.7:g}"
    suffix += pitch_suffix + periods_suffix + length_suffix + bilge_suffix + shifting_suffix + delta_suffix
    values = [float(a) for a in argv[:2]]
    if suffix and len(values) > 1:
        suffix = f"_a{values[1]:g}" + suffix
    main(*values, dx=dx, h_factor=h_factor, slip=slip, out=OUT.with_name(f"body_radiation{suffix}.json"),
         pitch=pitch_amplitude, periods=periods, length=length, shifting=shifting,
         delta=delta)
