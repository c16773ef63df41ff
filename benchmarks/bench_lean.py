"""The engine's step against a lean continuity-plus-momentum kernel on the same neighbour lists (not a test).

The lean step is what any weakly-compressible SPH step must do at least: one loop over the Verlet lists
for the continuity equation (velocity divergence, linear EOS) and one for the momentum equation (pressure
gradient and gravity) with the kick and drift folded in; no density diffusion, no wall extrapolation, no
artificial viscosity, no neighbour-list maintenance. It runs on the engine's own lists (same smoothing
length, same skin: equal neighbour count) and the engine's kernel law, compiled with the same flags
(``fsiwave.sph.jit``). The ratio engine / lean says what the rest of the physics and the bookkeeping cost.
Prints a Markdown table and writes a CSV to benchmarks/results/.

    python benchmarks/bench_lean.py [--cases 2d-20k 3d-20k] [--threads 1 2] [--seconds 4] [--h-factor 1.3 2]
"""

from __future__ import annotations

import argparse
import csv
import datetime
import math
import os
import platform
import time

import numba
import numpy as np

from fsiwave.io.provenance import git_commit
from fsiwave.sph import Solver
from fsiwave.sph.jit import jit
from fsiwave.sph.kernels import kernel_f, kernel_sigma
from fsiwave.sph.neighbours import min_image
from fsiwave.sph.state import FLUID
from fsiwave.sph.tanks import still_water_tank

DX = 0.01
CASES = {"2d-20k": (2, 100), "3d-20k": (3, 27), "3d-100k": (3, 46)}
"""name: (dim, n) with depth n dx, length 2 n dx (and width n/2 dx in 3D), as in bench_sph.py."""


@jit(parallel=True)
def lean_continuity(x, v, rho, p, m, kind, nb_start, nb_list, period, h, kern, dim, dt, c0, rho0):
    """rho += dt rho_i sum_j m_j/rho_j (v_i - v_j).grad W, then p = c0^2 (rho - rho0), over the Verlet lists."""
    sig = kernel_sigma(kern, dim, h) / (h * h)
    inv_h = 1.0 / h
    for i in numba.prange(x.shape[0]):
        if kind[i] != FLUID:
            continue
        acc = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            r0 = min_image(x[i, 0] - x[j, 0], period[0])
            r1 = x[i, 1] - x[j, 1]
            r2 = min_image(x[i, 2] - x[j, 2], period[2])
            f = sig * kernel_f(math.sqrt(r0 * r0 + r1 * r1 + r2 * r2) * inv_h, kern) * m[j] / rho[j]
            acc += f * ((v[i, 0] - v[j, 0]) * r0 + (v[i, 1] - v[j, 1]) * r1 + (v[i, 2] - v[j, 2]) * r2)
        rho[i] += dt * rho[i] * acc
        p[i] = c0 * c0 * (rho[i] - rho0)


@jit(parallel=True)
def lean_momentum(x, v, rho, p, m, kind, nb_start, nb_list, period, h, kern, dim, dt, g):
    """a = -sum_j m_j (p_i + p_j)/(rho_i rho_j) grad W + g, then v += dt a and x += dt v (fluid)."""
    sig = kernel_sigma(kern, dim, h) / (h * h)
    inv_h = 1.0 / h
    for i in numba.prange(x.shape[0]):
        if kind[i] != FLUID:
            continue
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            r0 = min_image(x[i, 0] - x[j, 0], period[0])
            r1 = x[i, 1] - x[j, 1]
            r2 = min_image(x[i, 2] - x[j, 2], period[2])
            f = sig * kernel_f(math.sqrt(r0 * r0 + r1 * r1 + r2 * r2) * inv_h, kern)
            c = -m[j] * (p[i] + p[j]) / (rho[i] * rho[j]) * f
            a0 += c * r0
            a1 += c * r1
            a2 += c * r2
        v[i, 0] += dt * a0
        v[i, 1] += dt * (a1 - g)
        v[i, 2] += dt * a2
        for d in range(dim):
            x[i, d] += dt * v[i, d]


