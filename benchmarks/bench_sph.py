"""Throughput of the SPH solver: particle-steps per second for still-water tanks (not a timed test).

2D tanks of about 5k, 20k and 80k particles and 3D tanks (periodic across) of about 20k and 100k, each on
1 and 2 threads (numba.set_num_threads). Everything in a step is included (kicks, drift, neighbour
maintenance, continuity, walls, momentum). Prints a Markdown table and writes a CSV to benchmarks/results/.
The machine load (os.getloadavg) is recorded before and after every case: other jobs share the cores,
so the CPU time of the process is reported too (particle-steps per CPU-second: with idle cores and perfect
scaling, the wall-clock rate on k threads is k times this).

    python benchmarks/bench_sph.py [--seconds 4] [--cases 2d-5k 2d-20k ...] [--threads 1 2]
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

from fsiwave.sph import Solver
from fsiwave.sph.tanks import still_water_tank

DX = 0.01
CASES = {
    # name: (dim, n) with depth = n dx; 2D: length 2 n dx -> N ~ 2 n^2; 3D: length 2n, width n/2 -> N ~ n^3
    "2d-5k": (2, 50),
    "2d-20k": (2, 100),
    "2d-80k": (2, 200),
    "3d-20k": (3, 27),
    "3d-100k": (3, 46),
}


def build(dim, n, threads):
    depth = n * DX
    if dim == 2:
        return still_water_tank(2, length=2 * depth, depth=depth, dx=DX, threads=threads)
    width = max(round(n / 2), 11) * DX
    return still_water_tank(3, length=2 * depth, depth=depth, width=width, dx=DX, threads=threads)


def solver_bytes(s: Solver) -> int:
    total = 0
    for v in vars(s).values():
        if isinstance(v, np.ndarray):
            total += v.nbytes
    for v in vars(s.nbl).values():
        if isinstance(v, np.ndarray):
            total += v.nbytes
    return total


def measure(name, threads, seconds):
    dim, n = CASES[name]
    parts, prm = build(dim, n, threads)
    s = Solver(parts, prm)
    for _ in range(3):  # warm up (compiled code is cached on disk)
        s.step()
    load0 = os.getloadavg()[0]
    builds0 = s.nbl.n_builds
    steps = 0
    c0 = time.process_time()
    t0 = time.perf_counter()
    while True:
        s.step()
        steps += 1
        el = time.perf_counter() - t0
        if el > seconds and steps >= 5:
            break
    cpu = time.process_time() - c0
    load1 = os.getloadavg()[0]
    t_rb = time.perf_counter()
    for _ in range(3):
        s._rebuild()  # a forced neighbour-list rebuild (sort + lists), for flows that trigger them often
    rebuild_us = 1e6 * (time.perf_counter() - t_rb) / 3
    nb = s.nbl
    fluid = parts.kind == 0
    entries = float(np.diff(nb.nb_start)[s.kind == 0].mean())
    # neighbours inside the kernel support (what the physics uses), on the fluid
    within = 4.0 / 3.0 * math.pi if dim == 3 else math.pi
    support_ratio = (prm.support / prm.cutoff) ** dim
    return dict(case=name, dim=dim, particles=parts.n, fluid=int(fluid.sum()), threads=threads, steps=steps,
                seconds=round(el, 3), particle_steps_per_s=round(parts.n * steps / el),
                particle_steps_per_cpu_s=round(parts.n * steps / cpu),
                us_per_step=round(1e6 * el / steps, 1), list_entries_per_fluid=round(entries, 1),
                neighbours_in_support_est=round(entries * support_ratio, 1),
                rebuilds=s.nbl.n_builds - builds0 - 3, rebuild_us=round(rebuild_us), bytes_per_particle=round(solver_bytes(s) / parts.n),
                load_before=round(load0, 2), load_after=round(load1, 2))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--seconds", type=float, default=4.0, help="timed seconds per case")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
    args = ap.parse_args(argv)
    rows = []
    for name in args.cases:
        for th in args.threads:
            r = measure(name, th, args.seconds)
            rows.append(r)
            print(f"{name:8s} threads={th}: {r['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s "
                  f"({r['particles']} particles, load {r['load_before']}->{r['load_after']})", flush=True)
    cols = ["case", "particles", "threads", "particle_steps_per_s", "particle_steps_per_cpu_s", "us_per_step", "list_entries_per_fluid",
            "neighbours_in_support_est", "rebuilds", "rebuild_us", "steps", "bytes_per_particle", "load_before", "load_after"]
    print()
    print(f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, numba "
          f"{numba.__version__} ({numba.threading_layer()} threads), {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC")
    print()
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        print("| " + " | ".join(str(r[c]) for c in cols) + " |")
    os.makedirs(args.out, exist_ok=True)
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M")
    for path in (os.path.join(args.out, f"bench_sph_{stamp}.csv"), os.path.join(args.out, "bench_sph_latest.csv")):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
