"""Sweep machinery: points from [sweep], atomic per-point storage, resume after a kill, local pool, Dask message."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from fsiwave.errors import ConfigError, FsiwaveError
from fsiwave.scenes.config import load_config
from fsiwave.sweep import SweepPoint, load_done, point_path, run_sweep, sweep_points


def square_runner(point, scale=1.0):
    """A stand-in for a tank run: a deterministic result computed from the point alone."""
    return {"value": scale * point.wavelength ** 2, "method": point.method}


def _points(n=5):
    return [SweepPoint("pedal", i, wavelength=0.5 + 0.25 * i) for i in range(n)]


def test_sweep_points_from_config_periods_wavelengths_and_both():
    cfg = load_config(text="[sweep]\nperiods = [0.8, 1.0]\nmethod = \"both\"\n")
    pts = sweep_points(cfg)
    assert [(p.method, p.period) for p in pts] == [("pedal", 0.8), ("pedal", 1.0), ("paddle", 0.8), ("paddle", 1.0)]
    assert all(p.wavelength is None for p in pts)
    cfg = load_config(text="[sweep]\nwavelengths = [0.6]\n")
    assert [(p.method, p.wavelength) for p in sweep_points(cfg, "paddle")] == [("paddle", 0.6)]
    assert len({p.key for p in pts}) == len(pts)


def test_sweep_points_bad_input_names_the_key():
    with pytest.raises(ConfigError, match="sweep.periods"):
        sweep_points(load_config(text=""))
    with pytest.raises(ConfigError, match="sweep.method"):
        sweep_points(load_config(text="[sweep]\nperiods = [1.0]\n"), "flap")
    with pytest.raises(ConfigError, match=r"sweep.periods\[1\]"):
        load_config(text="[sweep]\nperiods = [1.0, -2.0]\n")
    with pytest.raises(ValueError, match="workers"):
        run_sweep(_points(1), square_runner, "unused", workers=0)


def test_killed_sweep_rerun_recomputes_nothing_already_done(tmp_path):
    """A sweep process killed (SIGKILL, no cleanup) during its third point keeps the first two; the rerun
    computes exactly the three missing ones and the final results equal an uninterrupted sweep's."""
    out = tmp_path / "sweep"
    script = textwrap.dedent(f"""
        import os, signal, sys
        sys.path.insert(0, {str(tmp_path)!r})
        from fsiwave.sweep import SweepPoint, run_sweep
        points = [SweepPoint("pedal", i, wavelength=0.5 + 0.25 * i) for i in range(5)]
        def runner(point):
            if point.index == 2:
                os.kill(os.getpid(), signal.SIGKILL)
            return {{"value": point.wavelength ** 2, "method": point.method}}
        run_sweep(points, runner, {str(out)!r}, progress=False)
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=120)
    assert proc.returncode == -9, proc.stderr.decode()
    points = _points()
    assert sorted(load_done(out, points)) == sorted(p.key for p in points[:2])

    calls = []

    def counting_runner(point):
        calls.append(point.key)
        return square_runner(point)

    results = run_sweep(points, counting_runner, out, progress=False)
    assert calls == [p.key for p in points[2:]]
    assert results == {p.key: square_runner(p) for p in points}
    calls.clear()
    run_sweep(points, counting_runner, out, progress=False)
    assert calls == []  # a complete sweep reruns nothing


def test_corrupt_point_file_is_recomputed_and_files_are_whole(tmp_path):
    points = _points(3)
    run_sweep(points, square_runner, tmp_path, progress=False)
    point_path(tmp_path, points[1]).write_text('{"point": {"method": "ped')  # a torn write
    calls = []

    def counting_runner(point):
        calls.append(point.index)
        return square_runner(point)

    run_sweep(points, counting_runner, tmp_path, progress=False)
    assert calls == [1]
    for p in points:
        data = json.loads(point_path(tmp_path, p).read_text())
        assert data["point"]["index"] == p.index and data["result"] == square_runner(p)
    assert not list((tmp_path / "points").glob(".*tmp"))  # no temporary files left behind


def test_local_process_pool_gives_the_same_results(tmp_path):
    points = _points(4)
    results = run_sweep(points, square_runner, tmp_path, runner_args=(3.0,), workers=2, progress=False)
    assert results == {p.key: square_runner(p, 3.0) for p in points}


def test_scheduler_without_dask_says_what_to_install(tmp_path):
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        with pytest.raises(FsiwaveError, match=r"fsiwave\[sweep\]"):
            run_sweep(_points(1), square_runner, tmp_path, scheduler="tcp://127.0.0.1:1", progress=False)
    else:
        pytest.skip("dask.distributed is installed: the missing-dependency message cannot be shown")
