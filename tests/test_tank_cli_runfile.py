"""Run files: documented layout, atomic writing (no partial file ever at the destination), reader."""

import os

import h5py
import numpy as np
import pytest

from fsiwave.io.runfile import RunWriter, read_run, read_snapshot


def _finish(writer, n_t=50, n_p=3):
    t = np.linspace(0, 4.9, n_t)
    eta = np.sin(t)[:, None] * np.arange(1, n_p + 1)
    return writer.finish(t, np.linspace(0.5, 1.5, n_p), eta, np.arange(1, n_p + 1) * 1.0,
                         attrs={"particles": 1234, "steps": 99, "wall_seconds": 1.5,
                                "particle_steps_per_second": 1234 * 99 / 1.5, "version": "0.1.0",
                                "config": "[tank]\ndepth = 0.2\n", "target_amplitude": 0.02,
                                "theory_amplitude": 0.021, "status": "complete"},
                         phase=np.zeros(n_p), diagnostics={"volume": np.ones(n_t)},
                         profile={"x": 1.0, "y": np.linspace(-0.2, 0, 5), "vel": np.zeros((n_t, 5, 2))})


def test_layout_and_reader(tmp_path):
    path = tmp_path / "run.h5"
    with RunWriter(path) as writer:
        writer.write_snapshot(0.5, np.zeros((4, 2)), np.ones((4, 2)), np.arange(4.0), kind=np.zeros(4))
        writer.write_snapshot(1.0, np.ones((4, 2)), np.ones((4, 2)), np.arange(4.0))
        assert not path.exists()  # nothing at the destination until the file is complete
        _finish(writer)
    with h5py.File(path, "r") as f:
        assert f["time"].shape == (50,)
        assert f["probes/x"].shape == (3,) and f["probes/eta"].shape == (50, 3) and f["probes/amplitude"].shape == (3,)
        assert set(f["snapshots"]) == {"0000", "0001"}
        assert set(f["snapshots/0000"]) == {"pos", "vel", "pressure", "kind"}
        for key in ("particles", "steps", "wall_seconds", "particle_steps_per_second", "version", "config",
                    "target_amplitude", "theory_amplitude"):
            assert key in f.attrs
    run = read_run(path)
    assert run.config_text.startswith("[tank]")
    assert run.attrs["particles"] == 1234 and run.target_amplitude == 0.02 and run.theory_amplitude == 0.021
    np.testing.assert_array_equal(run.amplitude, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(run.snapshot_times, [0.5, 1.0])
    assert run.profile_vel.shape == (50, 5, 2) and run.diagnostics["volume"].shape == (50,)
    snap = read_snapshot(path, 0)
    assert snap["time"] == 0.5 and snap["pos"].shape == (4, 2) and "kind" in snap
    assert "kind" not in read_snapshot(path, -1)
    assert [p.name for p in tmp_path.iterdir()] == ["run.h5"]  # no temporary file left


def test_failure_leaves_no_file_and_keeps_an_old_one(tmp_path):
    path = tmp_path / "run.h5"
    path.write_bytes(b"previous result")
    with pytest.raises(RuntimeError):
        with RunWriter(path) as writer:
            writer.write_snapshot(0.1, np.zeros((2, 2)), np.zeros((2, 2)), np.zeros(2))
            raise RuntimeError("the run failed")
    assert path.read_bytes() == b"previous result"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.h5"]


def test_reader_rejects_missing_and_foreign_files(tmp_path):
    with pytest.raises(ValueError, match="not found"):
        read_run(tmp_path / "none.h5")
    (tmp_path / "text.h5").write_text("not hdf5")
    with pytest.raises(ValueError, match="not an HDF5 file"):
        read_run(tmp_path / "text.h5")
    with h5py.File(tmp_path / "other.h5", "w") as f:
        f["x"] = 1
    with pytest.raises(ValueError, match="not an fsiwave run file"):
        read_run(tmp_path / "other.h5")


def test_writer_rejects_bad_destination(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        RunWriter(tmp_path / "missing-dir" / "run.h5")
    with pytest.raises(ValueError, match="is a directory"):
        RunWriter(tmp_path)
    assert os.listdir(tmp_path) == []
