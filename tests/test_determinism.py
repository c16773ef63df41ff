"""Determinism: the same scene and seed give the same run, bit for bit, on the same machine; and the
size of the difference between one and two numba threads (``[sph] threads``).

With one thread every loop runs in one order, so two runs must agree exactly. With two threads numba
splits the particle loops between threads; each particle still sums its own neighbours in list order,
so the particle updates do not depend on the split, but loops that reduce over particles (energy
sums, wall power) may add in another order. Measured (2D pedal tank, 280 particles, 1250 steps): the
particle states and surface records are identical with one and two threads, the kinetic-energy
diagnostic differs by about 1e-16 J/m (a few ulps); see docs/stability.md ("Determinism").
"""

import os
import subprocess
import sys

import numba
import numpy as np
import pytest

from fsiwave.scenes import build_scene
from fsiwave.scenes.config import load_config
from fsiwave.simulation import Simulation

TINY = [
    "tank.depth=0.1", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0.005", "wave.ramp_periods=0.25",
    "sph.dx=0.025", "run.periods=1.25", "output.fit_periods=1.0", "output.probes_x=[0.25, 0.75]", "run.seed=7",
]


def _run(threads, extra=()):
    config = load_config(overrides=TINY + [f"sph.threads={threads}", *extra])
    sim = Simulation(build_scene(config), write=False, progress=False)
    result = sim.run()
    return result, sim.solver


def test_same_config_and_seed_give_bitwise_the_same_run():
    first, solver_a = _run(1)
    second, solver_b = _run(1)
    assert first.steps == second.steps
    np.testing.assert_array_equal(first.time, second.time)
    np.testing.assert_array_equal(first.eta, second.eta)
    np.testing.assert_array_equal(first.amplitude, second.amplitude)
    for name, values in first.diagnostics.items():
        np.testing.assert_array_equal(values, second.diagnostics[name], err_msg=name)
    np.testing.assert_array_equal(solver_a.particles.pos, solver_b.particles.pos)
    np.testing.assert_array_equal(solver_a.particles.vel, solver_b.particles.vel)


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs two numba threads")
def test_two_threads_give_the_same_particles_and_diagnostics_to_round_off():
    one, solver_1 = _run(1)
    two, solver_2 = _run(2)
    assert solver_2.threads == 2
    assert one.steps == two.steps
    scale = float(np.max(np.abs(one.eta)))
    eta_diff = float(np.max(np.abs(one.eta - two.eta)))
    pos_diff = float(np.max(np.abs(solver_1.particles.pos - solver_2.particles.pos)))
    energy = one.diagnostics["energy_kinetic"]
    energy_diff = float(np.max(np.abs(energy - two.diagnostics["energy_kinetic"])))
    print(f"1 vs 2 threads after {one.steps} steps: max |d eta| = {eta_diff:.3g} m (wave {scale:.3g} m), "
          f"max |d pos| = {pos_diff:.3g} m, max |d E_kin| = {energy_diff:.3g} J/m of {np.max(energy):.3g}")
    # the particle updates do not depend on the split between threads: identical states and surfaces
    np.testing.assert_array_equal(solver_1.particles.pos, solver_2.particles.pos)
    np.testing.assert_array_equal(one.eta, two.eta)
    # only the reductions over particles (energy sums) add in another order: a few ulps of the total
    assert energy_diff <= 1e-13 * float(np.max(energy))
    work_diff = np.abs(one.diagnostics["energy_wall_work"] - two.diagnostics["energy_wall_work"])
    assert float(np.max(work_diff)) <= 1e-12 * float(np.max(np.abs(one.diagnostics["energy_wall_work"])))


_RUN_AND_HASH = """
import hashlib, sys
from fsiwave.scenes import build_scene
from fsiwave.scenes.config import load_config
from fsiwave.simulation import Simulation
sim = Simulation(build_scene(load_config(overrides=sys.argv[1:])), write=False, progress=False)
result = sim.run()
p = sim.solver.particles
print(hashlib.sha256(p.pos.tobytes() + p.vel.tobytes() + result.eta.tobytes()).hexdigest())
"""


def test_a_run_repeats_bit_for_bit_whether_its_kernels_were_compiled_or_loaded_from_the_cache(tmp_path):
    """The first process compiles every kernel into an empty cache, the second loads them from it.

    With numba's ``fastmath=True`` (reassociation with contraction and approximate functions) the two
    differed on this scene (the particle states after 1250 steps; 0.3-0.7 % in the default scene's
    amplitude), as they did with reassociation plus either of the other two: numba optimises a parallel
    loop differently when it compiles it in-process and when it loads it from its cache.
    fsiwave.sph.jit keeps the flag set under which both give the same bits.
    """
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba-cache"))
    overrides = TINY + ["sph.threads=1"]

    def digest():
        out = subprocess.run([sys.executable, "-c", _RUN_AND_HASH, *overrides], env=env, check=True,
                             capture_output=True, text=True)
        return out.stdout.strip().splitlines()[-1]

    compiled = digest()
    assert any((tmp_path / "numba-cache").rglob("*.nbi")), "the first run wrote no cache"
    loaded = digest()
    assert compiled == loaded
