"""The RAO study's library pieces (fsiwave.rao.reference_errors, point_summary, window_raos, reference_inputs,
run_points) against closed forms and limits, without running a tank."""

import math
from pathlib import Path

import numpy as np
import pytest

from fsiwave.analysis.rao import RAOPoint
from fsiwave.rao import (load_study, point_config, point_summary, reference_errors, reference_inputs, run_points,
                         window_raos)
from fsiwave.sweep import _write_point, point_path, sweep_points

SCENE = Path(__file__).resolve().parents[1] / "experiments" / "rao" / "rao_box.toml"


def _ref(method, omega, heave, heave_phase, pitch, pitch_phase):
    return RAOPoint(omega=omega, period=2 * math.pi / omega, wavelength=1.0, method=method, incident_amplitude=1.0,
                    heave_amplitude=heave, heave_phase=heave_phase, pitch_amplitude=pitch, pitch_phase=pitch_phase,
                    fit_residual=0.0, particles=0, steps=0, wall_seconds=0.0)


def test_reference_errors_take_the_nearest_point_of_the_wavemakers_own_reference():
    reference = [_ref("bem2d-pedal", 7.0, 1.2, 10.0, 3.0, -170.0), _ref("bem2d-pedal", 8.0, 0.5, 0.0, 1.0, 0.0),
                 _ref("bem2d", 7.05, 2.0, 0.0, 2.0, 0.0)]
    row = {"method": "pedal", "omega": 7.1, "heave_amplitude": 0.9, "heave_phase": 25.0, "pitch_amplitude": 2.4,
           "pitch_phase": 170.0}
    out = reference_errors(row, reference)
    assert out["reference_method"] == "bem2d-pedal"  # not the paddle's bem2d row, though it is nearer in ω
    assert out["heave_ref"] == 1.2 and out["pitch_ref"] == 3.0
    assert out["heave_error"] == pytest.approx(0.9 / 1.2 - 1)
    assert out["pitch_error"] == pytest.approx(2.4 / 3.0 - 1)
    assert out["heave_phase_diff_deg"] == pytest.approx(15.0)
    assert out["pitch_phase_diff_deg"] == pytest.approx(-20.0)  # 170 − (−170) = 340, wrapped
    paddle = reference_errors({**row, "method": "paddle"}, reference)
    assert paddle["reference_method"] == "bem2d" and paddle["heave_error"] == pytest.approx(-0.55)
    held = reference_errors({**row, "pitch_amplitude": 0.0}, [_ref("bem2d-pedal", 7.0, 1.2, 10.0, 0.0, 0.0)])
    assert held["pitch_error"] is None and held["heave_error"] == pytest.approx(-0.25)  # pitch held: no error
    with pytest.raises(ValueError, match="no bem2d-pedal or bem3d row"):
        reference_errors(row, reference[2:])


def test_point_summary_counts_both_runs_and_writes_nan_as_none():
    reference = [_ref("bem2d", 6.0, 1.0, 0.0, 2.0, 0.0)]
    row = {"method": "paddle", "omega": 6.0, "wavelength": 1.2, "heave_amplitude": 1.1, "heave_phase": 5.0,
           "pitch_amplitude": 1.5, "pitch_phase": -5.0, "returned_fraction": math.nan, "steady": True,
           "particles": 1000, "steps": 300, "particles_free": 900, "steps_free": 200, "wall_seconds": 12.0,
           "wall_seconds_free": 8.04}
    out = point_summary(row, reference, 0.3)
    assert out["lambda_over_L"] == pytest.approx(4.0)
    assert out["particle_steps"] == 1000 * 300 + 900 * 200  # the body run and the body-free run
    assert out["wall_s"] == 20.0
    assert out["returned_fraction"] is None and out["calibration_gain"] is None  # NaN and absent alike
    assert out["heave_error"] == pytest.approx(0.1) and out["pitch_error"] == pytest.approx(-0.25)
    assert out["steady"] is True and out["method"] == "paddle"
    assert "heave_error" not in point_summary(row, [], 0.3)  # no reference computed: no errors


def test_reference_inputs_of_the_box_are_its_displaced_section_with_g_on_the_axis():
    base = load_study(SCENE, overrides=["sph.dx=0.05", "sph.settle=false"])
    inputs, length = reference_inputs(base)
    mass = 1000.0 * 0.3 * 0.08  # displaced section (kg/m) at the 0.08 m draft
    assert inputs["mass"] == pytest.approx(mass, rel=1e-6)
    assert inputs["cog"] == pytest.approx([0.0, -0.03], abs=1e-7)  # 0.05 m above the keel at y = -0.08
    # the solid section's inertia about G: its own plus the parallel-axis term to G 0.03 m below mid-height
    assert inputs["inertia_pitch"] == pytest.approx(mass * (0.3 ** 2 + 0.16 ** 2) / 12 + mass * 0.03 ** 2, rel=1e-5)
    assert length == pytest.approx(0.3, rel=1e-6)


def test_run_points_reads_back_a_stored_point_and_gives_the_reference_at_its_own_omega(tmp_path):
    base = load_study(SCENE, overrides=["sph.dx=0.05", "sph.settle=false", "sweep.wavelengths=[6.0]"])
    point = sweep_points(base, "pedal")[0]
    omega = point_config(base, point, 3, 0.3)[1]["omega"]
    stored = {"method": "pedal", "omega": omega, "heave_amplitude": 0.97}
    _write_point(point_path(tmp_path, point), point, stored)  # a stored point is not run again
    result = run_points(base, tmp_path, method="pedal")
    assert result.rows == [stored] and result.paths == {}
    [ref] = result.reference  # at the point's ω only, no dense curve
    assert ref.method == "bem2d-pedal" and ref.omega == omega
    # λ/L = 20: the box rides the long wave, |z|/a -> 1
    assert ref.heave_amplitude == pytest.approx(1.0, abs=0.02)
    assert run_points(base, tmp_path, method="pedal", reference=False).reference == []


def test_window_raos_of_records_whose_response_builds_up(tmp_path):
    omega, k, a = 7.0, 5.0, 0.004
    period = 2 * math.pi / omega
    t = np.linspace(0.0, 24 * period, 24 * 40 + 1)
    growth = np.where(t < 12.5 * period, 0.5, 1.0)  # the body's response doubles after 12.5 periods
    motion = np.zeros((t.size, 6))
    motion[:, 1] = growth * 1.2 * a * np.cos(omega * t + 0.3)
    motion[:, 4] = growth * 3.0 * k * a * np.sin(omega * t)
    path = tmp_path / "pedal_000_L1.npz"
    np.savez(path, free_time=t, free_eta=(a * np.cos(omega * t))[:, None], motion_time=t, motion=motion,
             fig_omega=omega, fig_k=k)
    out = window_raos(path, [(6, 12), (13, 24), (18, 30)])
    assert list(out) == ["6-12", "13-24"]  # the run ends before 30 periods
    assert out["6-12"] == pytest.approx([0.6, 1.5], rel=1e-6)
    assert out["13-24"] == pytest.approx([1.2, 3.0], rel=1e-6)
