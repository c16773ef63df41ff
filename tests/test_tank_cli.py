"""``fsiwave tank``: bad input exits with code 2, names the key, and leaves no output file."""

import subprocess
import sys

import pytest

from fsiwave.cli import main
from fsiwave.scenes.config import DEFAULT_TANK_TOML
from fsiwave.scenes.config import load_config


@pytest.mark.parametrize("args, key", [
    (["--set", "wave.wavelength=-1"], "wave.wavelength: must be > 0, got -1"),
    (["--set", "tank.colour=red"], "tank.colour: unknown key"),
    (["--set", "tank.dim='two'"], "tank.dim: expected an integer"),
    (["--set", "depth=0.1"], "--set 'depth=0.1': expected section.key=value"),
    (["--set", "tank.length=3.0"], "tank.length: a pedal tank must hold an integer number of wavelengths"),
    (["--set", "output.probes_x=[5.0]"], "output.probes_x[0]"),
])
def test_bad_input_exits_2_naming_the_key_and_writes_nothing(tmp_path, capsys, args, key):
    out = tmp_path / "run.h5"
    assert main(["tank", "--quiet", "--out", str(out), *args]) == 2
    err = capsys.readouterr().err
    assert "error:" in err and key in err
    assert list(tmp_path.iterdir()) == []


def test_bad_config_file_exits_2(tmp_path, capsys):
    scene = tmp_path / "scene.toml"
    scene.write_text("[wave]\nmode = 'shallow'\n")
    assert main(["tank", "--config", str(scene), "--out", str(tmp_path / "run.h5")]) == 2
    assert "wave.mode: must be one of" in capsys.readouterr().err
    assert main(["tank", "--config", str(tmp_path / "missing.toml")]) == 2
    assert "not found" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene.toml"]


def test_missing_output_directory_exits_2(tmp_path, capsys):
    assert main(["tank", "--quiet", "--out", str(tmp_path / "no" / "run.h5")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_bad_output_suffix_exits_2(tmp_path, capsys):
    assert main(["tank", "--quiet", "--out", str(tmp_path / "run.txt")]) == 2
    assert "output.file: must end in .h5" in capsys.readouterr().err


def test_exit_code_2_from_a_fresh_process(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "fsiwave.cli", "tank", "--set", "sph.dx=-0.01", "--out",
                           str(tmp_path / "run.h5")], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "sph.dx: must be > 0" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_builtin_default_is_a_valid_2d_pedal_tank():
    config = load_config(text=DEFAULT_TANK_TOML)
    assert config.tank.kind == "pedal" and config.tank.dim == 2
    assert config.run.periods - config.output.fit_periods >= config.wave.ramp_periods


@pytest.mark.slow
def test_small_run_writes_run_file_plots_and_summary(tmp_path, capsys):
    from fsiwave.io import read_run

    scene = tmp_path / "small.toml"
    scene.write_text('[tank]\ndepth = 0.1\nlength = 1.0\n[wave]\nwavelength = 1.0\namplitude = 0.005\n'
                     'ramp_periods = 1.0\n[sph]\ndx = 0.025\n[run]\nperiods = 3.0\n'
                     '[output]\nprobes_x = [0.25, 0.75]\nfit_periods = 2.0\nsnapshot_every = 1.0\n')
    out = tmp_path / "small.h5"
    assert main(["tank", "--config", str(scene), "--out", str(out), "--plot", "--set", "sph.alpha=0.02"]) == 0
    stdout = capsys.readouterr().out
    for word in ("target amplitude", "theory amplitude", "measured amplitude", "particles", "particle-steps/s"):
        assert word in stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["small.h5", "small.toml", "small_eta.png",
                                                          "small_particles.png"]
    run = read_run(out)
    assert run.attrs["status"] == "complete" and run.attrs["steps"] > 0
    assert "alpha = 0.02" in run.config_text  # the resolved scene, --set included
    assert run.snapshot_times.size == 4  # every period and the final state
