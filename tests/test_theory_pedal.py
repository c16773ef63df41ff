"""Viscous pedal-wavemaker theory: inviscid and boundary-layer limits, the field equations and boundary
conditions by finite differences, free viscous waves (Lamb; bottom Stokes layer), the paper's printed system."""

import mpmath
import numpy as np
import pytest

from fsiwave.theory import airy_deep, pedal_design, pedal_response, viscous_free_wave_omega
from fsiwave.theory.pedal import pedal_determinant

G = 9.81


def _nu(theta_big, h):
    """nu from Theta_bar = 2 nu / sqrt(g h^3)."""
    return 0.5 * theta_big * np.sqrt(G * h**3)


def _inviscid_gain(kh, omega_bar):
    # eta / y_b of the potential flow over a slipping, vertically moving bottom
    return 1.0 / abs(np.cosh(kh) - np.sinh(kh) / omega_bar**2)


@pytest.mark.parametrize("lambda_bar", [1.5, 2.0, 4.0, 10.0, 100.0])
@pytest.mark.parametrize("omega_bar", [0.5, 0.93, 1.0, 1.5])
def test_nu_zero_is_the_inviscid_potential_solution(lambda_bar, omega_bar):
    h = 0.7
    k = 2 * np.pi / (lambda_bar * h)
    omega = omega_bar * np.sqrt(G * k)
    r = pedal_response(h, lambda_bar * h, omega, 0.0, x_b=0.3, y_b=0.01)
    assert r.gain * 0.3 / 0.01 == pytest.approx(_inviscid_gain(k * h, omega_bar), rel=1e-12)
    # in phase or in antiphase with the bottom, never in between
    assert abs(np.sin(r.phase)) < 1e-12


def _asymptotic_eta(h, k, omega, nu, x_b, y_b):
    """eta to first order in the boundary layers (independent asymptotic analysis, not the 4x4 solve).
    Bed: the Stokes layer's displacement effect turns the potential's bed condition into
        Phi'(-h)/k = -i y_b - (i/alpha)(x_b - i Phi(-h)),  alpha = m/k = sqrt(1 - 2i/theta);
    surface: the viscous normal stress and the weak surface layer give, to O(theta),
        Phi'(0)/k = omega_bar^2 (i - theta)/(i + theta) Phi(0),  eta = (i + theta) Phi'(0)/k,
    theta = 2 nu k^2 / omega (the surface correction is Lamb's 2 nu k^2 damping). The corrections kept are
    O(sqrt(theta)) and O(theta); the error left is O(theta) relative (measured: proportional to nu), amplified
    near the resonance (2e-10 at Theta_bar = 2e-10, lambda/h = 1.5, omega_bar = 1)."""
    kh = k * h
    theta = 2 * nu * k * k / omega
    alpha = np.sqrt(1 - 2j / theta)
    w2 = omega**2 / (G * k) * (1j - theta) / (1j + theta)
    s, c = np.sinh(kh), np.cosh(kh)
    ratio = (w2 * s - c) / (s - w2 * c)  # Phi(-h) / (Phi'(-h)/k), Phi = P cosh k(y+h) + Q sinh k(y+h)
    q = (-1j * y_b - 1j * x_b / alpha) / (1 + ratio / alpha)
    return (1j + theta) * q * (ratio * s + c)


@pytest.mark.parametrize("lambda_bar", [2.0, 3.0, 10.0, 60.0])
def test_tiny_viscosity_deep_water_orbit_gives_e_to_the_kh(lambda_bar):
    # The deep-water orbit already moves with the potential flow at the bed, so no Stokes layer forms there and
    # the viscous correction is O(theta) (Lamb's surface damping, amplified near resonance): at
    # nu = 1e-10 sqrt(g h^3) it stays below 1e-6 for lambda/h >= 2.
    h = 2.0
    k = 2 * np.pi / (lambda_bar * h)
    nu = 1e-10 * np.sqrt(G * h**3)
    orbit = 0.01 * np.exp(-k * h)
    r = pedal_response(h, lambda_bar * h, np.sqrt(G * k), nu, orbit, orbit)
    assert r.gain == pytest.approx(np.exp(k * h), rel=1e-6)
    assert r.eta == pytest.approx(0.01, rel=1e-6)


