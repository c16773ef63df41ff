"""Dam break (collapse of a water column, a = width, height 2a) against Martin & Moyce (1952).

Runs the 2D SPH solver at a/dx = 10, 20, 40 (override with --resolutions), records the surge-front
position Z = x/a against T = t sqrt(2g/a) up to T = 3 (the first two reference lengths of travel), and
writes experiments/results/dam_break.csv and dam_break.png. The reference is Martin & Moyce (1952), figure 3,
n^2 = 2, a = 2.25 in, as digitised in PySPH's examples (fsiwave.sph.tanks.MARTIN_MOYCE_1952).

    python experiments/dam_break.py [--a 0.1] [--resolutions 10 20 40] [--threads 2]
"""

from __future__ import annotations

import argparse
import csv
import os
import time

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.sph import Solver
from fsiwave.sph.tanks import MARTIN_MOYCE_1952, dam_break, surge_front


def run(a: float, n: int, threads: int | None, t_max: float = 3.0, samples: int = 61):
    """Front history (T, Z) of one resolution a/dx = n; returns (T, Z, steps, particles, wall seconds)."""
    parts, prm = dam_break(a, a / n, threads=threads)
    s = Solver(parts, prm)
    scale = np.sqrt(2 * GRAVITY / a)
    T = np.linspace(0.0, t_max, samples)
    Z = np.zeros_like(T)
    t0 = time.perf_counter()
    for k, Tk in enumerate(T):
        s.advance(Tk / scale)
        Z[k] = surge_front(s.particles, a / n) / a
    return T, Z, s.n_steps, parts.n, time.perf_counter() - t0


def best_time_shift(T, Z, ref):
    """Delay dT of the experiment (gate opening) that best matches Z_sim(T - dT) to the reference, and the
    largest relative error left; reported for information only, the comparison above uses dT = 0."""
    shifts = np.linspace(0.0, 0.6, 601)
    errs = [np.abs(np.interp(ref[:, 0] - d, T, Z) / ref[:, 1] - 1).max() for d in shifts]
    k = int(np.argmin(errs))
    return shifts[k], errs[k]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", type=float, default=0.1, help="column width a (m); height 2a")
    ap.add_argument("--resolutions", type=int, nargs="+", default=[10, 20, 40], help="a/dx values")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    ref = MARTIN_MOYCE_1952[MARTIN_MOYCE_1952[:, 1] <= 3.05]
    rows, curves = [], {}
    for n in args.resolutions:
        T, Z, steps, npart, wall = run(args.a, n, args.threads)
        curves[n] = (T, Z)
        Zi = np.interp(ref[:, 0], T, Z)
        err = (Zi - ref[:, 1]) / ref[:, 1]
        print(f"a/dx = {n:3d}: {npart} particles, {steps} steps, {wall:.1f} s; Z at the reference T: "
              f"{np.round(Zi, 3).tolist()} vs {ref[:, 1].tolist()}; relative error {np.round(err, 3).tolist()}")
        shift, err_shift = best_time_shift(T, Z, ref)
        slope_sim = (np.interp(ref[-1, 0], T, Z) - np.interp(ref[1, 0], T, Z)) / (ref[-1, 0] - ref[1, 0])
        slope_ref = (ref[-1, 1] - ref[1, 1]) / (ref[-1, 0] - ref[1, 0])
        print(f"           front speed dZ/dT over T = {ref[1, 0]}..{ref[-1, 0]}: {slope_sim:.3f} vs {slope_ref:.3f}; "
              f"with the experiment delayed by dT = {shift:.3f} the largest relative error is {err_shift:.3f}")
        for Tk, Zk in zip(T, Z):
            rows.append(dict(a_over_dx=n, T=f"{Tk:.4f}", Z=f"{Zk:.5f}"))
    with open(os.path.join(args.out, "dam_break.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["a_over_dx", "T", "Z"])
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "dam_break_errors.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["a_over_dx"] + [f"T={t:.3f}" for t in ref[:, 0]] + ["max_abs_rel_error"])
        for n, (T, Z) in curves.items():
            err = (np.interp(ref[:, 0], T, Z) - ref[:, 1]) / ref[:, 1]
            w.writerow([n] + [f"{e:.4f}" for e in err] + [f"{np.abs(err).max():.4f}"])
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(5, 4))
        for n, (T, Z) in curves.items():
            ax.plot(T, Z, label=f"SPH a/dx = {n}")
        ax.plot(MARTIN_MOYCE_1952[:, 0], MARTIN_MOYCE_1952[:, 1], "ko", label="Martin & Moyce 1952")
        ax.set_xlim(0, 3.2)
        ax.set_ylim(0.9, 4.0)
        ax.set_xlabel("T = t sqrt(2g/a)")
        ax.set_ylabel("Z = x/a")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "dam_break.png"), dpi=120)
    except ImportError:
        pass
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
