"""Bad input and runtime failures give clear errors naming the cause (and the step and time at runtime)."""

import numpy as np
import pytest

from fsiwave.errors import SimulationError
from fsiwave.sph import FLUID, Solver, SPHParams, fluid_block, sound_speed
from fsiwave.sph.tanks import still_water_tank


def small_tank(**kw):
    return still_water_tank(2, length=0.2, depth=0.1, dx=0.01, threads=1, **kw)


def test_params_validate_fields():
    with pytest.raises(ValueError, match="dx"):
        SPHParams(dx=-1.0)
    with pytest.raises(ValueError, match="kernel"):
        SPHParams(kernel="gauss")
    with pytest.raises(ValueError, match="eos"):
        SPHParams(eos="ideal")
    with pytest.raises(ValueError, match="gravity"):
        SPHParams(dim=3)  # 2D defaults for gravity/domain do not fit 3D
    with pytest.raises(ValueError, match="periodic"):
        SPHParams(periodic=(False, True))
    with pytest.raises(ValueError, match="domain_max"):
        SPHParams(domain_min=(0, 0), domain_max=(1, -1))
    with pytest.raises(ValueError, match="slip"):
        SPHParams(slip="partial")
    assert SPHParams(dx=0.02, h_factor=1.5).smoothing_length == pytest.approx(0.03)


def test_sound_speed_rule():
    assert sound_speed(0.5) == pytest.approx(10 * np.sqrt(9.81 * 0.5))
    assert sound_speed(0.5, u_max=5.0) == pytest.approx(50.0)
    with pytest.raises(ValueError, match="depth"):
        sound_speed(-1.0)


def test_particles_outside_domain_are_rejected():
    parts, prm = small_tank()
    parts.pos[3, 1] = 5.0
    with pytest.raises(ValueError, match="outside the domain"):
        Solver(parts, prm)


def test_spacing_larger_than_depth_is_rejected():
    with pytest.raises(ValueError, match="dx"):
        fluid_block((0, -0.005), (0.2, 0.0), 0.01, 1000.0, 9.81, 0.0, 10.0)
    # one particle layer of water in a solver
    prm = SPHParams(dx=0.01, c0=10.0, domain_min=(0, -0.1), domain_max=(0.2, 0.1), periodic=(False, False))
    fl = fluid_block((0, -0.01), (0.2, 0.0), 0.01, 1000.0, 9.81, 0.0, 10.0)
    with pytest.raises(ValueError, match="dx"):
        Solver(fl, prm)


def test_too_small_sound_speed_is_rejected():
    parts, prm = small_tank(c0=3.0)
    with pytest.raises(ValueError, match="c0"):
        Solver(parts, prm)


def test_nan_input_is_rejected():
    parts, prm = small_tank()
    parts.vel[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        Solver(parts, prm)


def test_runtime_nan_names_cause_step_and_time(tmp_path):
    parts, prm = small_tank()
    s = Solver(parts, prm)
    for _ in range(5):
        s.step()
    ck = tmp_path / "last.h5"
    s.save_checkpoint(ck)
    s.v[s.inv[0], 0] = np.nan  # corrupt one fluid particle (public index 0) behind the solver's back
    with pytest.raises(SimulationError, match=r"NaN.*step 6 \(t = "):
        s.step()
    # the last checkpoint is intact and resumes
    r = Solver.from_checkpoint(ck)
    assert r.n_steps == 5
    r.step()


def test_escaping_particle_names_cause_step_and_time():
    parts, prm = small_tank()
    fl = np.flatnonzero(parts.kind == FLUID)
    top = fl[np.argmax(parts.pos[fl, 1])]
    s = Solver(parts, prm)
    s.v[s.inv[top], 1] = 8.0  # a splash: leaves the open top of the box (0.1 m above) within 0.02 s
    with pytest.raises(SimulationError, match=r"particle %d \(fluid\) left the domain.*step \d+ \(t = " % top):
        s.advance(1.0)


def test_corrupt_checkpoint_is_rejected(tmp_path):
    parts, prm = small_tank()
    s = Solver(parts, prm)
    ck = tmp_path / "c.h5"
    s.save_checkpoint(ck)
    import h5py

    with h5py.File(ck, "r+") as f:
        f["state/x"][0, 0] += 1.0
    with pytest.raises(ValueError, match="checksum"):
        Solver.from_checkpoint(ck)
    with pytest.raises(ValueError, match="does not exist"):
        Solver.from_checkpoint(tmp_path / "missing.h5")
