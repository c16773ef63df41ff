"""The simulation loop with an analytic stand-in solver: sampling, steady fit, run file, SIGINT, restart.

The stand-in's surface is the ramped linear wave η = r(t) A cos(kx − ωt) (+ a mean level), so the
loop's fit must return A at every probe and the phase −kx (closed form), independently of any SPH.
"""

import math
import os
import signal

import h5py
import numpy as np
import pytest

from fsiwave.errors import SimulationError
from fsiwave.io.runfile import read_run
from fsiwave.motions import Ramp
from fsiwave.scenes.base import Scene
from fsiwave.scenes.config import load_config
from fsiwave.simulation import Simulation
from fsiwave.sph.state import FLUID, Particles

A, WAVELENGTH = 0.013, 2.0
K = 2 * math.pi / WAVELENGTH
OMEGA = math.sqrt(9.81 * K)
PERIOD = 2 * math.pi / OMEGA


class WaveSolver:
    """Implements the solver interface the simulation uses, with an exact ramped Airy surface."""

    dt = PERIOD / 400

    def __init__(self, particles, params, driven):
        self.particles = particles
        self.params = params
        self.driven = driven
        self.t = 0.0
        self.n_steps = 0
        self.ramp = Ramp(2 * PERIOD)
        self.fail_at = params.get("fail_at", math.inf) if isinstance(params, dict) else math.inf

    def advance(self, t_end):
        if t_end > self.fail_at:
            raise SimulationError(f"particle escaped at t = {t_end:.3f} s")
        self.n_steps += int(math.ceil((t_end - self.t) / self.dt - 1e-9))
        self.t = t_end

    def surface_elevation(self, x, z=None):
        x = np.asarray(x, dtype=float)
        return self.ramp.factor(self.t)[0] * A * np.cos(K * x - OMEGA * self.t) + 1e-4

    def energy(self):
        return {"kinetic": 0.5 * A ** 2, "potential": 0.25}

    def probe(self, points):
        return np.zeros_like(points), np.zeros(points.shape[0])

    def save_checkpoint(self, path):
        with h5py.File(path, "w") as f:
            f.attrs["t"], f.attrs["n_steps"] = self.t, self.n_steps

    @classmethod
    def from_checkpoint(cls, path, driven):
        solver = cls(_particles(), {}, driven)
        with h5py.File(path, "r") as f:
            solver.t, solver.n_steps = float(f.attrs["t"]), int(f.attrs["n_steps"])
        return solver


def _particles(n=10):
    return Particles(pos=np.random.default_rng(0).random((n, 2)) * [2.0, -0.2], vel=np.zeros((n, 2)),
                     rho=np.full(n, 1000.0), pressure=np.zeros(n), mass=np.full(n, 0.4),
                     kind=np.full(n, FLUID, dtype=np.int32))


def _scene(tmp_path, *overrides, params=None):
    config = load_config(overrides=["run.periods=6", "output.fit_periods=3", "wave.ramp_periods=2",
                                    "output.probes_x=[0.2, 0.9, 1.7]", "output.snapshot_every=2",
                                    "output.profile_x=1.0", "output.profile_points=4",
                                    f"output.file='{tmp_path / 'run.h5'}'", *overrides])
    return Scene(config=config, particles=_particles(), params=params or {}, driven=(), omega=OMEGA,
                 period=PERIOD, t_end=config.run.periods * PERIOD, probes_x=np.array(config.output.probes_x),
                 target_amplitude=A, theory_amplitude=A, level_x=np.linspace(0, 2, 8, endpoint=False),
                 bottom_y=-0.3, info={"scene": "test"})


