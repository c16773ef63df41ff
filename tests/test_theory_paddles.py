"""Biesel paddle transfer functions and the evanescent near field: limits, quadrature and mass conservation."""

import numpy as np
import pytest
from scipy.integrate import quad

from fsiwave.theory import (
    dispersion_omega,
    flap_height_to_stroke,
    paddle_near_field,
    piston_height_to_stroke,
)

G = 9.81


def _biesel_by_quadrature(kh, profile):
    """H/S = 4 sinh kh / (sinh 2kh + 2kh) * int_0^{kh} f(s) cosh s ds, with s = k(y+h) (independent of the
    closed forms: only the general energy-flux/orthogonality result)."""
    integral, _ = quad(lambda s: profile(s / kh) * np.cosh(s), 0.0, kh, epsabs=0, epsrel=1e-13)
    return 4 * np.sinh(kh) * integral / (np.sinh(2 * kh) + 2 * kh)


@pytest.mark.parametrize("kh", [0.01, 0.3, 1.0, 2.5, 6.0])
def test_transfer_functions_match_quadrature(kh):
    assert piston_height_to_stroke(kh) == pytest.approx(_biesel_by_quadrature(kh, lambda z: 1.0), rel=1e-12)
    assert flap_height_to_stroke(kh) == pytest.approx(_biesel_by_quadrature(kh, lambda z: z), rel=1e-11)
    for hinge in (0.3, 0.8):
        flap = lambda z, l=hinge: max(z - l, 0.0) / (1 - l)  # noqa: E731
        assert flap_height_to_stroke(kh, hinge) == pytest.approx(_biesel_by_quadrature(kh, flap), rel=1e-10)


def test_transfer_function_limits():
    kh = np.array([1e-6, 1e-4])
    assert np.allclose(piston_height_to_stroke(kh) / kh, 1.0, rtol=1e-8, atol=0)
    assert np.allclose(flap_height_to_stroke(kh) / (kh / 2), 1.0, rtol=1e-8, atol=0)
    assert piston_height_to_stroke(40.0) == pytest.approx(2.0, rel=1e-15)
    assert piston_height_to_stroke(1e4) == pytest.approx(2.0, rel=1e-15)  # no overflow
    # the bottom-hinged flap approaches 2 as 2 (1 - 1/kh) in deep water
    for kh in (50.0, 500.0):
        assert flap_height_to_stroke(kh) == pytest.approx(2 * (1 - 1 / kh), rel=1e-12)
    # at a fixed stroke at the surface a raised hinge gives a profile (z - l)/(1 - l) <= z everywhere: less wave
    assert flap_height_to_stroke(1.0, 0.5) < flap_height_to_stroke(1.0, 0.0) < piston_height_to_stroke(1.0)


@pytest.mark.parametrize("paddle", ["piston", "flap"])
@pytest.mark.parametrize("kh", [0.05, 1.0, 4.0, 30.0])
def test_near_field_far_from_paddle_is_the_biesel_wave(paddle, kh):
    h, stroke = 1.3, 0.2
    k = kh / h
    omega = dispersion_omega(k, h)
    x = np.array([30.0, 31.0, 50.0]) * h
    eta = paddle_near_field(x, h, omega, stroke, paddle)
    ratio = piston_height_to_stroke(kh) if paddle == "piston" else flap_height_to_stroke(kh)
    assert np.allclose(np.abs(eta), ratio * stroke / 2, rtol=1e-10, atol=0)
    # a progressive wave e^{i(kx - wt)}
    assert eta[1] / eta[0] == pytest.approx(np.exp(1j * k * h), rel=1e-9)


@pytest.mark.parametrize("paddle, hinge", [("piston", 0.0), ("flap", 0.0), ("flap", 0.4)])
@pytest.mark.parametrize("kh", [0.05, 0.5, 1.0, 3.0, 10.0, 30.0])
def test_default_number_of_modes_converges_to_1e4(paddle, hinge, kh):
    h, stroke = 1.0, 1.0
    omega = dispersion_omega(kh / h, h)
    x = np.array([0.0, 0.01, 0.1, 1.0]) * h
    eta = paddle_near_field(x, h, omega, stroke, paddle, hinge)
    n_default = int(np.ceil(max(50, 25 * kh)))
    # the series at x = 0 converges like n^-2, so 20x the modes leaves < 1/400 of the default's error
    reference = paddle_near_field(x, h, omega, stroke, paddle, hinge, n_modes=20 * n_default)
    progressive = abs(paddle_near_field(40.0 * h, h, omega, stroke, paddle, hinge))
    assert np.max(np.abs(eta - reference)) < 1e-4 * progressive
    # and the near field is not trivial: too few modes do miss it at the paddle face when kh is not small
    if kh >= 3:
        coarse = paddle_near_field(0.0, h, omega, stroke, paddle, hinge, n_modes=n_default // 20)
        assert abs(coarse - reference[0]) > 1e-4 * progressive


@pytest.mark.parametrize("paddle, hinge, mean_profile", [("piston", 0.0, 1.0), ("flap", 0.0, 0.5),
                                                         ("flap", 0.4, 0.3)])
def test_near_field_conserves_mass(paddle, hinge, mean_profile):
    # Depth-integrated continuity: -i w int_0^X eta dx + Q(X) = Q(0) = -i w (S/2) h mean(f), where beyond the
    # evanescent zone Q(X) = (w / k) eta(X) for the progressive wave.
    h, stroke, kh = 0.8, 0.1, 1.4
    k = kh / h
    omega = dispersion_omega(k, h)
    X = 25.0 * h
    # Gauss-Legendre on panels refined geometrically towards the paddle, where the evanescent modes live
    edges = np.concatenate([[0.0], h * np.logspace(-5, 0, 11), h * np.arange(2.0, 26.0)])
    nodes, weights = np.polynomial.legendre.leggauss(30)
    lo, hi = edges[:-1, None], edges[1:, None]
    x = (0.5 * (hi - lo) * nodes + 0.5 * (hi + lo)).ravel()
    w = (0.5 * (hi - lo) * weights).ravel()
    eta = paddle_near_field(np.append(x, X), h, omega, stroke, paddle, hinge, n_modes=400)
    integral = np.sum(w * eta[:-1])
    flux_in = -1j * omega * (stroke / 2) * h * mean_profile
    balance = -1j * omega * integral + omega / k * eta[-1]
    # measured: relative mismatch < 2e-10 (400 modes: the truncated tail of sum eta_n / k_n ~ N^-3)
    assert balance == pytest.approx(flux_in, rel=1e-9)


@pytest.mark.parametrize("call, name", [
    (lambda: piston_height_to_stroke(-1.0), "kh"),
    (lambda: flap_height_to_stroke(1.0, 1.0), "hinge_height"),
    (lambda: flap_height_to_stroke(1.0, -0.1), "hinge_height"),
    (lambda: flap_height_to_stroke(np.nan), "kh"),
    (lambda: flap_height_to_stroke(np.ones(3), np.zeros(2)), "shapes"),
    (lambda: paddle_near_field(-1.0, 1.0, 2.0, 0.1), "x"),
    (lambda: paddle_near_field(1.0, 1.0, 2.0, 0.1, paddle="wedge"), "paddle"),
    (lambda: paddle_near_field(1.0, 0.0, 2.0, 0.1), "h"),
    (lambda: paddle_near_field(1.0, 1.0, 2.0, 0.1, n_modes=-3), "n_modes"),
])
def test_paddle_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()
