"""RAOs recovered from synthetic body-motion and wave records built from known responses."""

import math

import numpy as np
import pytest

from fsiwave.analysis.rao import (CSV_COLUMNS, RAOPoint, incident_from_probe, incident_from_separation,
                                  motion_rao, motion_rao_from_columns, points_from_section, read_rao_csv,
                                  write_rao_csv)
from fsiwave.analysis.reflection import separate_two_probes, wavenumber
from fsiwave.theory import bem2d

DEPTH = 0.5
OMEGA = 2 * np.pi / 1.1
A_WAVE = 0.012
X_BODY = 2.0


def _records(heave_rao, pitch_per_ka, surge_rao, n_periods=12, per_period=60, drift=2e-3):
    k = wavenumber(OMEGA, DEPTH)
    period = 2 * np.pi / OMEGA
    t = np.arange(n_periods * per_period) * period / per_period
    inc_body = A_WAVE * np.exp(1j * k * X_BODY)  # Re(a e^{i(kx - ωt)}) at the body centre

    def wave(c):
        return np.real(c * np.exp(-1j * OMEGA * t))

    heave = -0.03 + wave(heave_rao * inc_body)
    pitch = wave(pitch_per_ka * k * inc_body)
    surge = X_BODY + drift * t + wave(surge_rao * inc_body)
    return t, k, heave, pitch, surge


def test_recovers_known_raos_and_phases():
    h_rao, p_rao, s_rao = 1.3 * np.exp(-0.4j), 0.8 * np.exp(1.2j), 0.5 * np.exp(2.0j)
    t, k, heave, pitch, surge = _records(h_rao, p_rao, s_rao)
    inc = A_WAVE * np.exp(1j * k * X_BODY)
    res = motion_rao(t, heave, pitch, OMEGA, inc, DEPTH, surge=surge)
    assert res.heave == pytest.approx(h_rao, abs=1e-9)
    assert res.pitch == pytest.approx(p_rao, abs=1e-9)
    assert res.surge == pytest.approx(s_rao, abs=1e-9)
    assert res.surge_fit.drift == pytest.approx(2e-3, rel=1e-6)
    assert res.steady
    point = res.to_point("sph", particles=1000, steps=5000, wall_seconds=12.5)
    assert point.heave_amplitude == pytest.approx(1.3)
    assert point.heave_phase == pytest.approx(math.degrees(-0.4))
    assert point.pitch_amplitude == pytest.approx(0.8)
    assert point.pitch_phase == pytest.approx(math.degrees(1.2))
    assert point.wavelength == pytest.approx(2 * np.pi / k)
    assert point.incident_amplitude == pytest.approx(A_WAVE)


def test_incident_amplitude_from_body_free_probe_and_from_separation():
    k = wavenumber(OMEGA, DEPTH)
    t = np.arange(600) * (2 * np.pi / OMEGA) / 50
    x_probe = 0.7
    eta = np.real(A_WAVE * np.exp(1j * (k * x_probe - OMEGA * t)))
    inc, fit = incident_from_probe(t, eta, x_probe, X_BODY, OMEGA, DEPTH)
    assert inc == pytest.approx(A_WAVE * np.exp(1j * k * X_BODY), abs=1e-12)
    # with a reflected wave the probe alone is wrong, the separation is right
    x = np.array([0.7, 0.7 + 0.2 * 2 * np.pi / k])
    refl = 0.3 * A_WAVE * np.exp(0.5j)
    eta2 = np.real((A_WAVE * np.exp(1j * k * x) + refl * np.exp(-1j * k * x)) * np.exp(-1j * OMEGA * t[:, None]))
    sep = separate_two_probes(t, eta2, x, OMEGA, DEPTH)
    assert incident_from_separation(sep, X_BODY) == pytest.approx(A_WAVE * np.exp(1j * k * X_BODY), abs=1e-10)


def test_long_wave_reference_points_follow_the_surface():
    beam, draft = 0.4, 0.1
    mass = 1000.0 * beam * draft
    kh = 0.08
    k = kh / DEPTH
    omega = np.sqrt(9.81 * k * np.tanh(kh))
    res = bem2d.section_rao(bem2d.rectangle(beam, draft), np.array([omega]), DEPTH, mass, (0.0, -0.02),
                            mass * 0.02)
    (point,) = points_from_section(res)
    assert point.method == "bem2d"
    assert point.heave_amplitude == pytest.approx(1.0, abs=0.01)
    assert point.heave_phase == pytest.approx(0.0, abs=1.0)
    assert point.pitch_amplitude == pytest.approx(1.0, abs=0.01)
    assert point.pitch_phase == pytest.approx(90.0, abs=1.0)


