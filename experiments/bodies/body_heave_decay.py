"""Heave free decay of a 2D box released 20 % of its draft too deep, against linear theory.

Box 0.32 m x 0.2 m, draft 0.1 m, G at mid-height, heave free (pitch held), in a periodic still tank 6 m long
(the start-up waves come back round a 3 m tank after 1.3 s and corrupt the second cycle) and 0.4 m deep,
2.5 s, at dx = 20 and 10 mm. Linear estimate: the natural frequency of ω² (m + A33(ω)) = C33 and the damped
decay period from the complex root of −ω²(m + A33) − iωB33 + C33 = 0, A33 and B33 of the same section in the
same depth from ``fsiwave.theory.bem2d`` (``fsiwave.studies.heave_decay``); and the linear time-domain
decay from the Cummins equation with the same coefficients, whose zero crossings and half-cycle extremes
the SPH ones are set beside. Target: SPH period (first two cycles) within 5 % of the damped period.
"""

from __future__ import annotations

import time
from typing import Iterator

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

BEAM, HEIGHT, DRAFT, DEPTH, LENGTH = 0.32, 0.2, 0.1, 0.4, 6.0
OFFSET = -0.2 * DRAFT


def cummins_decay(offset: float, t_end: float, dt: float = 1e-3, omegas=None):
    """Linear potential-flow free decay of the box from the Cummins equation with bem2d coefficients.

    (m + A∞) ẍ + ∫ K(t − τ) ẋ(τ) dτ + C x = 0, K(t) = (2/π) ∫ B33(ω) cos(ωt) dω, x(0) = ``offset`` (m),
    released from rest; A∞ is A33 at the highest frequency of the grid ``omegas`` (rad/s). Returns (t s,
    x m, A∞ / m)."""
    from fsiwave.theory.bem2d import rectangle, section_rao

    mass = WATER_DENSITY * BEAM * DRAFT
    stiffness = WATER_DENSITY * GRAVITY * BEAM
    omegas = np.concatenate([np.linspace(0.3, 12.0, 40), np.linspace(12.5, 30.0, 15)]) if omegas is None else omegas
    r = section_rao(rectangle(BEAM, DRAFT), omegas, DEPTH, mass, (0.0, 0.0), mass * (BEAM ** 2 + HEIGHT ** 2) / 12)
    a33, b33 = r.added_mass[:, 1, 1], r.damping[:, 1, 1]
    a_inf = float(a33[-1])
    times = np.arange(0.0, t_end + dt, dt)
    kernel = (2 / np.pi) * np.trapezoid(b33[None, :] * np.cos(np.outer(times, omegas)), omegas, axis=1)
    x, v = np.zeros_like(times), np.zeros_like(times)
    x[0] = offset
    for n in range(len(times) - 1):
        memory = np.trapezoid(kernel[:n + 1][::-1] * v[:n + 1], dx=dt) if n else 0.0
        v[n + 1] = v[n] + dt * (-stiffness * x[n] - memory) / (mass + a_inf)
        x[n + 1] = x[n] + dt * v[n + 1]
    return times, x, a_inf / mass


def _half_cycle_peaks(t, y, crossings) -> list:
    return [float(np.max(np.abs(y[(t >= a) & (t < b)]))) for a, b in zip(crossings[:-1], crossings[1:])]


def heave_decay(dx: float, t_end: float, reference: dict, cummins) -> dict:
    """Release the box at spacing ``dx`` (m) and run it for ``t_end`` (s); its decay period and extremes
    beside the linear ``reference`` (:func:`fsiwave.studies.heave_decay.heave_decay_estimate`) and the
    ``cummins`` (t, x) decay."""
    from fsiwave.analysis.harmonics import zero_crossing_period
    from fsiwave.scenes.body_tanks import box_polygon, still_tank
    from fsiwave.simulation import run_body

    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=dx, length=LENGTH, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, HEIGHT / 2), dofs=("heave",), heave_offset=OFFSET)
    start = time.perf_counter()
    t, motion, _, solver = run_body(particles, params, body, t_end, every=5)
    wall = time.perf_counter() - start
    y = motion[:, 1] - body.hydrostatics.cog_position[1]
    period, crossings = zero_crossing_period(t, y)
    early = crossings[:5]
    period_early = 2.0 * float(np.mean(np.diff(early))) if len(early) >= 3 else None
    t_lin, x_lin = cummins
    _, lin_crossings = zero_crossing_period(t_lin, x_lin)
    row = {"dx": dx, "t_end": t_end, "tank_length": LENGTH, "initial_offset": OFFSET,
           "period_first_two_cycles_s": period_early,
           "period_all_crossings_s": None if np.isnan(period) else float(period),
           "error_vs_damped": period_early / reference["period_d"] - 1 if period_early else None,
           "error_vs_undamped": period_early / reference["period_n"] - 1 if period_early else None,
           "crossings_s": crossings.tolist(), "half_cycle_peaks_m": _half_cycle_peaks(t, y, crossings),
           "cummins_crossings_s": lin_crossings[lin_crossings <= t_end].tolist(),
           "cummins_half_cycle_peaks_m": _half_cycle_peaks(t_lin, x_lin, lin_crossings),
           "reference": reference, "particles": int(particles.n), "steps": int(solver.n_steps),
           "wall_s": round(wall, 1), "heave_series": [[round(float(a), 4), float(b)] for a, b in zip(t[::4], y[::4])]}
    config = tables_toml(tank={"kind": "periodic still tank (body_tanks.still_tank)", "length": LENGTH,
                                           "depth": DEPTH},
                             body={"shape": "box", "beam": BEAM, "height": HEIGHT, "draft": DRAFT,
                                   "cog": [0.0, HEIGHT / 2], "dofs": ["heave"], "heave_offset": OFFSET},
                             run={"seconds": t_end}, sph=params)
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per spacing (smoke: 50 mm for 0.2 s, a coarse frequency grid for the Cummins kernel)."""
    from fsiwave.studies.heave_decay import heave_decay_estimate

    t_end = 0.2 if args.smoke else 2.5
    reference = heave_decay_estimate(BEAM, DRAFT, HEIGHT, DEPTH)
    t_lin, x_lin, a_inf = cummins_decay(OFFSET, t_end, omegas=np.linspace(0.5, 12.0, 6) if args.smoke else None)
    reference["added_mass_inf_ratio"] = a_inf
    for dx in (0.05,) if args.smoke else args.dx or (0.02, 0.01):
        yield heave_decay(dx, t_end, reference, (t_lin, x_lin))
