"""Shared helpers of the paddle-tank experiments: scene text, one run, amplitude records and fits.

Every experiment builds a 2D paddle tank from TOML text (the same keys as ``fsiwave tank --config``),
runs it single-threaded (``sph.threads = 1``: on a small shared machine one thread per run is faster
than two threads fighting over busy cores), writes the run file (HDF5, with the fitted amplitude and
phase per probe under ``/probes``) to ``experiments/results/`` and returns the result with its wall time.
"""

from __future__ import annotations

import csv
import math
import pathlib
import time

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation

RESULTS = pathlib.Path(__file__).resolve().parent / "results"


def paddle_toml(paddle="piston", depth=0.24, wavelength=1.0, amplitude=0.02, dx=0.01, length=3.0,
                absorber="damping", absorber_length=0.0, slope=0.1, strength=0.0, periods=7.0, ramp=1.5,
                fit=2.0, probes=(), hinge=0.0, alpha=0.01, out="run.h5", h_factor=None) -> str:
    """TOML text of a 2D paddle tank (SI units; see docs/paddle.md for the keys); ``h_factor`` None keeps
    the library's smoothing length."""
    probes = ", ".join(f"{x:.6g}" for x in probes)
    smoothing = "" if h_factor is None else f"\nh_factor = {h_factor!r}"
    return f"""
[tank]
kind = "paddle"
dim = 2
depth = {depth!r}
length = {length!r}
[wave]
wavelength = {wavelength!r}
amplitude = {amplitude!r}
ramp_periods = {ramp!r}
[sph]
dx = {dx!r}
alpha = {alpha!r}{smoothing}
threads = 1
[paddle]
type = "{paddle}"
hinge_height = {hinge!r}
[beach]
type = "{absorber}"
length = {absorber_length!r}
slope = {slope!r}
strength = {strength!r}
[run]
periods = {periods!r}
[output]
file = "{out}"
probes_x = [{probes}]
fit_periods = {fit!r}
"""


def run_text(text: str, name: str | None = None, write: bool = True, resume: bool = False):
    """Build and run the scene of TOML ``text``; the run file goes to results/<name>.h5. Returns
    (scene, result, wall seconds). ``resume``: continue from results/<name>.checkpoint.h5 where an
    interrupted run (Ctrl-C or SIGINT) left one (``run.restart``)."""
    checkpoint = RESULTS / f"{name}.checkpoint.h5" if name else None
    restart = [f"run.restart='{checkpoint.as_posix()}'"] if resume and checkpoint and checkpoint.exists() else []
    config = load_config(text=text, overrides=restart)
    scene = build_scene(config)
    start = time.perf_counter()
    out = RESULTS / f"{name}.h5" if (write and name) else None
    result = Simulation(scene, out_path=out, progress=False, write=out is not None).run()
    return scene, result, time.perf_counter() - start


def write_rows(path, rows, fields=None):
    """Write a list of dicts as a CSV file with a header (columns ``fields``, default the first row's keys)."""
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(fields or rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def decay_fit(x, amplitude, x_min, x_max):
    """Least-squares fit a(x) = a0 exp(-delta x) over x_min <= x <= x_max: (a0 m, delta 1/m)."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    sel = (x >= x_min) & (x <= x_max) & np.isfinite(a) & (a > 0)
    slope, intercept = np.polyfit(x[sel], np.log(a[sel]), 1)
    return float(math.exp(intercept)), float(-slope)


def dispersion_depth_for(kh: float, wavelength: float, dx: float) -> float:
    """The depth (m) nearest to kh/k that is a whole number of spacings dx."""
    h = kh * wavelength / (2 * math.pi)
    return max(4, round(h / dx)) * dx
