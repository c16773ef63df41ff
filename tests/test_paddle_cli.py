"""``fsiwave tank`` runs a paddle scene from its config alone, writes the amplitude against distance from the
paddle into the run file, and refuses bad paddle input with exit code 2 naming the key."""

import h5py
import numpy as np

from fsiwave.cli import main

SCENE = """
[tank]
kind = "paddle"
depth = 0.2
length = 1.5
[wave]
wavelength = 1.0
amplitude = 0.02
ramp_periods = 1.0
[sph]
dx = 0.05
threads = 1
[paddle]
type = "flap"
[beach]
length = 0.5
[run]
periods = 2.0
[output]
probes_x = []
fit_periods = 1.0
"""


def test_paddle_scene_runs_from_the_command_line(tmp_path, capsys):
    scene = tmp_path / "paddle.toml"
    scene.write_text(SCENE)
    out = tmp_path / "run.h5"
    assert main(["tank", "--quiet", "--config", str(scene), "--out", str(out)]) == 0
    with h5py.File(out, "r") as f:
        x = f["probes/x"][()]
        amplitude = f["probes/amplitude"][()]
        assert f.attrs["scene_scene"] == "paddle" and f.attrs["scene_absorber"] == "damping"
    # probes every λ/10 from past the flap's excursion to the end wall, one fitted amplitude each
    assert x.size >= 10 and np.allclose(np.diff(x), 0.1)
    assert amplitude.shape == x.shape and np.all(np.isfinite(amplitude))


def test_bad_paddle_input_exits_2_naming_the_key(tmp_path, capsys):
    scene = tmp_path / "paddle.toml"
    scene.write_text(SCENE)
    out = tmp_path / "run.h5"
    assert main(["tank", "--quiet", "--config", str(scene), "--out", str(out),
                 "--set", "paddle.hinge_height=0.2"]) == 2
    assert "paddle.hinge_height" in capsys.readouterr().err
    assert main(["tank", "--quiet", "--config", str(scene), "--out", str(out), "--set", "paddle.stroke=0.5"]) == 2
    assert "paddle.stroke" in capsys.readouterr().err
    assert not out.exists()