@pytest.mark.parametrize("lambda_bar", [1.5, 2.0, 5.0, 20.0, 100.0])
@pytest.mark.parametrize("omega_bar", [0.8, 1.0, 1.3])
@pytest.mark.parametrize("x_b, y_b", [(0.0, 1e-3), (1e-3, 0.0), (1e-3, 2e-3j)])
def test_small_viscosity_matches_boundary_layer_asymptotics(lambda_bar, omega_bar, x_b, y_b):
    # The 4x4 solution against the asymptotic one at Theta_bar = 2e-12 and 2e-10, where its O(nu) error is
    # < 3e-10 while the bed-layer correction it carries is 1e-6 .. 1e-4.
    h = 1.0
    k = 2 * np.pi / (lambda_bar * h)
    omega = omega_bar * np.sqrt(G * k)
    for theta_big in (2e-12, 2e-10):
        nu = _nu(theta_big, h)
        r = pedal_response(h, lambda_bar * h, omega, nu, x_b, y_b)
        assert r.eta == pytest.approx(_asymptotic_eta(h, k, omega, nu, x_b, y_b), rel=1e-8)
    if y_b:
        # the O(sqrt(nu)) bed-layer correction is really there, well above the 1e-8 tolerance
        eta_inviscid = pedal_response(h, lambda_bar * h, omega, 0.0, x_b, y_b).eta
        assert abs(r.eta / eta_inviscid - 1) > 3e-7
        assert abs(eta_inviscid) == pytest.approx(abs(y_b) * _inviscid_gain(k * h, omega_bar), rel=1e-12)


def test_inviscid_limit_to_1e6_for_every_orbit():
    # With nu = 1e-16 sqrt(g h^3) even the O(sqrt(nu)) bed layer is ~1e-8: the solve equals the potential
    # solution |eta / y_b| = 1 / |cosh kh - (g k / w^2) sinh kh| to 1e-6 for any orbit.
    h = 1.0
    for lambda_bar in (1.5, 2.0, 4.0, 10.0, 100.0):
        for omega_bar in (0.5, 1.0, 1.5):
            k = 2 * np.pi / (lambda_bar * h)
            r = pedal_response(h, lambda_bar * h, omega_bar * np.sqrt(G * k), _nu(2e-16, h), 0.002 - 0.001j, 0.001)
            assert abs(r.eta) / 0.001 == pytest.approx(_inviscid_gain(k * h, omega_bar), rel=1e-6)


def test_deep_water_orbit_reproduces_the_airy_wave_through_the_depth():
    h, lam, a = 1.0, 3.0, 0.02
    k = 2 * np.pi / lam
    design = pedal_design(h, lam, a, nu=0.0)
    assert design.x_b == pytest.approx(a * np.exp(-k * h), rel=1e-13)
    assert design.y_b == pytest.approx(a * np.exp(-k * h), rel=1e-13)
    assert design.omega == pytest.approx(np.sqrt(G * k), rel=1e-15)
    wave = airy_deep(k, a)
    y = np.linspace(-h, 0, 9)
    assert np.allclose(design.response.u(y), wave.u(y), rtol=1e-12, atol=0)
    assert np.allclose(design.response.v(y), wave.v(y), rtol=1e-12, atol=0)
    assert np.allclose(design.response.pedal_orbit(y), wave.pedal_orbit(y), rtol=1e-12, atol=0)
    assert np.allclose(design.response.pressure(y), wave.pressure(y), rtol=1e-12, atol=0)


def test_finite_depth_resonance():
    h, lam = 1.0, 4.0
    k = 2 * np.pi / lam
    omega_free = np.sqrt(G * k * np.tanh(k * h))
    with pytest.raises(ValueError, match="resonan|singular"):
        pedal_response(h, lam, omega_free, 0.0, 0.0, 1e-3)
    # with a little viscosity the gain peaks within the viscous width of the free-wave frequency
    nu = _nu(1e-6, h)
    omega = omega_free * np.linspace(0.98, 1.02, 4001)
    gain = pedal_response(h, lam, omega, nu, 0.0, 1e-3).gain
    peak = omega[np.argmax(gain)]
    free = viscous_free_wave_omega(k, h, nu)
    assert abs(peak - free.real) < 2 * abs(free.imag) + (omega[1] - omega[0])
    assert gain.max() > 100 * _inviscid_gain(k * h, 1.0)