def _timed(step, seconds):
    """Steps of ``step()`` run for at least ``seconds`` (and 5 steps): (steps, wall s, CPU s)."""
    steps, c0, t0 = 0, time.process_time(), time.perf_counter()
    while True:
        step()
        steps += 1
        wall = time.perf_counter() - t0
        if wall > seconds and steps >= 5:
            return steps, wall, time.process_time() - c0


def measure(name, threads, seconds, h_factor=None):
    """Particle-steps per second of the engine and of the lean step on the tank of case ``name`` at
    h = ``h_factor`` dx (None: the library's default)."""
    dim, n = CASES[name]
    depth = n * DX
    extra = {} if dim == 2 else {"width": max(round(n / 2), 11) * DX}
    if h_factor is not None:
        extra["h_factor"] = h_factor
    parts, prm = still_water_tank(dim, length=2 * depth, depth=depth, dx=DX, threads=threads, **extra)
    solver = Solver(parts, prm)
    numba.set_num_threads(threads)
    for _ in range(3):
        solver.step()
    load0 = os.getloadavg()[0]
    engine = _timed(solver.step, seconds)
    nb, per, h = solver.nbl, solver.grid.period, prm.smoothing_length
    x, v, rho = solver.x.copy(), solver.v.copy(), solver.rho.copy()
    p, m, kind = np.zeros_like(rho), solver.m.copy(), solver.kind.copy()
    kern, dt, g = solver._codes[0], solver.stable_dt(), -prm.gravity[1]

    def lean_step():
        lean_continuity(x, v, rho, p, m, kind, nb.nb_start, nb.nb_list, per, h, kern, dim, dt, prm.c0, prm.rho0)
        lean_momentum(x, v, rho, p, m, kind, nb.nb_start, nb.nb_list, per, h, kern, dim, dt, g)

    lean_step()
    lean = _timed(lean_step, seconds)
    rate = {k: parts.n * s / w for k, (s, w, _) in (("engine", engine), ("lean", lean))}
    return dict(case=name, dim=dim, particles=parts.n, h_factor=prm.h_factor, threads=threads,
                list_entries_per_fluid=round(float(np.diff(nb.nb_start)[solver.kind == FLUID].mean()), 1),
                engine_steps=engine[0], engine_particle_steps_per_s=round(rate["engine"]),
                engine_particle_steps_per_cpu_s=round(parts.n * engine[0] / engine[2]),
                lean_steps=lean[0], lean_particle_steps_per_s=round(rate["lean"]),
                lean_particle_steps_per_cpu_s=round(parts.n * lean[0] / lean[2]),
                engine_over_lean=round(rate["engine"] / rate["lean"], 3),
                load_before=round(load0, 2), load_after=round(os.getloadavg()[0], 2))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", default=["2d-20k", "3d-20k"], choices=list(CASES))
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--h-factor", type=float, nargs="+", default=[None],
                    help="smoothing lengths h/dx to measure (default: the library's)")
    args = ap.parse_args(argv)
    rows = [measure(c, t, args.seconds, hf) for hf in args.h_factor for c in args.cases for t in args.threads]
    stamp = datetime.datetime.now().strftime("%Y%m%dT%H%M")
    machine = f"{platform.machine()}, {os.cpu_count()} cores, numba {numba.__version__}, commit {git_commit()}"
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
    os.makedirs(out, exist_ok=True)
    for path in (os.path.join(out, f"bench_lean_{stamp}.csv"), os.path.join(out, "bench_lean_latest.csv")):
        with open(path, "w", newline="") as fh:
            fh.write(f"# {machine}\n")
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    print(f"machine: {machine}\n")
    print("| case | particles | h/dx | threads | list entries | engine p-steps/s | lean p-steps/s | engine/lean | load |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['case']} | {r['particles']} | {r['h_factor']:g} | {r['threads']} | {r['list_entries_per_fluid']} | "
              f"{r['engine_particle_steps_per_s'] / 1e6:.2f} M | {r['lean_particle_steps_per_s'] / 1e6:.2f} M | "
              f"{r['engine_over_lean']:.2f} | {r['load_before']}–{r['load_after']} |")


if __name__ == "__main__":
    main()
