"""Sweeps: many independent tank runs, each stored atomically as it finishes, resumable, run in parallel.

A sweep is a list of :class:`SweepPoint` (one tank run each, e.g. one wave period for one wavemaker)
and a *point runner*, a picklable callable ``runner(point, *runner_args) -> dict`` that returns the
point's results as a dict of JSON values (for RAO sweeps: the columns of
:class:`fsiwave.analysis.rao.RAOPoint` plus extra figures). :func:`run_sweep`

- writes each finished point to ``<out>/points/<point.key>.json`` (temporary name, then ``os.replace``),
  so a sweep killed at any moment loses at most the points still running;
- skips, on a rerun, every point whose file is already there and readable (a corrupt or partial file is
  recomputed);
- runs the remaining points inline (``workers=1``), in a local process pool (``workers > 1``), or on an
  existing Dask cluster (``scheduler="tcp://host:port"``, optional dependency ``fsiwave[sweep]``);
- shows a tqdm bar of points done with its ETA.

:func:`sweep_points` turns a config's ``[sweep]`` section into points.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path

from fsiwave.errors import ConfigError, FsiwaveError

__all__ = ["SweepPoint", "sweep_points", "run_sweep", "load_done", "point_path", "default_workers", "POINTS_DIR"]

POINTS_DIR = "points"
"""Sub-folder of a sweep's output folder that holds one JSON file per finished point."""


@dataclass(frozen=True)
class SweepPoint:
    """One run of a sweep: ``method`` (wavemaker: "pedal" or "paddle"), and either ``period`` (s) or
    ``wavelength`` (m) of the requested wave (the other is None); ``index`` its position in the sweep."""

    method: str
    index: int
    period: float | None = None
    wavelength: float | None = None

    @property
    def key(self) -> str:
        """File-name stem that identifies the point (method, index and requested value)."""
        value = f"T{self.period:.6g}" if self.period is not None else f"L{self.wavelength:.6g}"
        return f"{self.method}_{self.index:03d}_{value}"


def sweep_points(config, method: str | None = None) -> list[SweepPoint]:
    """The points of a config's ``[sweep]`` section: every period (or wavelength) for each wavemaker of
    ``method`` (pedal, paddle or both; default ``sweep.method``). Raises ConfigError naming the key when
    neither ``sweep.periods`` nor ``sweep.wavelengths`` is given or the method is unknown."""
    sweep = config.sweep
    method = method or sweep.method
    if method not in ("pedal", "paddle", "both"):
        raise ConfigError(f"sweep.method: must be one of 'pedal', 'paddle', 'both', got {method!r}")
    if not sweep.periods and not sweep.wavelengths:
        raise ConfigError("sweep.periods: give sweep.periods or sweep.wavelengths (a list of values) to sweep")
    methods = ("pedal", "paddle") if method == "both" else (method,)
    points = []
    for m in methods:
        if sweep.periods:
            points += [SweepPoint(m, i, period=float(v)) for i, v in enumerate(sweep.periods)]
        else:
            points += [SweepPoint(m, i, wavelength=float(v)) for i, v in enumerate(sweep.wavelengths)]
    return points


def point_path(out_dir, point: SweepPoint) -> Path:
    """Where the result of ``point`` is stored under the sweep folder ``out_dir``."""
    return Path(out_dir) / POINTS_DIR / f"{point.key}.json"


def _read_point(path: Path):
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(data, dict) or "result" not in data:
        return None
    return data["result"]


def _write_point(path: Path, point: SweepPoint, result: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    text = json.dumps({"point": asdict(point), "result": result}, indent=1, default=_json_default,
                      allow_nan=True)
    tmp.write_text(text)
    os.replace(tmp, path)


def _json_default(value):
    try:
        import numpy as np

        if isinstance(value, np.generic):
            return value.item()
        if isinstance(value, np.ndarray):
            return value.tolist()
    except ImportError:  # numpy is a hard dependency; kept for clarity
        pass
    raise TypeError(f"cannot store {type(value).__name__} in a sweep point file")


def load_done(out_dir, points) -> dict:
    """{point.key: result} of the points whose result file under ``out_dir`` exists and can be read."""
    done = {}
    for p in points:
        result = _read_point(point_path(out_dir, p))
        if result is not None:
            done[p.key] = result
    return done


def _dask_client(scheduler: str):
    try:
        from dask.distributed import Client
    except ImportError:
        raise FsiwaveError("--scheduler needs dask.distributed, which is not installed: "
                           "pip install 'fsiwave[sweep]'") from None
    try:
        return Client(scheduler, timeout=30)
    except (OSError, TimeoutError) as exc:
        raise FsiwaveError(f"--scheduler {scheduler}: cannot connect to the Dask scheduler ({exc})") from None


def run_sweep(points, runner, out_dir, runner_args=(), workers: int = 1, scheduler: str | None = None,
              progress: bool = True, on_result=None) -> dict:
    """Run every point not already stored under ``out_dir``; return {point.key: result} of all points.

    ``runner(point, *runner_args)`` computes one point (must be picklable for ``workers > 1`` or a
    ``scheduler``); ``workers``: 1 = inline in this process, n > 1 = a local process pool of n;
    ``scheduler``: address of an existing Dask scheduler (overrides ``workers``); ``on_result(point,
    result)`` is called in this process as each point is stored. A point whose runner raises is not
    stored; the exception is re-raised after the other running points have been stored.
    Raises ValueError for a bad ``workers``.
    """
    from tqdm import tqdm

    points = list(points)
    if not (isinstance(workers, int) and workers >= 1):
        raise ValueError(f"workers: must be an integer >= 1, got {workers!r}")
    keys = [p.key for p in points]
    if len(set(keys)) != len(keys):
        raise ValueError("points: two points share a key (method, index and value)")
    out_dir = Path(out_dir)
    (out_dir / POINTS_DIR).mkdir(parents=True, exist_ok=True)
    results = load_done(out_dir, points)
    todo = [p for p in points if p.key not in results]
    bar = tqdm(total=len(points), initial=len(points) - len(todo), unit="point", disable=not progress,
               desc="sweep", leave=True)

    def store(point, result):
        _write_point(point_path(out_dir, point), point, result)
        results[point.key] = result
        if on_result is not None:
            on_result(point, result)
        bar.update(1)

    failure = None
    try:
        if scheduler:
            client = _dask_client(scheduler)
            try:
                from dask.distributed import as_completed

                futures = {client.submit(runner, p, *runner_args, pure=False): p for p in todo}
                for future in as_completed(futures):
                    try:
                        store(futures[future], future.result())
                    except Exception as exc:  # keep storing the others, report the first failure
                        failure = failure or exc
            finally:
                client.close()
        elif workers == 1 or len(todo) <= 1:
            for p in todo:
                store(p, runner(p, *runner_args))
        else:
            from concurrent.futures import ProcessPoolExecutor, as_completed

            with ProcessPoolExecutor(max_workers=min(workers, len(todo))) as pool:
                futures = {pool.submit(runner, p, *runner_args): p for p in todo}
                for future in as_completed(futures):
                    try:
                        store(futures[future], future.result())
                    except Exception as exc:
                        failure = failure or exc
    finally:
        bar.close()
    if failure is not None:
        raise failure
    return {k: results[k] for k in keys}


def default_workers() -> int:
    """Local worker count: the CPU cores this process may use, at most 2 (each run uses one thread)."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(2, cores))
