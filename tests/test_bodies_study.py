"""The body studies' 3D box scenes (fsiwave.studies.bodies) against closed forms, without running a tank."""

import math
from pathlib import Path

import pytest

from fsiwave.constants import GRAVITY
from fsiwave.scenes import load_config
from fsiwave.studies.bodies import box3d_scene, box3d_tank

MESH = Path(__file__).resolve().parents[1] / "experiments" / "hulls_rao" / "box_3d_032.stl"


@pytest.mark.parametrize("dx, tank, size", [
    (0.02, "compact", (0.64, 0.4, 0.24)),
    (0.01, "tight", (0.4, 0.28, 0.16)),
    (0.02, "decay", (1.6, 1.2, 0.3)),
    (0.03, "compact", (0.64, 0.4, 0.24)),  # neither side whole at 30 mm: the margins stand as given
    (0.04, "compact", (0.64, 0.36, 0.24)),  # 0.2 / 0.04 = 5: 0.1 m beside it rounds to 2 spacings
    (0.025, "compact", (0.64, 0.4, 0.24)),  # 0.32 / 0.025 = 12.8: as given; 0.2 / 0.025 = 8: 0.1 m is 4 spacings
])
def test_box3d_tank_puts_the_box_faces_halfway_between_fluid_nodes(dx, tank, size):
    length, width, depth = box3d_tank(dx, tank)
    assert (length, width, depth) == pytest.approx(size)
    for extent, side in ((length, 0.32), (width, 0.2)):
        if abs(side / dx - round(side / dx)) < 1e-9:  # then the water beside it is whole spacings too
            margin = (extent - side) / 2 / dx
            assert margin == pytest.approx(round(margin))
    with pytest.raises(ValueError, match="tank: one of"):
        box3d_tank(dx, "wide")


def test_box3d_scene_runs_for_the_asked_seconds_on_a_wave_that_fits_the_tank():
    text = box3d_scene(MESH.as_posix(), 0.02, 0.23, tank="tight", cog_offset=(0.003, 0.001), release=0.1, settle=20.0,
                       settled=False)
    config = load_config(text=text)
    length = config.tank.length
    assert (length, config.tank.width, config.tank.depth) == pytest.approx((0.4, 0.28, 0.16))
    # a 0.4 m wave's period is 0.506 s: five wavelengths make one period (0.226 s) fit in 0.23 s
    assert config.wave.wavelength == pytest.approx(length / 5)
    period = 2 * math.pi / math.sqrt(GRAVITY * 2 * math.pi / config.wave.wavelength)
    assert config.run.periods * period == pytest.approx(0.23)
    assert config.body.x == pytest.approx(length / 2)
    assert list(config.body.cog) == pytest.approx([0.003, 0.05, 0.001])
    assert config.body.release == 0.1 and config.body.settle == 20.0 and not config.sph.settle
    assert config.tank.sides == "periodic" and list(config.body.dofs) == ["heave", "roll", "pitch"]
    decay = load_config(text=box3d_scene(MESH.as_posix(), 0.02, 2.0, tank="decay", heave_offset=-0.02))
    assert decay.tank.sides == "walls" and list(decay.body.dofs) == ["heave"] and decay.body.heave_offset == -0.02
    assert decay.wave.wavelength == pytest.approx(1.6)  # a 2 s run holds a period of the tank-long wave
