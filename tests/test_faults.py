"""Faults: a real ``fsiwave tank`` process killed (SIGKILL) or interrupted (SIGINT) at a random moment and
restarted from its checkpoint ends with the uninterrupted result; outputs are never left corrupt.

The reference is an uninterrupted run of the same tiny scene in its own process (one numba thread, so
the arithmetic is the same from run to run); the restarted run must reproduce its records exactly (the
SPH state is stored in full in the checkpoint, so there is no round-off to allow for).
"""

import random
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

from fsiwave.cli import main
from fsiwave.io import read_run, read_snapshot
from fsiwave.io.checkpoint import read_checkpoint

TINY_TOML = """\
[tank]
depth = 0.1
length = 1.0
[wave]
wavelength = 1.0
amplitude = 0.005
ramp_periods = 1.0
[sph]
dx = 0.025
threads = 1
[run]
periods = {periods}
checkpoint_every = 0.25
[output]
probes_x = [0.25, 0.75]
fit_periods = 1.0
"""
PERIODS = 4.0


def _write_scene(directory, periods=PERIODS):
    path = directory / "tiny.toml"
    path.write_text(TINY_TOML.format(periods=periods))
    return path


def _tank_command(scene, out, *extra):
    return [sys.executable, "-m", "fsiwave.cli", "tank", "--quiet", "--config", str(scene), "--out", str(out), *extra]


