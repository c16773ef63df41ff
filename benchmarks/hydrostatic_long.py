"""Long still-water run (2D, 20 s physical time): drift of the free surface, pressure profile and energy.

Complements the short hydrostatic test: the tank of tests/test_sph_hydrostatic.py (0.4 m long, 0.2 m deep,
dx = 0.01 m) is run for 20 s and, every second, the surface elevation at five gauges, the relative pressure
error on the centre line (>= 3 dx below the surface) and the energy budget are written to
benchmarks/results/hydrostatic_long_<kernel>_<h>.csv and printed.

    python benchmarks/hydrostatic_long.py [--t-end 20] [--h-factor 1.5] [--kernel wendland]
"""

from __future__ import annotations

import argparse
import csv
import os
import time

import numpy as np

from fsiwave.sph import FLUID, Solver
from fsiwave.sph.tanks import still_water_tank


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=20.0)
    ap.add_argument("--h-factor", type=float, default=1.5)
    ap.add_argument("--kernel", default="wendland")
    ap.add_argument("--alpha", type=float, default=0.02)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
    args = ap.parse_args(argv)
    dx, depth, length = 0.01, 0.2, 0.4
    parts, prm = still_water_tank(2, length=length, depth=depth, dx=dx, kernel=args.kernel,
                                  h_factor=args.h_factor, alpha=args.alpha)
    s = Solver(parts, prm)
    e0 = s.energy()["total"]
    y = -np.arange(3 * dx, depth - 2 * dx + 1e-9, dx)
    gauges = np.linspace(0.1, 0.3, 5)
    rows = []
    t0 = time.perf_counter()
    for T in np.arange(1.0, args.t_end + 1e-9, 1.0):
        s.advance(float(T))
        _, p = s.probe(np.c_[np.full(y.size, 0.5 * length), y])
        rel = p / (1000.0 * 9.81 * (-y)) - 1
        eta = s.surface_elevation(gauges) / dx
        P = s.particles
        f = P.kind == FLUID
        e = s.energy()
        row = dict(t=T, max_abs_p_rel_err=float(np.abs(rel).max()), mean_p_rel_err=float(rel.mean()),
                   max_abs_eta_over_dx=float(np.abs(eta).max()), vmax=float(np.abs(P.vel[f]).max()),
                   lowest_fluid_y=float(P.pos[f, 1].min()), energy_change=float(e["total"] - e0),
                   steps=s.n_steps)
        rows.append(row)
        print(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()), flush=True)
    print(f"{s.n_steps} steps, {parts.n} particles, {time.perf_counter() - t0:.1f} s wall")
    os.makedirs(args.out, exist_ok=True)
    name = f"hydrostatic_long_{args.kernel}_{args.h_factor:g}.csv"
    with open(os.path.join(args.out, name), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
