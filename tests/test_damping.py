"""The damping (sponge) zone: the compiled relaxation against a numpy twin, its rate profile, bad input, and
the solver's fluid hook relaxing a moving fluid at the closed-form rate; the settling damping of a start:
the same closed-form rate until its end time, nothing after."""

import math

import numpy as np
import pytest

from fsiwave.sph import FLUID, WALL, Solver
from fsiwave.sph.damping import DampingZone, SettlingDamping, damping_rate, relax_velocity
from fsiwave.sph.tanks import still_water_tank


def _naive_relax(x, v, kind, dt, x0, length, sigma_max):
    out = v.copy()
    for i in range(x.shape[0]):
        if kind[i] != FLUID:
            continue
        s = min(max((x[i, 0] - x0) / length, 0.0), 1.0)
        out[i] *= math.exp(-sigma_max * s * s * dt)
    return out


def test_compiled_relaxation_matches_the_numpy_twin():
    rng = np.random.default_rng(3)
    n = 500
    x = rng.uniform(-1.0, 3.0, (n, 3))
    v = rng.normal(size=(n, 3))
    kind = rng.choice([FLUID, WALL], size=n).astype(np.int32)
    expected = _naive_relax(x, v, kind, 0.01, 0.5, 1.5, 20.0)
    relax_velocity(x, v, kind, 0.01, 0.5, 1.5, 20.0, 0)
    np.testing.assert_allclose(v, expected, rtol=1e-14, atol=0)
    # Walls and fluid before the zone keep their velocity exactly; the far end relaxes at sigma_max.
    untouched = (kind != FLUID) | (x[:, 0] <= 0.5)
    assert untouched.any() and np.array_equal(v[untouched], expected[untouched])


def test_rate_profile_rises_smoothly_from_zero():
    x = np.array([-1.0, 0.0, 0.5, 1.0, 2.0, 5.0])
    sigma = damping_rate(x, 0.0, 2.0, 8.0)
    np.testing.assert_allclose(sigma, [0.0, 0.0, 0.5, 2.0, 8.0, 8.0])
    # zero slope at the start: sigma(eps) = O(eps^2)
    assert damping_rate(1e-4, 0.0, 2.0, 8.0) == pytest.approx(8.0 * (0.5e-4) ** 2)


@pytest.mark.parametrize("kwargs, key", [(dict(length=0.0), "length"), (dict(length=-1.0), "length"),
                                          (dict(sigma_max=-1.0), "sigma_max"), (dict(dim=4), "dim"),
                                          (dict(sigma_max=math.inf), "sigma_max")])
def test_bad_zone_is_refused_naming_the_argument(kwargs, key):
    with pytest.raises(ValueError, match=key):
        DampingZone(**kwargs)


def _moving_layer():
    """A periodic free-slip layer set moving uniformly along x at 0.01 m/s: its horizontal momentum is
    conserved (the pairwise forces cancel and a free-slip bottom pushes only vertically)."""
    particles, params = still_water_tank(dim=2, length=0.2, depth=0.1, dx=0.01, freeboard=0.05, periodic=True,
                                         slip="free-slip", threads=1)
    fluid = particles.kind == FLUID
    particles.vel[fluid, 0] = 0.01
    return particles, params, fluid


def _momentum(solver, fluid):
    p = solver.particles
    return np.sum(p.mass[fluid] * p.vel[fluid, 0])


def test_solver_hook_relaxes_fluid_at_the_closed_form_rate():
    """With a zone whose rate is sigma_max everywhere (its end far before the moving layer), every step
    multiplies v by exp(-sigma dt) after the kick, so the momentum decays as exp(-sigma t)."""
    particles, params, fluid = _moving_layer()
    sigma = 50.0
    zone = DampingZone(x_start=-100.0, length=1.0, sigma_max=sigma, dim=2)
    damped = Solver(particles, params, driven=[zone])
    free = Solver(particles, params)
    t_end = 0.004
    damped.advance(t_end)
    free.advance(t_end)
    mom0 = np.sum(particles.mass[fluid] * 0.01)
    assert _momentum(free, fluid) == pytest.approx(mom0, rel=1e-3)  # wall pressure terms are not exactly pairwise
    assert _momentum(damped, fluid) / _momentum(free, fluid) == pytest.approx(math.exp(-sigma * t_end), rel=1e-3)
    assert damped.t == pytest.approx(t_end)


def test_settling_damps_at_the_closed_form_rate_until_its_end_then_not():
    """The moving layer under SettlingDamping(sigma, until): its momentum decays as exp(-sigma t) up to
    ``until`` and is conserved after it, so at 2 until it is exp(-sigma until) of the free layer's."""
    particles, params, fluid = _moving_layer()
    sigma, until = 50.0, 0.002
    settled = Solver(particles, params, driven=[SettlingDamping(sigma=sigma, until=until, dim=2)])
    free = Solver(particles, params)
    settled.advance(until)
    free.advance(until)
    assert _momentum(settled, fluid) / _momentum(free, fluid) == pytest.approx(math.exp(-sigma * until), rel=1e-3)
    ratio_at_end = _momentum(settled, fluid) / _momentum(free, fluid)
    settled.advance(2 * until)
    free.advance(2 * until)
    assert _momentum(settled, fluid) / _momentum(free, fluid) == pytest.approx(ratio_at_end, rel=1e-3)


@pytest.mark.parametrize("kwargs, key", [(dict(sigma=-1.0), "sigma"), (dict(sigma=math.nan), "sigma"),
                                          (dict(until=-0.5), "until"), (dict(dim=1), "dim")])
def test_bad_settling_is_refused_naming_the_argument(kwargs, key):
    with pytest.raises(ValueError, match=key):
        SettlingDamping(**kwargs)