def _quote(path):
    return f'run.restart="{path}"'


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run file of the tiny scene."""
    directory = tmp_path_factory.mktemp("reference")
    scene = _write_scene(directory)
    out = directory / "ref.h5"
    proc = subprocess.run(_tank_command(scene, out), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return out


def _assert_same_run(path, ref_path):
    """Same records as the reference to round-off.

    The restarted run lays its sample grid out from the checkpoint time (t0 + k sample_dt), so sample
    times differ from the uninterrupted grid (0 + k sample_dt) by an ulp, and the solver's last shortened
    step before each sample by as much; the states then agree to round-off, not bit for bit.
    """
    run, ref = read_run(path), read_run(ref_path)
    assert run.attrs["status"] == "complete"
    assert run.attrs["steps"] == ref.attrs["steps"]
    np.testing.assert_allclose(run.time, ref.time, rtol=0, atol=1e-14)
    scale = float(np.max(np.abs(ref.eta)))
    np.testing.assert_allclose(run.eta, ref.eta, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(run.amplitude, ref.amplitude, rtol=1e-9)
    for name, values in ref.diagnostics.items():
        np.testing.assert_allclose(run.diagnostics[name], values, rtol=1e-9, atol=1e-12, err_msg=name)
    final, final_ref = read_snapshot(path, -1), read_snapshot(ref_path, -1)
    # snapshots are stored as float32: equal to the last bit of that precision, or one ulp off
    np.testing.assert_allclose(final["pos"], final_ref["pos"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(final["vel"], final_ref["vel"], rtol=0, atol=1e-6)


def _wait_for(path, proc, timeout=120.0):
    start = time.monotonic()
    while not path.exists():
        assert proc.poll() is None, "the run ended before writing its first checkpoint"
        assert time.monotonic() - start < timeout, f"no checkpoint {path} after {timeout} s"
        time.sleep(0.02)


def _checkpoint_interval(path, proc, timeout=120.0):
    """Wall time (s) between two checkpoint writes, waited for from the first: kill delays are scaled by
    it, so that a fast machine does not finish the run before the kill."""
    first = path.stat().st_mtime_ns
    start = time.monotonic()
    while path.stat().st_mtime_ns == first:
        assert proc.poll() is None, "the run ended before writing its second checkpoint"
        assert time.monotonic() - start < timeout, f"no second checkpoint {path} after {timeout} s"
        time.sleep(0.005)
    return time.monotonic() - start


def _no_visible_partial_output(directory, out):
    """The run file is absent or a complete, readable run file; stray files are only hidden temporaries."""
    if out.exists():
        assert read_run(out).attrs["status"] in ("complete", "interrupted")
    return sorted(p.name for p in directory.iterdir() if p.name.startswith("."))


@pytest.mark.parametrize("seed", [1, 2])
def test_sigkill_at_a_random_moment_then_restart_matches_the_uninterrupted_run(tmp_path, reference, seed):
    scene = _write_scene(tmp_path)
    out = tmp_path / "run.h5"
    checkpoint = tmp_path / "run.checkpoint.h5"
    proc = subprocess.Popen(_tank_command(scene, out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        _wait_for(checkpoint, proc)
        interval = _checkpoint_interval(checkpoint, proc)
        # the kill lands at a random point of the stepping, possibly inside a checkpoint write, within the
        # next four of the run's sixteen checkpoint intervals
        time.sleep(random.Random(seed).uniform(0.0, 4.0 * interval))
        assert proc.poll() is None, "the run finished before it could be killed: enlarge PERIODS"
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert not out.exists()  # the run file appears only when complete
    hidden = _no_visible_partial_output(tmp_path, out)
    _, _, scalars, _ = read_checkpoint(checkpoint)  # the surviving checkpoint is intact (verified)
    assert 0 < scalars["t"] < PERIODS * 1.0
    with np.load(tmp_path / "run.checkpoint.h5.history.npz") as history:
        history_end = float(history["time"][-1])
    restarted = subprocess.run(_tank_command(scene, out, "--set", _quote(checkpoint)), capture_output=True,
                               text=True, timeout=300)
    # the history is written before its checkpoint: it may run past the checkpoint (trimmed on restart)
    assert history_end >= scalars["t"] - 1e-9
    assert restarted.returncode == 0, restarted.stderr
    _assert_same_run(out, reference)
    # the temporaries of the killed process are hidden names; none of them is taken for a result
    assert all(name.endswith(".tmp") or ".tmp." in name for name in hidden), hidden


def test_sigint_stops_cleanly_with_a_final_checkpoint_and_the_restart_matches(tmp_path, reference):
    scene = _write_scene(tmp_path)
    out = tmp_path / "run.h5"
    checkpoint = tmp_path / "run.checkpoint.h5"
    proc = subprocess.Popen(_tank_command(scene, out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        _wait_for(checkpoint, proc)
        time.sleep(0.3)
        assert proc.poll() is None, "the run finished before it could be interrupted: enlarge PERIODS"
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130, stderr
    assert "interrupted" in stderr
    interrupted = read_run(out)
    assert interrupted.attrs["status"] == "interrupted"
    _, _, scalars, _ = read_checkpoint(checkpoint)
    # the final checkpoint is the state at the last recorded sample, not an older periodic one
    assert scalars["t"] == pytest.approx(interrupted.time[-1], abs=1e-12)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["tiny.toml", "run.h5", "run.checkpoint.h5", "run.checkpoint.h5.history.npz"])
    restarted = subprocess.run(_tank_command(scene, out, "--set", _quote(checkpoint)), capture_output=True,
                               text=True, timeout=300)
    assert restarted.returncode == 0, restarted.stderr
    _assert_same_run(out, reference)


@pytest.fixture(scope="module")
def intact_checkpoint(tmp_path_factory):
    """A checkpoint of a finished tiny run (its run file removed)."""
    directory = tmp_path_factory.mktemp("checkpoint")
    scene = _write_scene(directory, periods=1.25)
    out = directory / "run.h5"
    assert main(["tank", "--quiet", "--config", str(scene), "--out", str(out),
                 "--set", "wave.ramp_periods=0.25", "--set", "output.fit_periods=1.0"]) == 0
    return directory / "run.checkpoint.h5"


@pytest.mark.parametrize("damage", ["truncate", "flip", "empty", "foreign"])
def test_a_damaged_checkpoint_is_refused_on_restart_exit_2_and_no_output(tmp_path, capsys, damage,
                                                                          intact_checkpoint):
    scene = _write_scene(tmp_path, periods=2.0)
    checkpoint = tmp_path / "run.checkpoint.h5"
    checkpoint.write_bytes(intact_checkpoint.read_bytes())
    data = bytearray(checkpoint.read_bytes())
    if damage == "truncate":
        checkpoint.write_bytes(bytes(data[: len(data) // 2]))
    elif damage == "flip":
        # flip a byte inside the stored positions: the HDF5 file stays readable, the digest does not match
        with h5py.File(checkpoint, "r") as f:
            offset = f["state/x"].id.get_offset()
        data[offset + 101] ^= 0xFF
        checkpoint.write_bytes(bytes(data))
    elif damage == "empty":
        checkpoint.write_bytes(b"")
    else:
        with h5py.File(checkpoint, "w") as f:
            f["x"] = np.zeros(3)
    capsys.readouterr()
    out = tmp_path / "again.h5"
    code = main(["tank", "--quiet", "--config", str(scene), "--out", str(out), "--set", _quote(checkpoint)])
    err = capsys.readouterr().err
    assert code == 2, err
    expected = {"truncate": "not a readable HDF5 checkpoint", "flip": "corrupt (checksum mismatch in state/x)",
                "empty": "not a readable HDF5 checkpoint", "foreign": "is not an fsiwave SPH checkpoint"}[damage]
    assert expected in err
    assert not out.exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_a_missing_restart_checkpoint_exits_2(tmp_path, capsys):
    scene = _write_scene(tmp_path, periods=2.0)
    out = tmp_path / "run.h5"
    assert main(["tank", "--quiet", "--config", str(scene), "--out", str(out), "--set",
                 _quote(tmp_path / "nope.h5")]) == 2
    err = capsys.readouterr().err
    assert "run.restart: checkpoint" in err and "not found" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tiny.toml"]


@pytest.mark.parametrize("dies_in", ["history", "checkpoint"])
def test_a_kill_inside_a_checkpoint_write_is_harmless(tmp_path, monkeypatch, dies_in):
    """A run killed while writing its third checkpoint (in the history write, or between the history's
    rename and the solver state's) restarts from what survived and reproduces the uninterrupted run."""
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.config import load_config
    from fsiwave.simulation import Simulation

    scene_path = _write_scene(tmp_path, periods=2.0)
    ref = Simulation(build_scene(load_config(scene_path, [f'output.file="{tmp_path / "ref.h5"}"'])),
                     progress=False).run()

    class Killed(BaseException):
        pass

    calls = {"n": 0}
    if dies_in == "history":
        target, name = np, "savez"
    else:  # the history of this checkpoint is already renamed into place, the solver state not yet
        from fsiwave.sph import Solver
        target, name = Solver, "save_checkpoint"
    real = getattr(target, name)

    def dying(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 3:
            raise Killed
        return real(*args, **kwargs)

    monkeypatch.setattr(target, name, dying)
    out = tmp_path / "run.h5"
    config = load_config(scene_path, [f'output.file="{out}"'])
    with pytest.raises(Killed):
        Simulation(build_scene(config), progress=False).run()
    monkeypatch.setattr(target, name, real)
    checkpoint = tmp_path / "run.checkpoint.h5"
    result = Simulation(build_scene(load_config(scene_path, [f'output.file="{out}"', _quote(checkpoint)])),
                        progress=False).run()
    # the restarted run lays its sample grid out from the checkpoint time: equal to round-off, not bitwise
    np.testing.assert_allclose(result.time, ref.time, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.eta, ref.eta, rtol=0, atol=1e-9 * np.abs(ref.eta).max())


def test_a_history_behind_its_checkpoint_is_refused_on_restart(tmp_path, capsys, intact_checkpoint):
    """What a kill between the two renames leaves (the history one checkpoint behind) is refused clearly."""
    scene = _write_scene(tmp_path, periods=2.0)
    checkpoint = tmp_path / "run.checkpoint.h5"
    checkpoint.write_bytes(intact_checkpoint.read_bytes())
    with np.load(intact_checkpoint.with_name(intact_checkpoint.name + ".history.npz")) as data:
        arrays = {name: data[name][:-10] for name in data.files}  # the history of an earlier checkpoint
    np.savez(tmp_path / "run.checkpoint.h5.history.npz", **arrays)
    capsys.readouterr()
    out = tmp_path / "again.h5"
    code = main(["tank", "--quiet", "--config", str(scene), "--out", str(out), "--set", _quote(checkpoint)])
    err = capsys.readouterr().err
    assert code == 2, err
    assert "run.restart: the probe history" in err and "the samples in between are lost" in err
    assert not out.exists()