def _lamb_deep_water_omega(k, nu):
    """Root of Lamb's exact relation for free viscous waves on deep water (e^{sigma t}, sigma = -i omega):
    (sigma + 2 nu k^2)^2 + g k = 4 nu^2 k^4 sqrt(1 + sigma / (nu k^2))."""
    mpmath.mp.dps = 30
    k, nu = mpmath.mpf(k), mpmath.mpf(nu)

    def f(sigma):
        return (sigma + 2 * nu * k**2) ** 2 + G * k - 4 * nu**2 * k**4 * mpmath.sqrt(1 + sigma / (nu * k**2))

    sigma = mpmath.findroot(f, mpmath.mpc(-2 * nu * k**2, -mpmath.sqrt(G * k)))
    return complex(1j * sigma)


@pytest.mark.parametrize("nu", [1e-6, 1e-4, 1e-2])
def test_free_deep_water_waves_decay_as_lamb(nu):
    k, h = 1.0, 30.0  # e^{-2kh} ~ 1e-26: the bottom is invisible
    omega = viscous_free_wave_omega(k, h, nu)
    lamb = _lamb_deep_water_omega(k, nu)
    assert omega == pytest.approx(lamb, rel=1e-11)
    # the classical small-viscosity decay rate 2 nu k^2, to its O(nu^{3/2}) correction
    delta = np.sqrt(nu * k**2 / np.sqrt(G * k))
    assert -omega.imag == pytest.approx(2 * nu * k**2, rel=2 * delta)


def test_free_finite_depth_waves_add_the_bottom_stokes_layer_damping():
    # Energy argument: the bed Stokes layer dissipates (rho/2) |U_b|^2 sqrt(nu w/2) per unit area, adding
    # k sqrt(nu w / 2) / sinh(2kh) to the amplitude decay rate 2 nu k^2; the next correction is O(sqrt(nu)).
    k, h = 1.0, 1.0
    errors = []
    for nu in (1e-8, 1e-6):
        omega = viscous_free_wave_omega(k, h, nu)
        w0 = np.sqrt(G * k * np.tanh(k * h))
        rate = 2 * nu * k**2 + k * np.sqrt(nu * w0 / 2) / np.sinh(2 * k * h)
        errors.append(abs(-omega.imag / rate - 1))
        assert errors[-1] < 3 * np.sqrt(nu * k**2 / w0)
    assert errors[1] / errors[0] == pytest.approx(10.0, rel=0.2)  # the correction scales as sqrt(nu)


def test_free_wave_is_a_zero_of_the_forced_response_denominator():
    k, h, nu = 2.0, 0.5, 1e-4
    omega = viscous_free_wave_omega(k, h, nu)
    assert abs(pedal_determinant(k, h, omega, nu)) < 1e-12
    assert abs(pedal_determinant(k, h, omega.real, nu)) > 1e-6


