"""The simulation: owns the time loop of one tank run, its output schedule and its end-of-run analysis.

``Simulation(scene, ...).run()`` builds the solver from the scene, advances it to each sample time,
records the probe elevations and diagnostics (fluid volume, mean surface level, energy, leaked
particles), writes particle snapshots and atomic checkpoints on schedule, shows a progress bar with
physical time and ETA, stops cleanly on SIGINT (a final checkpoint, a run file marked
"interrupted", then ``KeyboardInterrupt``), and at the end fits the steady amplitude per probe at the
known ω over the last ``output.fit_periods`` periods and writes the run file (:mod:`fsiwave.io.runfile`).
"""

from __future__ import annotations

import math
import os
import signal
import time as wallclock
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fsiwave import __version__
from fsiwave.io.provenance import git_commit
from fsiwave.analysis.harmonics import HarmonicFit, fit_last_periods
from fsiwave.errors import SimulationError
from fsiwave.io.runfile import RunWriter
from fsiwave.scenes.config import dump_toml
from fsiwave.sph.state import FLUID

__all__ = ["Simulation", "RunResult", "checkpoint_path", "run_body"]


@dataclass
class RunResult:
    """Outcome of a run (SI units): the fitted steady amplitudes against the targets, and the cost.

    amplitude, phase (n_p,) m, rad: the fit at ω over the last fit periods (NaN when the record was too
    short); fit: the HarmonicFit (None if not fitted); target_amplitude, theory_amplitude (m);
    time (n_t,) s; eta (n_t, n_p) m; diagnostics {name: (n_t,)}; particles, steps, wall_seconds,
    particle_steps_per_second; status "complete" or "interrupted"; path of the run file (or None).
    """

    amplitude: np.ndarray
    phase: np.ndarray
    fit: HarmonicFit | None
    target_amplitude: float
    theory_amplitude: float
    probes_x: np.ndarray
    time: np.ndarray
    eta: np.ndarray
    diagnostics: dict
    particles: int
    steps: int
    wall_seconds: float
    particle_steps_per_second: float
    status: str
    path: Path | None
    profile: dict | None = None
    omega: float = 0.0

    @property
    def mean_amplitude(self) -> float:
        """Probe-averaged steady amplitude (m)."""
        return float(np.mean(self.amplitude))

    @property
    def probe_spread(self) -> float:
        """(max − min) / mean of the probe amplitudes: 0 for a wave of uniform amplitude along the tank."""
        return float(np.ptp(self.amplitude) / np.mean(self.amplitude))

    def summary(self) -> str:
        """A few lines: target, theory and measured amplitude, particles, steps, wall time, throughput."""
        err = (self.mean_amplitude / self.theory_amplitude - 1) * 100 if self.theory_amplitude else math.nan
        lines = [
            f"target amplitude   {self.target_amplitude * 1e3:9.3f} mm",
            f"theory amplitude   {self.theory_amplitude * 1e3:9.3f} mm  (linear pedal theory with the SPH viscosity)",
            f"measured amplitude {self.mean_amplitude * 1e3:9.3f} mm  (mean of {self.amplitude.size} probes, "
            + (f"{err:+.1f} % vs theory, spread {self.probe_spread * 100:.1f} %)" if self.theory_amplitude
               else "still water: the residual motion)"),
            f"particles {self.particles}, steps {self.steps}, wall time {self.wall_seconds:.1f} s, "
            f"{self.particle_steps_per_second:.3g} particle-steps/s",
        ]
        if self.status != "complete":
            lines.append(f"status: {self.status}")
        if self.path is not None:
            lines.append(f"run file: {self.path}")
        return "\n".join(lines)


def checkpoint_path(config, out_path) -> Path:
    """Where checkpoints go: ``run.checkpoint_file`` or the output file with suffix ``.checkpoint.h5``."""
    if config.run.checkpoint_file:
        return Path(config.run.checkpoint_file)
    out = Path(out_path or config.output.file)
    return out.with_name(out.stem + ".checkpoint.h5")


