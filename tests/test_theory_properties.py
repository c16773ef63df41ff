"""Property tests of the pedal theory across the design space: lambda/h 1.5..100, Theta_bar 1e-5..1,
omega_bar 0.5..1.5 — finite results, boundary conditions, design o response = identity."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fsiwave.theory import (
    PedalGroups,
    dispersion_omega,
    pedal_design,
    pedal_dimensional,
    pedal_groups,
    pedal_response,
    sph_effective_viscosity,
)

G = 9.81
lambda_bars = st.floats(1.5, 100.0)
log_Thetas = st.floats(-5.0, 0.0)
omega_bars = st.floats(0.5, 1.5)
depths = st.floats(0.05, 50.0)


@settings(max_examples=150, deadline=None)
@given(h=depths, lambda_bar=lambda_bars, log_Theta=log_Thetas, omega_bar=omega_bars,
       mode=st.sampled_from(["deep-water", "free-wave"]))
def test_design_then_response_is_the_identity(h, lambda_bar, log_Theta, omega_bar, mode):
    wavelength, omega, nu = pedal_dimensional(h, lambda_bar, omega_bar, 10.0**log_Theta)
    amplitude = 0.01 * h
    design = pedal_design(h, wavelength, amplitude, omega=omega, nu=nu, mode=mode)
    assert np.isfinite(design.x_b) and np.isfinite(design.y_b)
    assert design.x_b == design.y_b  # both modes use a circular orbit
    again = pedal_response(h, wavelength, omega, nu, design.x_b, design.y_b)
    assert abs(again.eta) == pytest.approx(amplitude, rel=1e-9)
    assert again.eta == pytest.approx(amplitude, rel=1e-9)  # the crest at x = 0, t = 0
    assert again.condition_number < 1e8


@settings(max_examples=150, deadline=None)
@given(h=depths, lambda_bar=lambda_bars, log_Theta=log_Thetas, omega_bar=omega_bars,
       x_b=st.complex_numbers(max_magnitude=1.0, allow_nan=False, allow_infinity=False),
       y_b=st.complex_numbers(min_magnitude=1e-3, max_magnitude=1.0, allow_nan=False, allow_infinity=False))
def test_response_is_finite_and_meets_its_boundary_conditions(h, lambda_bar, log_Theta, omega_bar, x_b, y_b):
    wavelength, omega, nu = pedal_dimensional(h, lambda_bar, omega_bar, 10.0**log_Theta)
    x_b, y_b = 0.01 * h * x_b, 0.01 * h * y_b
    r = pedal_response(h, wavelength, omega, nu, x_b, y_b)
    y = np.linspace(-h, 0.0, 101)
    u, v = r.u(y), r.v(y)
    assert np.all(np.isfinite(u)) and np.all(np.isfinite(v)) and np.isfinite(r.eta)
    assert np.isfinite(r.gain) and np.isfinite(r.phase)
    scale = omega * max(abs(x_b), abs(y_b)) * max(1.0, r.gain)
    assert abs(u[0] - omega * x_b) < 1e-9 * scale  # no-slip at the moving bed
    assert abs(v[0] + 1j * omega * y_b) < 1e-9 * scale
    assert abs(v[-1] + 1j * omega * r.eta) < 1e-9 * scale  # kinematic surface condition
    # the orbit profiles are bounded by a few times the larger of the bottom and surface motion
    assert np.max(np.abs(u)) < 10 * scale


@pytest.mark.parametrize("lambda_bar", [1.5, 2.0, 10.0, 100.0])
@pytest.mark.parametrize("Theta", [1e-5, 1e-2, 1.0])
def test_free_wave_mode_uses_the_finite_depth_frequency(lambda_bar, Theta):
    h = 1.0
    wavelength = lambda_bar * h
    nu = 0.5 * Theta * np.sqrt(G * h**3)
    design = pedal_design(h, wavelength, 0.02, nu=nu, mode="free-wave")
    assert design.omega == pytest.approx(dispersion_omega(2 * np.pi / wavelength, h), rel=1e-15)
    assert abs(design.response.eta) == pytest.approx(0.02, rel=1e-9)
    assert design.mode == "free-wave" and design.nu == nu and design.k == pytest.approx(2 * np.pi / wavelength)


def test_design_accepts_omega_bar_and_reports_its_groups():
    h, wavelength = 0.5, 2.0
    d = pedal_design(h, wavelength, 0.01, omega_bar=0.9, nu=1e-4)
    k = 2 * np.pi / wavelength
    assert d.omega == pytest.approx(0.9 * np.sqrt(G * k))
    assert d.omega_bar == pytest.approx(0.9)
    groups = pedal_groups(h, wavelength, d.omega, d.nu)
    assert isinstance(groups, PedalGroups)
    assert groups.k_bar == pytest.approx(k * h)
    assert groups.lambda_bar == pytest.approx(4.0)
    assert groups.omega_bar == pytest.approx(0.9)
    assert groups.theta_bar == pytest.approx(2 * 1e-4 * k * k / d.omega)
    assert groups.Theta_bar == pytest.approx(2e-4 / np.sqrt(G * h**3))
    # Theta_bar = theta_bar omega_bar / k_bar^{3/2} (the paper's identity)
    assert groups.Theta_bar == pytest.approx(groups.theta_bar * groups.omega_bar / groups.k_bar**1.5, rel=1e-13)
    assert pedal_dimensional(h, 4.0, 0.9, groups.Theta_bar) == pytest.approx((wavelength, d.omega, 1e-4))


def test_sph_effective_viscosity():
    assert sph_effective_viscosity(0.01, 0.02, 30.0, 2) == pytest.approx(0.01 * 0.02 * 30.0 / 8)
    assert sph_effective_viscosity(0.01, 0.02, 30.0, 3) == pytest.approx(0.01 * 0.02 * 30.0 / 10)
    with pytest.raises(ValueError, match="dim"):
        sph_effective_viscosity(0.01, 0.02, 30.0, 1)
    with pytest.raises(ValueError, match="alpha"):
        sph_effective_viscosity(-0.01, 0.02, 30.0, 2)
    with pytest.raises(ValueError, match="smoothing_length"):
        sph_effective_viscosity(0.01, 0.0, 30.0, 2)


def test_pedal_response_broadcasts_over_parameters():
    h = 1.0
    omega = np.sqrt(G * 2 * np.pi / np.array([2.0, 3.0, 4.0]))
    r = pedal_response(h, np.array([2.0, 3.0, 4.0]), omega, 1e-3, 0.01, 0.01)
    single = [pedal_response(h, lam, w, 1e-3, 0.01, 0.01).eta for lam, w in zip([2.0, 3.0, 4.0], omega)]
    assert np.allclose(r.eta, single, rtol=1e-13, atol=0)
    assert np.shape(r.u(np.zeros(3))) == (3,)


@pytest.mark.parametrize("call, name", [
    (lambda: pedal_groups(1.0, 2.0, 3.0, -1e-6), "nu"),
    (lambda: pedal_groups(1.0, -2.0, 3.0, 1e-6), "wavelength"),
    (lambda: pedal_groups(np.ones(2), 2.0, np.ones(3), 1e-6), "shapes"),
    (lambda: pedal_dimensional(1.0, 0.0, 1.0, 0.1), "lambda_bar"),
    (lambda: pedal_dimensional(1.0, 2.0, np.nan, 0.1), "omega_bar"),
    (lambda: pedal_dimensional(1.0, 2.0, 1.0, -0.1), "Theta_bar"),
])
def test_groups_bad_input_names_the_argument(call, name):
    with pytest.raises(ValueError, match=name):
        call()
