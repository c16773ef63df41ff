"""An RAO study: one hull swept over wave periods (or wavelengths) in pedal and/or paddle tanks.

:func:`load_study` reads the study's scene (its ``[sweep]`` section lists the waves), :func:`run_study`
runs one :func:`~fsiwave.rao.point.run_rao_point` per swept value and wavemaker through
:func:`fsiwave.sweep.run_sweep` (each point stored atomically under ``DIR/points/`` as it finishes, a
rerun skipping the points already there), solves the linear potential-flow reference at the same
frequencies (:func:`~fsiwave.rao.reference.reference_points`) and writes the result files
(:func:`~fsiwave.rao.results.write_outputs`).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fsiwave.rao.point import RELAXED_MIN_WAVELENGTHS, hull_length, point_config, run_rao_point
from fsiwave.rao.reference import reference_points
from fsiwave.rao.results import write_outputs

__all__ = ["StudyResult", "load_study", "run_study", "reference_inputs", "run_points"]


@dataclass(frozen=True)
class StudyResult:
    """What :func:`run_study` made: the SPH ``rows`` (dicts, in sweep order), the ``reference`` RAOPoints,
    the result files' ``paths`` and the hull's ``body_length`` (m) the figure scales λ by."""

    rows: list
    reference: list
    paths: dict
    body_length: float


def load_study(path, overrides=()):
    """The study's base :class:`~fsiwave.scenes.config.Config` from the TOML file at ``path`` with
    ``--set`` ``overrides`` applied (``sweep_base``: the per-point keys are set by each point). Raises
    ConfigError naming ``--config`` for a missing file and ``body.mesh`` for a study without a body."""
    from fsiwave.scenes.config import ConfigError, load_config

    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"--config: file {str(path)!r} not found")
    base = load_config(path, overrides=overrides, sweep_base=True)
    if not base.body.mesh:
        raise ConfigError("body.mesh: an RAO sweep needs a body (set [body] mesh and draft)")
    return base


def _reference_inputs(base, first_point, sizing):
    """The body's inputs to the linear reference, moved so that G sits at x = 0 (z = 0 in 3D): the
    reference's phases then refer to the body centre wherever it floats; and the hull's length (m)."""
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.body import body_reference_inputs

    config = point_config(base, first_point, *sizing)[0].with_values({"sph.settle": False})  # geometry only
    inputs = body_reference_inputs(build_scene(config))
    three_d = base.tank.dim == 3
    shift = np.array([float(inputs["cog"][0]), 0.0] + ([float(inputs["cog"][2])] if three_d else []))
    inputs["cog"] = inputs["cog"] - shift
    if three_d:
        inputs["mesh"] = inputs["mesh"].copy().apply_translation(-shift)
        return inputs, float(np.ptp(inputs["mesh"].vertices[:, 0]))
    inputs["polygon"] = inputs["polygon"] - shift
    return inputs, float(np.ptp(inputs["polygon"][:, 0]))


def _points(base, out_dir, method, workers, scheduler, relaxation, free_width, progress):
    """Check every point's scene, then run (or read back) the points into ``out_dir``: (rows, the reference's
    inputs, hull length m)."""
    from fsiwave.sweep import run_sweep, sweep_points

    points = sweep_points(base, method)
    if workers < 1:
        raise ValueError(f"--workers: must be >= 1, got {workers}")
    sizing = (RELAXED_MIN_WAVELENGTHS, hull_length(base)) if relaxation else (1,)
    for p in points:
        point_config(base, p, *sizing)
    inputs, body_length = _reference_inputs(base, points[0], sizing)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    results = run_sweep(points, run_rao_point, out_dir,
                        runner_args=(base, relaxation, out_dir / "records", free_width),
                        workers=workers, scheduler=scheduler, progress=progress)
    return [results[p.key] for p in points], inputs, body_length


def _reference(base, rows, inputs, dense: bool) -> list:
    """The linear reference of the points ``rows``: 2D, each wavemaker against its own incident wave
    (bem2d-pedal: deep-water profile, bem2d: Airy); 3D, one Airy-wave reference (bem3d, left out where the
    optional Capytaine is missing). At the points' ω, and with ``dense`` on a grid around them as well (for
    the curves)."""
    three_d = base.tank.dim == 3
    groups = ((("pedal", "paddle"), "airy", "bem3d"),) if three_d else \
        ((("pedal",), "deep", "bem2d-pedal"), (("paddle",), "airy", "bem2d"))
    reference = []
    for methods, incident, name in groups:
        omegas = sorted({r["omega"] for r in rows if r["method"] in methods})
        if not omegas:
            continue
        if dense:  # a 3D solve costs more
            omegas = np.union1d(np.geomspace(min(omegas) * 0.9, max(omegas) * 1.1, 8 if three_d else 25), omegas)
        try:
            reference += reference_points(inputs, omegas, base.tank.depth, incident, name)
        except ImportError as exc:  # Capytaine is an optional extra: the SPH points stand without it
            print(f"no 3D linear reference: {exc}", file=sys.stderr)
    return reference


def run_study(base, out_dir, method=None, workers: int = 1, scheduler=None, relaxation: bool = True,
              progress: bool = True) -> StudyResult:
    """Run the sweep of ``base`` (from :func:`load_study`) into the folder ``out_dir``.

    ``method``: pedal, paddle or both (default ``sweep.method``); ``workers``: local processes;
    ``scheduler``: address of a running Dask scheduler; ``relaxation``: the pedal tank's relaxation zone.
    Every point's scene is checked before any run starts. Raises ConfigError naming a key, ValueError for
    ``workers`` below 1.
    """
    rows, inputs, body_length = _points(base, out_dir, method, workers, scheduler, relaxation, None, progress)
    reference = _reference(base, rows, inputs, dense=True)
    paths = write_outputs(Path(out_dir), rows, reference, body_length)
    return StudyResult(rows=rows, reference=reference, paths=paths, body_length=body_length)


def reference_inputs(base, method: str | None = None, relaxation: bool = True):
    """The linear reference's inputs for the body of ``base`` (from :func:`load_study`), as :func:`run_study`
    builds them from the first point of ``method`` (default ``sweep.method``): G moved to x = 0 (z = 0 in 3D);
    2D: polygon (m), mass (kg/m), cog (m), inertia_pitch (kg·m²/m), dofs; 3D: mesh, mass (kg), cog, inertia
    (kg·m²), dofs, springs. Returns (inputs, hull length along x in m)."""
    from fsiwave.sweep import sweep_points

    sizing = (RELAXED_MIN_WAVELENGTHS, hull_length(base)) if relaxation else (1,)
    return _reference_inputs(base, sweep_points(base, method)[0], sizing)


def run_points(base, out_dir, method=None, workers: int = 1, relaxation: bool = True, free_width=None,
               reference: bool = True, progress: bool = False) -> StudyResult:
    """The points of :func:`run_study` without its result files: each point run into ``out_dir`` (or read back
    from it, as a rerun of :func:`run_study` does), with ``free_width`` (m) passed on to
    :func:`~fsiwave.rao.point.run_rao_point` (a 3D tank's narrower body-free run), and the linear reference
    at the points' own ω only (none at all with ``reference`` False). ``paths`` of the result is empty."""
    rows, inputs, body_length = _points(base, out_dir, method, workers, None, relaxation, free_width, progress)
    points_of_reference = _reference(base, rows, inputs, dense=False) if reference else []
    return StudyResult(rows=rows, reference=points_of_reference, paths={}, body_length=body_length)