def test_csv_round_trip_and_columns(tmp_path):
    assert CSV_COLUMNS == ("omega", "period", "wavelength", "method", "incident_amplitude", "heave_amplitude",
                           "heave_phase", "pitch_amplitude", "pitch_phase", "fit_residual", "particles", "steps",
                           "wall_seconds")
    pts = [RAOPoint(5.0, 2 * np.pi / 5, 1.9, "sph", 0.01, 1.1, -12.0, 0.9, 80.0, 0.02, 12345, 6789, 33.3),
           RAOPoint(6.0, 2 * np.pi / 6, 1.5, "bem2d", 1.0, 0.7, -30.0, 1.2, 95.0, 0.0, 0, 0, 0.1)]
    path = tmp_path / "rao.csv"
    write_rao_csv(path, pts)
    assert path.read_text().splitlines()[0] == ",".join(CSV_COLUMNS)
    assert read_rao_csv(path) == pts


def test_bad_input_named(tmp_path):
    t, k, heave, pitch, surge = _records(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="incident"):
        motion_rao(t, heave, pitch, OMEGA, 0.0, DEPTH)
    with pytest.raises(ValueError, match="period"):
        motion_rao(t, heave, pitch, OMEGA, 0.01, DEPTH, t_start=t[-1] - 0.3)
    path = tmp_path / "bad.csv"
    path.write_text("omega,period\n1,2\n")
    with pytest.raises(ValueError, match="missing CSV column"):
        read_rao_csv(path)


def test_from_recorder_columns():
    h_rao, p_rao, s_rao = 0.9 * np.exp(0.3j), 1.1 * np.exp(1.4j), 0.4 * np.exp(-2.0j)
    t, k, heave, pitch, surge = _records(h_rao, p_rao, s_rao)
    motion = np.zeros((t.size, 6))
    motion[:, 0], motion[:, 1], motion[:, 4] = surge, heave, pitch
    res = motion_rao_from_columns(t, motion, OMEGA, A_WAVE * np.exp(1j * k * X_BODY), DEPTH)
    assert (res.heave, res.pitch, res.surge) == pytest.approx((h_rao, p_rao, s_rao), abs=1e-9)
    with pytest.raises(ValueError, match="motion"):
        motion_rao_from_columns(t, motion[:, :3], OMEGA, A_WAVE, DEPTH)


def test_given_wavenumber_overrides_dispersion():
    k_deep = OMEGA ** 2 / 9.81
    t, k, heave, pitch, surge = _records(1.0, 1.0, 1.0)
    inc = A_WAVE * np.exp(1j * k * X_BODY)
    res = motion_rao(t, heave, pitch, OMEGA, inc, DEPTH, k=k_deep)
    assert res.k == k_deep and res.pitch == pytest.approx(k / k_deep, rel=1e-9)
    with pytest.raises(ValueError, match="k must"):
        motion_rao(t, heave, pitch, OMEGA, inc, DEPTH, k=-1.0)


def test_time_domain_pipeline_reproduces_reference_phases():
    # motions synthesised from a frequency-domain reference (crest at x_G = X_BODY at t = 0 there)
    # and analysed like SPH records give back the reference's CSV row
    beam, draft = 0.4, 0.1
    mass = 1000.0 * beam * draft
    k = 2 * np.pi / 1.2
    omega = np.sqrt(9.81 * k * np.tanh(k * DEPTH))
    poly = bem2d.rectangle(beam, draft, center_x=X_BODY)
    ref = bem2d.section_rao(poly, np.array([omega]), DEPTH, mass, (X_BODY, -0.02), mass * 0.003,
                            panels_per_wavelength=30)
    (expected,) = points_from_section(ref)
    t = np.arange(900) * (2 * np.pi / omega) / 60
    inc = A_WAVE * np.exp(1j * ref.k[0] * X_BODY)  # Re(a e^{i(kx - ωt)}) at x = X_BODY

    def record(c):
        return np.real(c * inc * np.exp(-1j * omega * t))

    res = motion_rao(t, record(ref.rao[0, 1]), record(ref.rao[0, 2]), omega, inc, DEPTH)
    got = res.to_point("bem2d")
    for name in ("heave_amplitude", "heave_phase", "pitch_amplitude", "pitch_phase", "wavelength"):
        assert getattr(got, name) == pytest.approx(getattr(expected, name), rel=1e-6, abs=1e-6)


def test_reference_points_take_heave_and_pitch_from_the_six_modes_of_a_3d_result():
    from types import SimpleNamespace

    # HullRAO order: surge, heave, sway, roll, pitch, yaw; pitch per ka = |θ| / k
    result = SimpleNamespace(omega=np.array([6.0]), k=np.array([4.0]), rao=np.array([[0.3, 0.5j, 0.0, 0.0, 2.0, 0.1]]))
    (point,) = points_from_section(result, method="bem3d")
    assert point.heave_amplitude == pytest.approx(0.5) and point.heave_phase == pytest.approx(90.0)
    assert point.pitch_amplitude == pytest.approx(0.5) and point.pitch_phase == pytest.approx(0.0)
    assert point.wavelength == pytest.approx(2 * math.pi / 4.0)