@pytest.mark.parametrize("theta_big, lambda_bar", [(0.1, 2.0), (0.1, 4.0), (1.0, 2.0), (0.01, 3.0)])
def test_profiles_satisfy_navier_stokes_and_boundary_conditions(theta_big, lambda_bar):
    h = 1.0
    rho = 1000.0
    k = 2 * np.pi / (lambda_bar * h)
    omega = np.sqrt(G * k)
    nu = _nu(theta_big, h)
    x_b, y_b = 0.02 + 0.01j, 0.03
    r = pedal_response(h, lambda_bar * h, omega, nu, x_b, y_b)
    d = 1e-4 * h
    y = np.linspace(-h + 2 * d, -2 * d, 57)
    u, v, p = r.u(y), r.v(y), r.pressure(y, rho)

    def deriv(f, n=1):
        if n == 1:
            return (f(y + d) - f(y - d)) / (2 * d)
        return (f(y + d) - 2 * f(y) + f(y - d)) / d**2

    scale_u = omega * 0.05 * r.gain
    # continuity
    assert np.max(np.abs(1j * k * u + deriv(r.v))) < 1e-6 * k * scale_u
    # linearised momentum (p dynamic): -i w u = -i k p/rho + nu (u'' - k^2 u), -i w v = -p'/rho + nu (v'' - k^2 v)
    x_mom = -1j * omega * u + 1j * k * p / rho - nu * (deriv(r.u, 2) - k * k * u)
    y_mom = -1j * omega * v + deriv(lambda s: r.pressure(s, rho)) / rho - nu * (deriv(r.v, 2) - k * k * v)
    assert np.max(np.abs(x_mom)) < 1e-5 * omega * scale_u
    assert np.max(np.abs(y_mom)) < 1e-5 * omega * scale_u
    # no-slip at the moving bottom: (u, v) = d/dt (chi, zeta) = (w x_b, -i w y_b)
    assert r.u(-h) == pytest.approx(omega * x_b, rel=1e-12)
    assert r.v(-h) == pytest.approx(-1j * omega * y_b, rel=1e-12)
    xi_x, xi_y = r.displacement(-h)
    assert (xi_x, xi_y) == pytest.approx((1j * x_b, y_b), rel=1e-12)
    # free surface: kinematic, tangential and normal stress
    eta = r.eta
    assert r.v(0.0) == pytest.approx(-1j * omega * eta, rel=1e-12)
    du0 = (3 * r.u(0.0) - 4 * r.u(-d) + r.u(-2 * d)) / (2 * d)
    dv0 = (3 * r.v(0.0) - 4 * r.v(-d) + r.v(-2 * d)) / (2 * d)
    assert abs(du0 + 1j * k * r.v(0.0)) < 1e-5 * k * scale_u
    normal = -r.pressure(0.0, rho) + rho * G * eta + 2 * rho * nu * dv0
    assert abs(normal) < 1e-6 * rho * G * abs(eta)


def test_solution_satisfies_the_papers_printed_linear_system():
    # The paper's eq. (LinearSystem) in its basis phi = (w/k)(A cosh ky + B sinh ky),
    # psi = (w/k)(C cosh my + D sinh my); our exponential basis converts exactly. Moderate m h so cosh m h fits.
    h, lam = 1.0, 3.0
    k = 2 * np.pi / lam
    omega = 1.1 * np.sqrt(G * k)
    nu = _nu(0.3, h)
    x_b, y_b = 0.01 - 0.02j, 0.015
    r = pedal_response(h, lam, omega, nu, x_b, y_b)
    kb = k * h
    theta = 2 * nu * k * k / omega
    wbar2 = omega**2 / (G * k)
    alpha = np.sqrt(1 - 2j / theta)
    beta = 1 - 1j / theta
    mb = alpha * kb
    a1, a2, c1, c2 = r.coefficients
    b1, b2 = c1 / beta, c2 / alpha
    A, B = a1 + a2 * np.exp(-kb), a1 - a2 * np.exp(-kb)
    C, D = b1 + b2 * np.exp(-mb), b1 - b2 * np.exp(-mb)
    paper = np.array([
        [wbar2 * theta * beta, 1j, 1, -1j * wbar2 * theta * alpha],
        [0, 1j, beta, 0],
        [1j * np.cosh(kb), -1j * np.sinh(kb), -alpha * np.sinh(mb), alpha * np.cosh(mb)],
        [-1j * np.sinh(kb), 1j * np.cosh(kb), np.cosh(mb), -np.sinh(mb)],
    ])
    lhs = paper @ np.array([A, B, C, D]) / h
    assert np.allclose(lhs, [0, 0, x_b / h, y_b / h], rtol=0, atol=1e-12 * abs(y_b) / h * abs(beta))
    assert r.eta == pytest.approx(1j * B + C, rel=1e-12)  # eta = i B + C from the kinematic condition
    # The printed closed forms (eq. FunctionSolutions) give B / C = (1 + i theta)/theta, i.e. row 2 of the system:
    # that relation holds. (Their other rows do not; see docs/theory.md.)
    assert B / C == pytest.approx((1 + 1j * theta) / theta, rel=1e-12)


