"""Dispersion relation and Airy kinematics against high-precision references, limits and field equations."""

import mpmath
import numpy as np
import pytest

from fsiwave.theory import (
    airy,
    airy_deep,
    dispersion_k,
    dispersion_omega,
    evanescent_wavenumbers,
    group_speed,
    orbit_ellipse,
    wavelength_from_period,
)

G = 9.81
mpmath.mp.dps = 40


def _mp_omega(k, h):
    return float(mpmath.sqrt(G * mpmath.mpf(k) * mpmath.tanh(mpmath.mpf(k) * h)))


@pytest.mark.parametrize("h", [0.37, 1.0, 25.0])
def test_dispersion_both_directions_match_40_digit_reference(h):
    h_over_lambda = np.logspace(-3, 1, 161)
    k = 2 * np.pi * h_over_lambda / h
    omega_ref = np.array([_mp_omega(ki, h) for ki in k])
    assert np.max(np.abs(dispersion_omega(k, h) / omega_ref - 1)) < 1e-14
    assert np.max(np.abs(dispersion_k(omega_ref, h) / k - 1)) < 1e-12


def test_dispersion_k_is_vectorised_over_omega_and_depth():
    omega = np.array([[0.5], [2.0], [7.0]])
    h = np.array([0.01, 1.0, 300.0])
    k = dispersion_k(omega, h)
    assert k.shape == (3, 3)
    assert np.allclose(G * k * np.tanh(k * h), omega**2, rtol=1e-13, atol=0)


def test_dispersion_limits():
    omega = 3.0
    assert dispersion_k(omega, np.inf) == pytest.approx(omega**2 / G, rel=1e-15)
    assert dispersion_k(omega, 100.0) == pytest.approx(omega**2 / G, rel=1e-15)  # kh ~ 92
    h = 1e-4
    k = dispersion_k(omega, h)
    kh = k * h
    # k sqrt(g h) / omega = sqrt(kh / tanh kh) = 1 + (kh)^2/6 - (kh)^4/40 + O(kh^6)
    assert k * np.sqrt(G * h) / omega == pytest.approx(1 + kh**2 / 6 - kh**4 / 40, rel=1e-13)


def test_group_speed_limits_and_derivative():
    k, h = 1.3, 0.8
    dk = 1e-6 * k
    numerical = (dispersion_omega(k + dk, h) - dispersion_omega(k - dk, h)) / (2 * dk)
    assert group_speed(k, h) == pytest.approx(numerical, rel=1e-8)
    assert group_speed(k, np.inf) == pytest.approx(0.5 * np.sqrt(G / k), rel=1e-15)


def test_wavelength_from_period_deep_water():
    assert wavelength_from_period(2.0, np.inf) == pytest.approx(G * 4.0 / (2 * np.pi), rel=1e-14)


def test_evanescent_roots_solve_their_equation_in_their_intervals():
    omega, h = np.array([0.3, 2.0, 12.0]), 1.5
    kn = evanescent_wavenumbers(omega, h, 50)
    assert kn.shape == (3, 50)
    n = np.arange(1, 51)
    x = kn * h
    assert np.all(x > (n - 0.5) * np.pi) and np.all(x < n * np.pi)
    for i, w in enumerate(omega):
        y = w**2 * h / G
        for m in (0, 1, 9, 49):
            # 40-digit root of x tan x = -y in ((n - 1/2) pi, n pi), written as x = n pi - eps
            n_pi = mpmath.pi * (m + 1)
            eps = mpmath.findroot(lambda e: e - mpmath.atan(y / (n_pi - e)), mpmath.atan(y / n_pi))
            assert kn[i, m] == pytest.approx(float((n_pi - eps) / h), rel=1e-14)


@pytest.mark.parametrize("bad, name", [
    (dict(omega=-1.0, h=1.0), "omega"), (dict(omega=1.0, h=-2.0), "h"), (dict(omega=np.nan, h=1.0), "omega"),
    (dict(omega=1.0, h=0.0), "h"), (dict(omega=np.ones(3), h=np.ones(2)), "shapes"),
    (dict(omega=np.array([1 + 1j]), h=1.0), "omega"), (dict(omega="fast", h=1.0), "omega"),
])
def test_dispersion_bad_input_names_the_argument(bad, name):
    with pytest.raises(ValueError, match=name):
        dispersion_k(**bad)