class _Interrupt:
    """SIGINT handler that only raises a flag, so the loop can stop between samples in a clean state."""

    def __init__(self):
        self.requested = False
        self._previous = None

    def __enter__(self):
        try:
            self._previous = signal.signal(signal.SIGINT, self._handle)
        except ValueError:  # not the main thread: leave the default handler alone
            self._previous = None
        return self

    def _handle(self, signum, frame):
        if self.requested:  # a second Ctrl-C aborts at once
            raise KeyboardInterrupt
        self.requested = True

    def __exit__(self, *exc):
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)
        return False


class Simulation:
    """One run of a scene: ``Simulation(scene, out_path=None, progress=True).run() -> RunResult``.

    ``out_path`` overrides ``output.file``; ``write=False`` keeps everything in memory (tests);
    ``callbacks`` are called as ``f(simulation, t)`` after every sample (e.g. extra probes);
    ``progress`` shows a tqdm bar on stderr; ``solver_factory(particles, params, driven)`` replaces
    ``fsiwave.sph.Solver`` (any object with the solver's interface, e.g. an analytic stand-in).
    """

    def __init__(self, scene, out_path=None, progress: bool = True, write: bool = True, callbacks=(),
                 solver_factory=None):
        self.scene = scene
        self.config = scene.config
        self.out_path = Path(out_path or self.config.output.file) if write else None
        self.progress = progress
        self.callbacks = tuple(callbacks)
        self.solver_factory = solver_factory
        self.solver = None
        self.period = scene.period
        out = self.config.output
        self.sample_dt = out.sample_dt if out.sample_dt > 0 else scene.period / 40
        self.checkpoint_path = checkpoint_path(self.config, self.out_path)
        self._times, self._eta, self._diag, self._profile = [], [], {}, []
        self._profile_points = None
        if out.profile_x >= 0:
            h = self.config.tank.depth
            ys = -h + (np.arange(out.profile_points) + 0.5) * h / out.profile_points
            pts = np.zeros((ys.size, self.config.tank.dim))
            pts[:, 0], pts[:, 1] = out.profile_x, ys
            if self.config.tank.dim == 3:
                pts[:, 2] = scene.probe_z
            self._profile_points = pts

    # ------------------------------------------------------------------------------------------ setup
    def _make_solver(self):
        if self.solver_factory is not None:
            solver_class = self.solver_factory
        else:
            from fsiwave.sph import Solver as solver_class

        restart = self.config.run.restart
        if restart:
            if not Path(restart).is_file():
                raise SimulationError(f"run.restart: checkpoint {restart!r} not found")
            solver = solver_class.from_checkpoint(restart, list(self.scene.driven))
            self._load_history(Path(restart), solver.t)
        else:
            solver = solver_class(self.scene.particles, self.scene.params, driven=list(self.scene.driven))
        return solver

    def _history_path(self, checkpoint: Path) -> Path:
        return checkpoint.with_name(checkpoint.name + ".history.npz")

    def _load_history(self, checkpoint: Path, t: float):
        # The history is written before its checkpoint (see _checkpoint), so a run killed between the two
        # leaves a history that runs past the checkpoint's time t: the samples after t are dropped here and
        # recorded again by the restarted run.
        path = self._history_path(checkpoint)
        if not path.is_file():
            return
        with np.load(path) as data:
            keep = int(np.count_nonzero(np.asarray(data["time"]) <= t + 1e-9 * max(1.0, abs(t))))
            self._times = list(data["time"][:keep])
            self._eta = list(data["eta"][:keep])
            self._diag = {name[5:]: list(data[name][:keep]) for name in data.files if name.startswith("diag_")}
            if "profile" in data.files:
                self._profile = list(data["profile"][:keep])

    # ----------------------------------------------------------------------------------- measurements
    def _elevation(self, x):
        if self.scene.probe_z is None:
            return np.asarray(self.solver.surface_elevation(x), dtype=float)
        return np.asarray(self.solver.surface_elevation(x, z=np.full_like(x, self.scene.probe_z)), dtype=float)

    def _sample(self, t):
        p = self.solver.particles
        fluid = p.kind == FLUID
        self._times.append(t)
        self._eta.append(self._elevation(self.scene.probes_x))
        diag = {
            "volume": float(np.sum(p.mass[fluid] / p.rho[fluid])),
            "mean_level": float(np.mean(self._elevation(self.scene.level_x))) if len(self.scene.level_x) else math.nan,
            "max_speed": float(np.sqrt(np.max(np.sum(p.vel[fluid] ** 2, axis=1)))),
            "leaked": float(np.count_nonzero(p.pos[fluid, 1] < self.scene.bottom_y)),
        }
        energy = self.solver.energy()
        if isinstance(energy, dict):
            for name, value in energy.items():
                if np.ndim(value) == 0:
                    diag[f"energy_{name}"] = float(value)
        elif np.ndim(energy) == 0:
            diag["energy"] = float(energy)
        for name, value in diag.items():
            self._diag.setdefault(name, []).append(value)
        if self._profile_points is not None:
            vel, _ = self.solver.probe(self._profile_points)
            self._profile.append(np.asarray(vel, dtype=float))
        if not np.all(np.isfinite(self._eta[-1])):
            raise SimulationError(f"surface elevation became non-finite at t = {t:.4g} s "
                                  f"(step {self.solver.n_steps})")
        for callback in self.callbacks:
            callback(self, t)

    def _checkpoint(self):
        # History first, solver state second: whichever rename a kill interrupts, the surviving history
        # reaches at least the surviving checkpoint's time, and _load_history trims what lies beyond it.
        path = self.checkpoint_path
        hist = self._history_path(path)
        temp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        temp_hist = hist.with_name(f".{hist.stem}.{os.getpid()}.tmp.npz")
        try:
            arrays = {"time": np.asarray(self._times), "eta": np.asarray(self._eta)}
            arrays.update({f"diag_{k}": np.asarray(v) for k, v in self._diag.items()})
            if self._profile:
                arrays["profile"] = np.asarray(self._profile)
            np.savez(temp_hist, **arrays)
            os.replace(temp_hist, hist)
            self.solver.save_checkpoint(temp)
            os.replace(temp, path)
        finally:
            temp.unlink(missing_ok=True)
            temp_hist.unlink(missing_ok=True)

    # ------------------------------------------------------------------------------------------- loop
    def run(self) -> RunResult:
        """Run to ``scene.t_end``, write the run file (unless ``write=False``) and return the result."""
        writer = RunWriter(self.out_path) if self.out_path is not None else None
        try:
            result = self._run(writer)
        except BaseException:
            if writer is not None and not writer.finished:
                writer.abort()
            raise
        if result.status == "interrupted":
            raise KeyboardInterrupt(f"run interrupted at t = {result.time[-1] if result.time.size else 0:.4g} s; "
                                    f"checkpoint {self.checkpoint_path}")
        return result

    def _run(self, writer) -> RunResult:
        from tqdm import tqdm

        config, scene = self.config, self.scene
        t_end = scene.t_end
        snapshot_dt = config.output.snapshot_every * self.period
        checkpoint_dt = config.run.checkpoint_every * self.period
        self.solver = self._make_solver()
        t0 = float(self.solver.t)
        steps0 = int(self.solver.n_steps)
        n_samples = int(math.floor((t_end - t0) / self.sample_dt + 1e-9))
        sample_times = t0 + self.sample_dt * np.arange(0, n_samples + 1)
        if self._times:
            sample_times = sample_times[1:]  # a restarted run recorded t0 before its checkpoint
        next_snapshot = (math.floor(t0 / snapshot_dt + 1e-9) + 1) * snapshot_dt if snapshot_dt > 0 else math.inf
        next_checkpoint = t0 + checkpoint_dt if checkpoint_dt > 0 else math.inf
        status = "complete"
        start = wallclock.perf_counter()
        with _Interrupt() as interrupt, tqdm(total=t_end, initial=t0, unit="s", disable=not self.progress,
                                             bar_format="{l_bar}{bar}| t = {n:.3f}/{total:.3f} s "
                                                        "[{elapsed}<{remaining}]", leave=False) as bar:
            for t in sample_times:
                if t > self.solver.t + 1e-12:
                    self.solver.advance(t)
                self._sample(float(self.solver.t))
                bar.update(float(self.solver.t) - bar.n)
                if writer is not None and self.solver.t >= next_snapshot - 1e-9:
                    self._snapshot(writer)
                    next_snapshot += snapshot_dt
                if self.solver.t >= next_checkpoint - 1e-9:
                    self._checkpoint()
                    next_checkpoint += checkpoint_dt
                if interrupt.requested:
                    status = "interrupted"
                    break
        wall = wallclock.perf_counter() - start
        if status == "interrupted" or checkpoint_dt > 0:
            self._checkpoint()
        if writer is not None:
            self._snapshot(writer)  # the final state is always stored
        return self._finish(writer, status, wall, int(self.solver.n_steps) - steps0)

    def _snapshot(self, writer):
        p = self.solver.particles
        writer.write_snapshot(self.solver.t, p.pos, p.vel, p.pressure, kind=p.kind)

    def _finish(self, writer, status, wall, steps) -> RunResult:
        scene, config = self.scene, self.config
        time = np.asarray(self._times, dtype=float)
        eta = np.asarray(self._eta, dtype=float).reshape(time.size, -1)
        fit = None
        n_p = eta.shape[1]
        amplitude = np.full(n_p, np.nan)
        phase = np.full(n_p, np.nan)
        try:
            fit = fit_last_periods(time, eta, scene.omega, config.output.fit_periods)
            amplitude, phase = np.atleast_1d(fit.amplitude), np.atleast_1d(fit.phase)
        except ValueError:
            if status == "complete":
                raise
        particles = int(self.solver.particles.n)
        total_steps = int(self.solver.n_steps)
        rate = particles * steps / wall if wall > 0 else math.nan
        diagnostics = {k: np.asarray(v, dtype=float) for k, v in self._diag.items()}
        profile = None
        if self._profile:
            profile = {"x": config.output.profile_x, "y": self._profile_points[:, 1],
                       "vel": np.asarray(self._profile, dtype=float)}
        attrs = {
            "particles": particles, "steps": total_steps, "wall_seconds": float(wall),
            "particle_steps_per_second": float(rate), "version": __version__, "commit": git_commit(),
            "config": dump_toml(config),
            "target_amplitude": float(scene.target_amplitude), "theory_amplitude": float(scene.theory_amplitude),
            "omega": float(scene.omega), "period": float(scene.period), "status": status,
            "sample_dt": float(self.sample_dt), "fit_periods": float(config.output.fit_periods),
            "threads": _threads(),
        }
        if fit is not None:
            attrs["steady"] = bool(np.all(fit.steady))
        for key, value in scene.info.items():
            attrs[f"scene_{key}"] = value
        groups, columns = {}, {}
        recorders = [g.recorder for g in self.solver.driven if getattr(g, "recorder", None) is not None]
        for i, recorder in enumerate(recorders):  # floating bodies' motion and load histories
            name = "/body" if i == 0 else f"/body_{i}"
            groups[name] = recorder.arrays()
            if hasattr(recorder, "columns"):
                columns[name] = recorder.columns()
        path = None
        if writer is not None:
            path = writer.finish(time, scene.probes_x, eta, amplitude, attrs, phase=phase,
                                 diagnostics=diagnostics, profile=profile, groups=groups, columns=columns)
        return RunResult(amplitude=amplitude, phase=phase, fit=fit, target_amplitude=scene.target_amplitude,
                         theory_amplitude=scene.theory_amplitude, probes_x=np.asarray(scene.probes_x),
                         time=time, eta=eta, diagnostics=diagnostics, particles=particles, steps=total_steps,
                         wall_seconds=wall, particle_steps_per_second=rate, status=status, path=path,
                         profile=profile, omega=scene.omega)


def run_body(particles, params, body, t_end: float, every: int = 10, callback=None):
    """Advance a solver with ``body`` as its only driven group from t = 0 to ``t_end`` (s) in memory, calling
    ``callback(solver)`` after every step if given; the body's state is recorded every ``every`` steps.
    For the tanks of :mod:`fsiwave.scenes.body_tanks`. Returns (time s, motion, fluid_force, solver), the
    motion and force columns as :class:`fsiwave.bodies.BodyRecorder` stores them."""
    from fsiwave.bodies import BodyRecorder
    from fsiwave.sph import Solver

    body.recorder = BodyRecorder(every=every)
    solver = Solver(particles, params, driven=[body])
    solver.advance(t_end, callback=callback)
    data = body.recorder.arrays()
    return data["time"], data["motion"], data["fluid_force"], solver


def _threads() -> int:
    try:
        import numba

        return int(numba.get_num_threads())
    except Exception:  # numba missing or not initialised: report unknown
        return 0