def test_loop_fits_the_exact_wave_and_writes_the_run_file(tmp_path):
    scene = _scene(tmp_path)
    result = Simulation(scene, progress=False, solver_factory=WaveSolver).run()
    np.testing.assert_allclose(result.amplitude, A, rtol=1e-6)
    # η = a cos(kx − ωt) = Re(a e^{ikx} e^{−iωt}): the fitted phase at probe x is +kx (mod 2π).
    np.testing.assert_allclose(np.angle(np.exp(1j * (result.phase - K * scene.probes_x))), 0.0, atol=1e-6)
    assert result.time[0] == 0.0 and result.time[-1] == pytest.approx(6 * PERIOD)
    np.testing.assert_allclose(np.diff(result.time), PERIOD / 40)  # default sample_dt = T/40
    run = read_run(tmp_path / "run.h5")
    np.testing.assert_allclose(run.amplitude, A, rtol=1e-6)
    assert run.attrs["status"] == "complete" and run.attrs["steady"]
    assert run.attrs["particles"] == 10 and run.attrs["steps"] == result.steps > 0
    assert load_config(text=run.config_text) == scene.config
    np.testing.assert_allclose(run.snapshot_times, [2 * PERIOD, 4 * PERIOD, 6 * PERIOD, 6 * PERIOD])
    assert run.profile_vel.shape == (run.time.size, 4, 2)
    np.testing.assert_allclose(run.diagnostics["mean_level"], 1e-4, atol=A / 8 + 1e-12)
    np.testing.assert_allclose(run.diagnostics["mean_level"][-10:], 1e-4, atol=1e-12)  # 8 points over λ, after the ramp
    assert np.all(run.diagnostics["leaked"] == 0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.h5"]


def test_a_failed_run_leaves_no_file(tmp_path):
    scene = _scene(tmp_path, params={"fail_at": 3 * PERIOD})
    with pytest.raises(SimulationError, match="escaped"):
        Simulation(scene, progress=False, solver_factory=WaveSolver).run()
    assert list(tmp_path.iterdir()) == []


def test_sigint_checkpoints_and_marks_the_run_interrupted_then_restart_completes(tmp_path):
    def interrupt_once(sim, t):
        if t > 4.5 * PERIOD and not getattr(sim, "_sent", False):
            sim._sent = True
            os.kill(os.getpid(), signal.SIGINT)

    scene = _scene(tmp_path, "run.checkpoint_every=2")
    with pytest.raises(KeyboardInterrupt):
        Simulation(scene, progress=False, solver_factory=WaveSolver, callbacks=[interrupt_once]).run()
    checkpoint = tmp_path / "run.checkpoint.h5"
    assert checkpoint.is_file()
    run = read_run(tmp_path / "run.h5")
    assert run.attrs["status"] == "interrupted"
    t_stop = run.time[-1]
    assert 4.5 * PERIOD < t_stop < 4.6 * PERIOD  # stopped at the next sample, not at the end
    with h5py.File(checkpoint) as f:
        assert f.attrs["t"] == pytest.approx(t_stop)

    resumed = _scene(tmp_path, f"run.restart='{checkpoint}'", "output.file='" + str(tmp_path / "run2.h5") + "'")
    result = Simulation(resumed, progress=False, solver_factory=WaveSolver).run()
    assert result.status == "complete"
    assert result.time[0] == 0.0 and result.time[-1] == pytest.approx(6 * PERIOD)
    dt = np.diff(result.time)
    np.testing.assert_allclose(dt, dt.mean(), rtol=1e-6)  # the history continues across the restart
    np.testing.assert_allclose(result.amplitude, A, rtol=1e-6)


def test_restart_from_a_missing_checkpoint_is_an_error(tmp_path):
    scene = _scene(tmp_path, f"run.restart='{tmp_path / 'none.h5'}'")
    with pytest.raises(SimulationError, match="run.restart"):
        Simulation(scene, progress=False, solver_factory=WaveSolver).run()
    assert not (tmp_path / "run.h5").exists()


class _Recorder:
    def arrays(self):
        return {"time": np.arange(3.0), "motion": np.zeros((3, 6))}

    @staticmethod
    def columns():
        return {"motion": ("x", "y", "z", "roll", "pitch", "yaw")}


class _Body:
    indices = np.zeros(0, dtype=int)
    recorder = _Recorder()


def test_driven_groups_with_a_recorder_are_written_under_body(tmp_path):
    scene = _scene(tmp_path)
    scene = Scene(**{**scene.__dict__, "driven": (_Body(),)})
    Simulation(scene, progress=False, solver_factory=WaveSolver).run()
    with h5py.File(tmp_path / "run.h5") as f:
        assert f["body/time"].shape == (3,) and f["body/motion"].shape == (3, 6)
        assert list(f["body/motion"].attrs["columns"]) == ["x", "y", "z", "roll", "pitch", "yaw"]
