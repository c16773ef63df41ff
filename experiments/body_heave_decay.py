"""Full check: heave free decay of a 2D box released 20 % too deep, against linear theory.

Box 0.32 m x 0.2 m, draft 0.1 m, G at mid-height, heave free (pitch held), periodic tank 3.0 m
long (radiated waves return after about 3 s) and 0.4 m deep, dx = 0.02 m.  Linear estimate: the
natural frequency of ω² (m + A33(ω)) = C33 with the added mass A33 and damping B33 of the same
section in the same depth from the 2D Rankine-panel solver fsiwave.theory.bem2d (checked there
against published rectangle data), and the damped free-decay period from the complex root of
-ω²(m + A33) - iωB33 + C33 = 0.  Target: SPH period within 5 % of the linear estimate, amplitude
decaying.  Writes experiments/results/body_heave_decay*.json.
At the library's numerical defaults (a no-slip bed, a free-slip hull); ``--slip`` sets both alike.
Usage: python experiments/body_heave_decay.py [--dx DX] [--h-factor H] [--slip no-slip|free-slip]
[t_end [alpha [tank_length]]]
"""

import json
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fsiwave.constants import GRAVITY as G, WATER_DENSITY as RHO0  # noqa: E402
from fsiwave.scenes.body_tanks import box_polygon, still_tank  # noqa: E402
from fsiwave.simulation import run_body as run  # noqa: E402
from fsiwave.analysis.harmonics import zero_crossing_period as measured_period  # noqa: E402
from fsiwave.studies.heave_decay import heave_decay_estimate  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_heave_decay.json"
BEAM, HEIGHT, DRAFT, DEPTH = 0.32, 0.2, 0.1, 0.4


def linear_estimate():
    """Undamped natural period, damped decay period and damping ratio of this box from bem2d's coefficients."""
    return heave_decay_estimate(BEAM, DRAFT, HEIGHT, DEPTH)


def linear_time_domain(offset, t_end, dt=1e-3, omegas=None):
    """Linear potential-flow free decay from the Cummins equation with bem2d coefficients.

    (m + A∞) ẍ + ∫ K(t - τ) ẋ(τ) dτ + C x = 0, K(t) = (2/π) ∫ B33(ω) cos(ωt) dω, x(0) = ``offset``
    (m), released from rest; A∞ is A33 at the highest frequency of the grid.  Returns (t, x).
    """
    from fsiwave.theory.bem2d import rectangle, section_rao

    poly = rectangle(BEAM, DRAFT)
    mass = RHO0 * BEAM * DRAFT
    stiffness = RHO0 * G * BEAM
    inertia = mass * (BEAM ** 2 + HEIGHT ** 2) / 12
    omegas = np.concatenate([np.linspace(0.3, 12.0, 40), np.linspace(12.5, 30.0, 15)]) if omegas is None else omegas
    r = section_rao(poly, omegas, DEPTH, mass, (0.0, 0.0), inertia)
    a33 = r.added_mass[:, 1, 1]
    b33 = r.damping[:, 1, 1]
    a_inf = float(a33[-1])
    times = np.arange(0.0, t_end + dt, dt)
    kernel = (2 / np.pi) * np.trapezoid(b33[None, :] * np.cos(np.outer(times, omegas)), omegas, axis=1)
    x = np.zeros_like(times)
    v = np.zeros_like(times)
    x[0] = offset
    total = mass + a_inf
    for n in range(len(times) - 1):
        memory = np.trapezoid(kernel[:n + 1][::-1] * v[:n + 1], dx=dt) if n else 0.0
        acc = (-stiffness * x[n] - memory) / total
        v[n + 1] = v[n] + dt * acc
        x[n + 1] = x[n] + dt * v[n + 1]
    return times, x, a_inf / mass


def main(t_end=2.5, alpha=None, length=3.0, dx=0.02, h_factor=None, suffix="", slip=None):
    ref = linear_estimate()
    offset = -0.2 * DRAFT
    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=dx, length=length, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, HEIGHT / 2), dofs=("heave",), heave_offset=offset,
                                         alpha=alpha, h_factor=h_factor,
                                         **({} if slip is None else {"slip": slip, "body_slip": slip}))
    start = time.time()
    t, motion, force, solver = run(particles, params, body, t_end, every=5)
    wall = time.time() - start
    y = motion[:, 1] - body.hydrostatics.cog_position[1]
    period, crossings = measured_period(t, y)
    first_periods = crossings[:5]
    period_early = 2.0 * np.mean(np.diff(first_periods)) if len(first_periods) >= 3 else float("nan")
    peaks = [float(np.max(np.abs(y[(t >= a) & (t < b)]))) for a, b in zip(crossings[:-1], crossings[1:])]
    t_lin, x_lin, a_inf_ratio = linear_time_domain(offset, t_end)
    lin_period, lin_crossings = measured_period(t_lin, x_lin)
    lin_peaks = [float(np.max(np.abs(x_lin[(t_lin >= a) & (t_lin < b)])))
                 for a, b in zip(lin_crossings[:-1], lin_crossings[1:])]
    ref["cummins_crossings"] = lin_crossings.tolist()
    ref["cummins_half_cycle_peaks"] = lin_peaks
    ref["added_mass_inf_ratio"] = a_inf_ratio
    result = {"reference": ref, "t_end": t_end, "alpha": params.alpha, "dx": dx, "h_factor": params.h_factor, "slip": params.slip,
              "body_slip": params.body_slip, "tank_length": length, "particles": int(particles.n),
              "steps": int(solver.n_steps), "wall_seconds": wall, "initial_offset": offset,
              "period_sph_all_crossings": float(period), "period_sph_first_two": float(period_early),
              "crossings": crossings.tolist(), "half_cycle_peaks": peaks,
              "error_vs_damped": float(period_early / ref["period_d"] - 1),
              "error_vs_undamped": float(period_early / ref["period_n"] - 1),
              "heave_series": [[float(a), float(b)] for a, b in zip(t[::4], y[::4])]}
    OUT.parent.mkdir(exist_ok=True)
    out = OUT if alpha is None and length == 3.0 else OUT.with_name(f"body_heave_decay_a{params.alpha:g}_L{length:g}.json")
    if suffix:
        out = out.with_name(out.stem + suffix + ".json")
    out.write_text(json.dumps(result, indent=1))
    print(f"linear: T_n = {ref['period_n']:.4f} s (A33/m = {ref['added_mass_ratio_n']:.3f}), damped T_d = "
          f"{ref['period_d']:.4f} s (zeta = {ref['zeta']:.3f})")
    print(f"SPH: period (first two cycles) {period_early:.4f} s -> {100 * result['error_vs_damped']:+.2f} % vs T_d, "
          f"{100 * result['error_vs_undamped']:+.2f} % vs T_n; half-cycle peaks {np.round(peaks, 5).tolist()}")
    print(f"linear time domain (Cummins): zero crossings {np.round(lin_crossings[:4], 3).tolist()} s, half-cycle peaks "
          f"{np.round(lin_peaks[:3], 5).tolist()} m; SPH crossings {np.round(crossings[:4], 3).tolist()} s")
    print(f"{particles.n} particles, {solver.n_steps} steps, {wall:.0f} s")
    return result


if __name__ == "__main__":
    from cli_options import options, slip_option

    (dx, h_factor, suffix), args = options(sys.argv[1:])
    slip, slip_suffix, args = slip_option(args)
    slip = slip if slip_suffix else None
    main(*(float(a) for a in args[:3]), dx=dx, h_factor=h_factor, suffix=suffix + slip_suffix, slip=slip)