# --- the paper's qualitative claims about Fig. 7 and Fig. 6 (omega_bar = 1, x_b = y_b = h/24) -----------------

def _fig7(theta_big, lambda_bar):
    h = 1.0
    wavelength = lambda_bar * h
    k = 2 * np.pi / wavelength
    return pedal_response(h, wavelength, np.sqrt(G * k), _nu(theta_big, h), h / 24, h / 24)


def test_paper_claims_on_gain():
    assert 0.9 < _fig7(1e-2, 2.0).gain < 1.2  # "nearly the same as the amplitude of the pedalling motion"
    assert _fig7(1e-2, 3.0).gain > 3 * _fig7(1e-2, 2.0).gain  # "significant gain" at lambda/h = 3
    assert _fig7(1e-1, 2.0).gain < 1  # "smaller than the amplitude of the pedalling motion"
    assert _fig7(1e-1, 4.0).gain > 1.5


def test_paper_claims_on_orbit_shapes():
    y = np.linspace(-1.0, 0.0, 401)
    # hourglass: orbits shrink into a waist between the bed and the surface
    major = np.asarray(_fig7(1e-2, 2.0).orbit_ellipse(y)[0])
    assert major.min() < 0.6 * min(major[0], major[-1]) and -0.8 < y[np.argmin(major)] < -0.2
    # tornado: the principal axis passes through the vertical (slope changes sign) near y/h = -0.7
    angle = np.asarray(_fig7(1e-1, 4.0).orbit_ellipse(y)[2])[4:]
    flips = [y[4:][j] for j in range(len(angle) - 1) if abs(angle[j + 1] - angle[j]) > np.pi / 2]
    assert len(flips) == 1 and -0.8 < flips[0] < -0.65


def test_paper_claim_horizontal_velocity_peaks_below_the_surface():
    # Fig. 6(g-i): theta_bar = 0.1, lambda/h = 10, diameter 0.01 h
    h, lam = 1.0, 10.0
    k = 2 * np.pi / lam
    omega = np.sqrt(G * k)
    r = pedal_response(h, lam, omega, 0.1 * omega / (2 * k * k), 0.005, 0.005)
    y = np.linspace(-h, 0, 1001)
    u = np.abs(r.u(y))
    assert y[np.argmax(u)] < -0.1 * h and u.max() > 1.03 * u[-1]
    assert np.argmax(np.abs(r.v(y))) == len(y) - 1  # the vertical velocity is largest at the surface


@pytest.mark.parametrize("call, name", [
    (lambda: pedal_response(-1.0, 2.0, 3.0, 1e-6, 0.1, 0.1), "h"),
    (lambda: pedal_response(1.0, 0.0, 3.0, 1e-6, 0.1, 0.1), "wavelength"),
    (lambda: pedal_response(1.0, 2.0, 3.0, -1e-6, 0.1, 0.1), "nu"),
    (lambda: pedal_response(1.0, 2.0, np.nan, 1e-6, 0.1, 0.1), "omega"),
    (lambda: pedal_response(1.0, 2.0, 3.0, 1e-6, np.nan, 0.1), "x_b"),
    (lambda: pedal_response(1.0, 2.0, 3.0, 1e-6, 0.0, 0.0), "x_b"),
    (lambda: pedal_response(np.ones(2), np.ones(3), 3.0, 1e-6, 0.1, 0.1), "shapes"),
    (lambda: pedal_design(1.0, 2.0, 0.01, nu=0.0, mode="free-wave"), "nu"),
    (lambda: pedal_design(1.0, 2.0, 0.01, mode="shallow"), "mode"),
    (lambda: pedal_design(1.0, 2.0, -0.01), "amplitude"),
    (lambda: pedal_design(1.0, 2.0, 0.01, omega=3.0, omega_bar=1.0), "omega"),
    (lambda: pedal_design(1.0, 2.0, 0.01, nu=-1.0), "nu"),
    (lambda: pedal_response(1.0, 2.0, 3.0, 1e-6, 0.1, 0.1).u(0.5), "y"),
])
def test_pedal_bad_input_names_the_argument(call, name):
    with pytest.raises(ValueError, match=name):
        call()
