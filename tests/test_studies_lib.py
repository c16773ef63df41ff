"""The studies' shared runners and helpers (fsiwave.studies, fsiwave.analysis.harmonics.zero_crossing_period):
their closed-form parts and their refusals, without running a tank."""

import math

import numpy as np
import pytest

from fsiwave.analysis.harmonics import zero_crossing_period
from fsiwave.sph import SPHParams
from fsiwave.studies.hard_cases import miche_limit, outside_domain
from fsiwave.studies.radiation import fit_sin_cos, forced_radiation


def test_zero_crossing_period_of_a_decaying_sine_on_an_uneven_clock():
    rng = np.random.default_rng(3)
    t = np.sort(rng.uniform(0.0, 5.0, 4000))
    period = 0.946
    y = np.exp(-0.3 * t) * np.sin(2 * math.pi * t / period + 0.4)
    measured, crossings = zero_crossing_period(t, y)
    assert measured == pytest.approx(period, rel=1e-4)
    assert len(crossings) == 10  # two per period over 5 s, the first at (π − 0.4) T / 2π
    assert crossings[0] == pytest.approx((math.pi - 0.4) / (2 * math.pi) * period, abs=1e-3)
    assert math.isnan(zero_crossing_period(t, np.ones_like(t))[0])  # no crossing: no period


def test_fit_sin_cos_recovers_the_coefficients_of_a_known_signal():
    t = np.linspace(0.0, 3.0, 301) ** 1.1  # not uniform
    coef = fit_sin_cos(t, 0.7 * np.sin(4.0 * t) - 0.2 * np.cos(4.0 * t) + 0.05, 4.0)
    np.testing.assert_allclose(coef, [0.7, -0.2, 0.05], atol=1e-12)


def test_outside_domain_counts_only_the_bounded_axes():
    params = SPHParams(dim=2, dx=0.01, domain_min=(0.0, -1.0), domain_max=(1.0, 0.5), periodic=(True, False))
    pos = np.array([[0.5, 0.0], [1.5, 0.0], [-0.2, 0.0], [0.5, 0.6], [0.5, -1.1]])
    assert outside_domain(params, pos) == 2  # x is periodic: only the two beyond y's bounds count


def test_miche_limit_is_the_deep_water_limit_in_deep_water():
    assert miche_limit(10.0, 1.0) == pytest.approx(0.142)
    assert miche_limit(0.01, 1.0) == pytest.approx(0.142 * math.tanh(2 * math.pi * 0.01))


@pytest.mark.parametrize("kwargs, message", [
    (dict(mode="surge"), "mode: must be 'heave' or 'pitch'"),
    (dict(periods=2.0), "periods: at least 3"),
])
def test_forced_radiation_refuses_what_it_cannot_fit(kwargs, message):
    with pytest.raises(ValueError, match=message):
        forced_radiation(6.7, **kwargs)
