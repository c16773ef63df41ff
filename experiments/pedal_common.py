"""Shared helpers of the pedal-tank experiments: run one scene, fit profiles, write CSV files.

Every experiment writes its PNG and CSV files to ``experiments/results/`` (file names start with
``pedal_``). Runs are kept small enough for a 2-core machine; each CSV row records the wall time.
"""

from __future__ import annotations

import csv
import hashlib
import os
import pickle
import time
from pathlib import Path

import numpy as np

from fsiwave.analysis.harmonics import fit_last_periods
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation

RESULTS = Path(__file__).resolve().parent / "results"
RESULTS.mkdir(exist_ok=True)


PROFILE = ("output.profile_x=0.5", "output.profile_points=16")
"""A column of velocity probes at x = 0.5 m in every standard case, so (c) can reuse the runs of (e)."""


def tank_overrides(depth_over_wavelength, h_over_dx, wavelength=1.0, n_wavelengths=1, periods=8.0, ramp=3.0,
                   fit=4.0, amplitude_steepness=0.01, extra=PROFILE, h_factor=None):
    """--set overrides of a 2D pedal tank of h/λ, h/dx, λ (m), with probes every λ/4 (steepness 2a/λ);
    ``h_factor`` (smoothing length / dx) None keeps the library's."""
    h = depth_over_wavelength * wavelength
    dx = h / h_over_dx
    length = n_wavelengths * wavelength
    probes = [(i + 0.5) * wavelength / 4 for i in range(4 * n_wavelengths)]
    return [f"tank.depth={h!r}", f"tank.length={length!r}", f"wave.wavelength={wavelength!r}",
            f"wave.amplitude={0.5 * amplitude_steepness * wavelength!r}", f"sph.dx={dx!r}",
            f"run.periods={periods!r}", f"wave.ramp_periods={ramp!r}", f"output.fit_periods={fit!r}",
            f"output.probes_x={probes!r}", *extra] + ([] if h_factor is None else [f"sph.h_factor={h_factor!r}"])


CACHE = Path(os.environ.get("FSIWAVE_PEDAL_CACHE", "/tmp/fsiwave_pedal_cache"))
"""Where runs are kept (pickled) so that experiments sharing a case run it once; delete to recompute."""


def run_case(overrides, callbacks=(), cache=True):
    """Build and run a pedal scene from ``--set`` overrides; returns (scene, RunResult, wall seconds).

    With ``cache`` a run with the same overrides made by another experiment is reused (and the callbacks'
    records with it, as ``result.records``), so shared cases are computed once.
    """
    config = load_config(overrides=list(overrides))
    text = repr(list(overrides))
    if not any(o.startswith("wave.bed_lattice=") for o in overrides) and config.wave.bed_lattice != "material":
        text += f"|wave.bed_lattice={config.wave.bed_lattice}"  # runs cached before the option were material
    key = hashlib.sha1(text.encode()).hexdigest()[:16]
    path = CACHE / f"{key}.pkl"
    scene = build_scene(config)
    if cache and path.is_file():
        with open(path, "rb") as f:
            result, wall = pickle.load(f)
        return scene, result, wall
    surface = SurfaceProfile()
    start = time.perf_counter()
    result = Simulation(scene, write=False, progress=False, callbacks=[surface, *callbacks]).run()
    wall = time.perf_counter() - start
    result.records = {"surface_x": surface.x, "surface_eta": surface.eta, "surface_t": surface.t}
    if cache:
        CACHE.mkdir(parents=True, exist_ok=True)
        with open(path, "wb") as f:
            pickle.dump((result, wall), f)
    return scene, result, wall


class SurfaceProfile:
    """Callback recording the surface elevation η(x) along the whole tank at the last sample (m)."""

    def __init__(self, n=120):
        self.n = n
        self.x = None
        self.eta = None
        self.t = None

    def __call__(self, sim, t):
        length = sim.config.tank.length
        self.x = (np.arange(self.n) + 0.5) * length / self.n
        self.eta = np.asarray(sim.solver.surface_elevation(self.x), dtype=float)
        self.t = t


def velocity_amplitudes(result, periods):
    """Complex amplitudes (n_y,) of u and v at the profile column, fitted at ω over the last ``periods``."""
    vel = result.profile["vel"]
    u = fit_last_periods(result.time, vel[:, :, 0], result.omega, periods)
    v = fit_last_periods(result.time, vel[:, :, 1], result.omega, periods)
    return np.asarray(u.complex_amplitude), np.asarray(v.complex_amplitude), np.asarray(u.mean)


def write_csv(name, header, rows):
    """Write rows to experiments/results/<name>.csv and return the path."""
    path = RESULTS / f"{name}.csv"
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for row in rows:
            writer.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in row])
    return path


def pyplot():
    """matplotlib.pyplot with the file-only backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def forced_and_free(t, eta, omega, omega0_linear, t_start):
    """Separate the forced response at ω from the free wave left by the start-up ramp (diagnostic).

    Over t ≥ ``t_start`` the probe records ``eta`` (n_t, n_p) are fitted by least squares with
    mean + Re(A e^{−iωt}) + Re(B e^{−iω₀t}), the free-wave frequency ω₀ being scanned over ±25 % of the
    linear ``omega0_linear`` (rad/s) for the smallest residual (one ω₀ for all probes). The library's
    steady amplitude (a single fit at ω, :func:`fsiwave.analysis.harmonics.fit_harmonic`) is what the run
    reports; this diagnostic shows how much of it is the beating with the free wave, and measures ω₀ of
    the SPH tank. Returns (|A| per probe, |B| per probe, ω₀) in m, m, rad/s.
    """
    sel = t >= t_start
    ts, ys = t[sel], eta[sel]
    best = None
    for w0 in np.linspace(0.75, 1.25, 501) * omega0_linear:
        if abs(w0 - omega) < 0.05 * omega:
            continue
        design = np.stack([np.ones_like(ts), np.cos(omega * ts), np.sin(omega * ts), np.cos(w0 * ts),
                           np.sin(w0 * ts)], axis=1)
        coef, *_ = np.linalg.lstsq(design, ys, rcond=None)
        misfit = float(np.sum((ys - design @ coef) ** 2))
        if best is None or misfit < best[0]:
            best = (misfit, w0, coef)
    _, w0, coef = best
    return np.hypot(coef[1], coef[2]), np.hypot(coef[3], coef[4]), float(w0)