def test_dispersion_omega_bad_k():
    with pytest.raises(ValueError, match="k"):
        dispersion_omega(0.0, 1.0)
    with pytest.raises(ValueError, match="g"):
        dispersion_omega(1.0, 1.0, g=-9.81)


# --- Airy kinematics -------------------------------------------------------------------------------------------

def test_airy_wave_satisfies_field_equations_and_boundary_conditions():
    h, k, a = 2.0, 1.7, 0.05
    w = airy(h, k, a)
    y = np.linspace(-h + 1e-3, -1e-3, 41)
    dy = 1e-5
    du = (w.u(y + dy) - w.u(y - dy)) / (2 * dy)
    dv = (w.v(y + dy) - w.v(y - dy)) / (2 * dy)
    scale = a * w.omega * k
    assert np.max(np.abs(1j * k * w.u(y) + dv)) < 1e-8 * scale  # continuity
    assert np.max(np.abs(1j * k * w.v(y) - du)) < 1e-8 * scale  # irrotational
    assert np.allclose(w.u(y), 1j * k * w.potential(y), rtol=1e-13)
    assert abs(w.v(-h)) < 1e-15 * a * w.omega  # impermeable bottom
    assert w.v(0.0) == pytest.approx(-1j * w.omega * a, rel=1e-13)  # kinematic: v = d(eta)/dt
    # dynamic: -i omega phi + g eta = 0 at y = 0, and p = rho g eta there
    assert -1j * w.omega * w.potential(0.0) + G * a == pytest.approx(0, abs=1e-14)
    assert w.pressure(0.0, rho=1025.0) == pytest.approx(1025.0 * G * a, rel=1e-13)
    assert w.omega**2 == pytest.approx(G * k * np.tanh(k * h), rel=1e-14)
    assert w.wavelength == pytest.approx(2 * np.pi / k) and w.period == pytest.approx(2 * np.pi / w.omega)
    assert w.phase_speed == pytest.approx(w.omega / k)


def test_airy_large_kh_equals_deep_form_without_overflow():
    k, a = 2.0, 0.1
    finite, deep = airy(400.0, k, a), airy_deep(k, a)
    y = np.array([0.0, -0.5, -3.0, -399.0])
    assert np.all(np.isfinite(finite.u(y)))
    assert np.allclose(finite.u(y), deep.u(y), rtol=1e-13, atol=0)
    assert np.allclose(finite.orbit_semi_axes(y), a * np.exp(k * y), rtol=1e-13, atol=0)
    assert airy(5.0, k, a, deep=True).omega == pytest.approx(np.sqrt(G * k), rel=1e-15)


def test_airy_orbits_are_clockwise_ellipses_with_the_semi_axes():
    w = airy(1.0, 2.0, 0.1)
    y = np.linspace(-1, 0, 11)
    xi_x, xi_y = w.displacement(y)
    major, minor, angle = orbit_ellipse(xi_x, xi_y)
    horizontal, vertical = w.orbit_semi_axes(y)
    assert np.allclose(major, horizontal, rtol=1e-12)
    assert np.allclose(-minor, vertical, rtol=1e-12, atol=1e-15)  # clockwise for a wave travelling to +x
    assert np.allclose(angle, 0.0, atol=1e-12)
    assert w.elevation(0.0, 0.0) == pytest.approx(0.1)
    assert w.elevation(w.wavelength / 4, 0.0) == pytest.approx(0.0, abs=1e-15)


def test_orbit_ellipse_of_a_tilted_ellipse():
    # x = 2 cos t cos a - 0.5 sin t sin a, y = 2 cos t sin a + 0.5 sin t cos a, counter-clockwise
    a = 0.4
    xi_x = 2 * np.cos(a) - 0.5j * np.sin(a)
    xi_y = 2 * np.sin(a) + 0.5j * np.cos(a)
    major, minor, angle = orbit_ellipse(xi_x, xi_y)
    assert (major, minor, angle) == pytest.approx((2.0, 0.5, a), rel=1e-13)


def test_airy_bad_input():
    with pytest.raises(ValueError, match="amplitude"):
        airy(1.0, 1.0, -0.1)
    with pytest.raises(ValueError, match="h"):
        airy(-1.0, 1.0, 0.1)
    with pytest.raises(ValueError, match="y"):
        airy(1.0, 1.0, 0.1).u(-2.0)
