"""Still water in a tank settles to the hydrostatic state: p = rho g depth, flat surface, no leak, mass exact."""

import numpy as np
import pytest

from fsiwave.sph import FLUID, Solver
from fsiwave.sph.tanks import still_water_tank

RHO, G = 1000.0, 9.81


def _check_column(s, x_line, z_line, depth, dx, dim):
    # pressure on a vertical line away from the free surface, i.e. below the surface layer where the
    # kernel is truncated (2h = 3 dx at h = 1.5 dx, plus 2 dx), and 2 dx above the bottom
    y = -np.arange(5 * dx, depth - 2 * dx + 1e-9, dx)
    pts = np.c_[np.full(y.size, x_line), y] if dim == 2 else np.c_[np.full(y.size, x_line), y, np.full(y.size, z_line)]
    _, p = s.probe(pts)
    rel = p / (RHO * G * (-y)) - 1.0
    return rel


@pytest.mark.parametrize("kernel, h_factor", [("wendland", 1.5)])
def test_hydrostatic_tank_2d(kernel, h_factor):
    # h = 1.5 dx: at h = 1.3 dx the Wendland gradient moment on a lattice is 0.974 and the settled
    # pressure sits about 2 % above rho g d (see docs/sph.md); the test checks the recommended setting.
    dx, depth, length = 0.01, 0.2, 0.4
    parts, prm = still_water_tank(2, length=length, depth=depth, dx=dx, kernel=kernel, h_factor=h_factor, alpha=0.02)
    s = Solver(parts, prm)
    mass0 = parts.mass[parts.kind == FLUID].sum()
    e0 = s.energy()["total"]
    s.advance(1.5)
    rel = _check_column(s, 0.5 * length, None, depth, dx, 2)
    assert np.all(np.abs(rel) < 0.01), rel
    eta = s.surface_elevation(np.linspace(0.1, 0.3, 5))
    assert np.all(np.abs(eta) < 0.5 * dx), eta / dx
    P = s.particles
    fl = P.kind == FLUID
    assert P.pos[fl, 1].min() > -depth, "fluid particle below the bottom wall"
    assert P.pos[fl, 0].min() > 0.0 and P.pos[fl, 0].max() < length, "fluid particle through a side wall"
    assert P.mass[fl].sum() == mass0
    # no energy source: the total (kinetic + potential + elastic) cannot grow
    assert s.energy()["total"] <= e0 + 1e-6 * abs(e0)


def test_hydrostatic_tank_3d_periodic_across():
    dx, depth, length, width = 0.02, 0.2, 0.24, 0.24
    parts, prm = still_water_tank(3, length=length, depth=depth, width=width, dx=dx, h_factor=1.5, alpha=0.02)
    s = Solver(parts, prm)
    s.advance(0.6)
    rel = _check_column(s, 0.5 * length, 0.5 * width, depth, dx, 3)
    assert np.all(np.abs(rel) < 0.01), rel
    eta = s.surface_elevation([0.08, 0.12, 0.16], [0.06, 0.12, 0.18])
    assert np.all(np.abs(eta) < 0.5 * dx), eta / dx
    P = s.particles
    fl = P.kind == FLUID
    assert P.pos[fl, 1].min() > -depth
    assert P.pos[fl, 0].min() > 0.0 and P.pos[fl, 0].max() < length


def test_surface_gauge_on_a_resting_lattice():
    """Directly after setup the lattice surface is at y = 0 exactly; the gauge must find it within 0.1 dx."""
    dx = 0.01
    for kernel in ("wendland", "cubic"):
        parts, prm = still_water_tank(2, length=0.3, depth=0.1, dx=dx, kernel=kernel)
        s = Solver(parts, prm)
        eta = s.surface_elevation(np.linspace(0.05, 0.25, 9))
        assert np.all(np.abs(eta) < 0.1 * dx), (kernel, eta / dx)


def test_the_first_step_starts_from_the_equation_of_state_pressure():
    # the solver sorts the particles into cell order before the first force evaluation; every fluid particle
    # must then carry the pressure of its own density (a mask taken before the sort left a fifth of them at 0)
    from fsiwave.sph.eos import pressure_from_density

    parts, prm = still_water_tank(2, length=0.4, depth=0.2, dx=0.02, h_factor=2.0)
    order = np.random.default_rng(3).permutation(parts.n)  # a start that is certainly not in cell order
    shuffled = type(parts)(**{name: getattr(parts, name)[order] for name in
                              ("pos", "vel", "rho", "pressure", "mass", "kind", "normal", "group")})
    s = Solver(shuffled, prm)
    fluid = s.kind == FLUID
    expected = pressure_from_density(s.rho[fluid], prm.eos, prm.rho0, prm.c0, prm.gamma)
    np.testing.assert_allclose(s.p[fluid], expected, rtol=1e-12)
    assert np.all(s.p[fluid] > 0)
