"""Dam break (collapse of a water column of width a and height 2a) against Martin & Moyce (1952), at the
library's SPHParams defaults.

The 2D solver at a = 0.1 m and a/dx = 10, 20, 40 (``--dx`` for other spacings): the surge-front position
Z = x/a against T = t √(2g/a) up to T = 3 (the first two reference lengths of travel), its relative error at
the reference points (Martin & Moyce 1952, figure 3, n² = 2, a = 2.25 in, as digitised in PySPH's examples:
``fsiwave.sph.tanks.MARTIN_MOYCE_1952``), the front speed, and (for information only) the delay of the
experiment's gate opening that would align the curves best. Draws ``dam_break.png``.

Rows are stamped with the TOML text of the column and the run's ``SPHParams``. Smoke: a/dx = 5 to T = 1.
"""

from __future__ import annotations

import time

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.sph import Solver
from fsiwave.sph.tanks import MARTIN_MOYCE_1952, dam_break, surge_front
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

A = 0.1
RESOLUTIONS = (10, 20, 40)
"""a / dx of the full runs."""
REFERENCE = MARTIN_MOYCE_1952[MARTIN_MOYCE_1952[:, 1] <= 3.05]
"""The reference points (T, Z) up to two lengths of travel."""


def front_history(a: float, dx: float, t_max: float = 3.0, samples: int = 61):
    """Front history of the column of width ``a`` (m) at spacing ``dx`` (m) up to T = ``t_max``: (T, Z,
    steps, particles, params, wall s)."""
    parts, params = dam_break(a, dx)
    solver = Solver(parts, params)
    scale = np.sqrt(2 * GRAVITY / a)
    T = np.linspace(0.0, t_max, samples)
    Z = np.zeros_like(T)
    start = time.perf_counter()
    for k, Tk in enumerate(T):
        solver.advance(Tk / scale)
        Z[k] = surge_front(solver.particles, dx) / a
    return T, Z, solver.n_steps, parts.n, params, time.perf_counter() - start


def best_time_shift(T, Z, ref):
    """The delay dT of the experiment (gate opening) that best matches Z_sim(T - dT) to the reference
    ``ref`` (T, Z), and the largest relative error left: (dT, error)."""
    shifts = np.linspace(0.0, 0.6, 601)
    errs = [np.abs(np.interp(ref[:, 0] - d, T, Z) / ref[:, 1] - 1).max() for d in shifts]
    k = int(np.argmin(errs))
    return float(shifts[k]), float(errs[k])


def row(dx: float, t_max: float = 3.0, samples: int = 61) -> dict:
    """The stamped row of one spacing ``dx`` (m)."""
    T, Z, steps, particles, params, wall = front_history(A, dx, t_max, samples)
    ref = REFERENCE[REFERENCE[:, 0] <= t_max]
    err = np.interp(ref[:, 0], T, Z) / ref[:, 1] - 1
    shift, err_shift = best_time_shift(T, Z, ref)
    out = {"a_over_dx": round(A / dx, 6), "dx": dx, "T": T.round(4).tolist(), "Z": Z.round(5).tolist(),
           "reference_T": ref[:, 0].tolist(), "reference_Z": ref[:, 1].tolist(), "relative_error": err.round(4).tolist(),
           "max_abs_relative_error": float(np.abs(err).max()), "best_gate_delay_T": shift,
           "max_abs_relative_error_delayed": err_shift, "particles": int(particles), "steps": int(steps),
           "wall_s": round(wall, 1)}
    if len(ref) > 2:
        span = ref[-1, 0] - ref[1, 0]
        out["front_speed_dZ_dT"] = float((np.interp(ref[-1, 0], T, Z) - np.interp(ref[1, 0], T, Z)) / span)
        out["front_speed_reference"] = float((ref[-1, 1] - ref[1, 1]) / span)
    config = tables_toml(case={"name": "dam break", "a": A, "height": 2 * A, "tank_length": 5 * A, "T_max": t_max},
                             sph=params)
    return runner.stamp(out, config)


def plot(rows, path) -> None:
    """Front position against time of ``rows`` with the reference points, written to ``path``."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5, 4))
    ax = fig.subplots()
    for r in rows:
        ax.plot(r["T"], r["Z"], label=f"SPH a/dx = {r['a_over_dx']:g}")
    ax.plot(MARTIN_MOYCE_1952[:, 0], MARTIN_MOYCE_1952[:, 1], "ko", label="Martin & Moyce 1952")
    ax.set_xlim(0, 3.2)
    ax.set_ylim(0.9, 4.0)
    ax.set_xlabel("T = t √(2g/a)")
    ax.set_ylabel("Z = x/a")
    ax.legend()
    stamp = rows[0]["provenance"]
    ax.set_title(f"dam break: fsiwave {stamp['version']}, commit {stamp['commit'][:12]}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def run(args):
    """The column at a/dx = 10, 20, 40 or each of ``--dx`` (smoke: a/dx = 5 to T = 1); draws ``dam_break.png``."""
    rows = []
    for dx in ((A / 5,) if args.smoke else args.dx or tuple(A / n for n in RESOLUTIONS)):
        rows.append(row(dx, *((1.0, 11) if args.smoke else (3.0, 61))))
        yield rows[-1]
    plot(rows, args.out / f"dam_break{'_smoke' if args.smoke else ''}.png")
