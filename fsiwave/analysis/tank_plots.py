"""Figures of a tank run file: surface-elevation history at the probes and a particle snapshot.

Both read only the run file (:func:`fsiwave.io.runfile.read_run`), so they can be redrawn later.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fsiwave.io.runfile import read_run, read_snapshot

__all__ = ["plot_run", "plot_elevation", "plot_snapshot"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_elevation(run, path) -> Path:
    """PNG of η(t) (mm) at every probe, with the target and theory amplitudes and the fit window."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(9, 4))
    for j, x in enumerate(run.probes_x):
        label = f"x = {x:.3g} m"
        if np.isfinite(run.amplitude[j]):
            label += f", fit {run.amplitude[j] * 1e3:.2f} mm"
        ax.plot(run.time, run.eta[:, j] * 1e3, lw=1, label=label)
    for level, style, name in ((run.theory_amplitude, "--", "theory"), (run.target_amplitude, ":", "target")):
        if np.isfinite(level):
            ax.axhline(level * 1e3, color="k", ls=style, lw=0.8, label=f"{name} ±{level * 1e3:.2f} mm")
            ax.axhline(-level * 1e3, color="k", ls=style, lw=0.8)
    period = float(run.attrs.get("period", np.nan))
    fit_periods = float(run.attrs.get("fit_periods", np.nan))
    if np.isfinite(period) and np.isfinite(fit_periods) and run.time.size:
        ax.axvspan(run.time[-1] - fit_periods * period, run.time[-1], color="0.9", zorder=0, label="fit window")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("η (mm)")
    ax.set_title("surface elevation at the probes")
    ax.legend(fontsize=7, ncol=2, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return Path(path)


def plot_snapshot(run_path, path, index: int = -1) -> Path:
    """PNG of the particles of snapshot ``index`` (x–y plane) coloured by speed (m/s)."""
    plt = _pyplot()
    snap = read_snapshot(run_path, index)
    pos, vel = snap["pos"], snap["vel"]
    speed = np.linalg.norm(vel, axis=1)
    kind = snap.get("kind", np.zeros(pos.shape[0]))
    extent = np.ptp(pos[:, :2], axis=0)
    fig, ax = plt.subplots(figsize=(10, float(np.clip(8 * extent[1] / max(extent[0], 1e-12) + 1.6, 2.4, 8))))
    fluid = kind == 0
    size = max(0.5, min(6.0, 2e4 / max(1, pos.shape[0])))
    sc = ax.scatter(pos[fluid, 0], pos[fluid, 1], c=speed[fluid], s=size, cmap="viridis", lw=0)
    ax.scatter(pos[~fluid, 0], pos[~fluid, 1], c="0.5", s=size, lw=0)
    fig.colorbar(sc, ax=ax, label="|v| (m/s)", shrink=0.8, pad=0.01)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"particles at t = {snap['time']:.3f} s")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return Path(path)


def plot_run(run_path) -> list[Path]:
    """Both figures of a run file, next to it: ``<stem>_eta.png`` and ``<stem>_particles.png``."""
    run_path = Path(run_path)
    run = read_run(run_path)
    stem = run_path.with_suffix("")
    paths = [plot_elevation(run, f"{stem}_eta.png")]
    if run.snapshot_times.size:
        paths.append(plot_snapshot(run_path, f"{stem}_particles.png"))
    return paths
