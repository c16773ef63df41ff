"""Hard cases at reduced size (full sizes: ``experiments/sph/stability.py``, table in docs/stability.md).

Each case must run to its end (or, past breaking, may stop with the solver's diagnosis naming the step
and time); every particle must stay inside the solver box and none leak through the bed; the fluid
volume Σm/ρ must stay within 0.5 % (weak compressibility at Mach ≤ 0.1 allows about 1 % density
change, the measured drifts are 3–6·10⁻⁴); and the fluid may not gain more energy than the moving
walls did work on it (the scheme only dissipates). The slamming drop is checked against free fall.
Time-step safety: a user step above the stable limit is refused.
"""

import math
import pathlib

import numpy as np
import pytest

from fsiwave.studies.hard_cases import breaking_diameter, pedal_overrides, run_tank, slamming_drop

G = 9.81
STEEP = dict(depth=0.5, wavelength=1.0, steepness=0.10, dx=0.05, periods=2.5, ramp=1.0, fit=1.0)


def _check_sound(r, may_stop=False, still_gain=0.0):
    """The common requirements of a hard case (see the module docstring); ``still_gain`` (J/m): what the same
    tank gains in still water over the same time, the settled start's residual."""
    if may_stop and r["status"] != "complete":
        assert "step" in r["status"] and "t =" in r["status"], r["status"]
    else:
        assert r["status"] == "complete", r["status"]
    assert r["max_outside_domain"] == 0
    assert r.get("leaked_max", 0) == 0
    assert r["volume_drift"] < 5e-3, r["volume_drift"]
    if "wall_work" in r:
        assert r["energy_gained"] - still_gain <= r["wall_work"] + 1e-9 * max(1.0, abs(r["wall_work"])), r
    if r["status"] == "complete" and "amplitude" in r:
        assert math.isfinite(r["amplitude"]) and r["amplitude"] > 0
    assert math.isfinite(r["fluid_y_max"]) and r["fluid_y_max"] < r["domain_y"][1]


def test_steep_pedal_wave_just_below_breaking():
    r = run_tank("steep", pedal_overrides(**STEEP))
    _check_sound(r)
    assert r["steepness_target"] == pytest.approx(0.10) and r["steepness_target"] < r["miche_limit"]


def test_pedal_drive_past_breaking_runs_or_stops_with_a_diagnosis():
    base = pedal_overrides(**STEEP)
    r = run_tank("breaking", pedal_overrides(**STEEP, **{"wave.pedal_diameter": breaking_diameter(base)}))
    # the linear theory predicts H/λ = 0.18 for the prescribed orbit (its diameter is rounded to 1 µm)
    assert r["theory_amplitude"] * 2 / 1.0 == pytest.approx(0.18, rel=1e-4)
    _check_sound(r, may_stop=True)


def test_pedal_forcing_at_the_finite_depth_resonance():
    """The bed's work here is small (0.02 J/m over 2.5 periods at four particles over the depth), so the
    settled start's own residual counts: the same tank in still water (same c0) gains 0.008 J/m over the same
    time, and the wave's tank gains 1.08 times the bed's work in all; the budget holds for what the wave
    adds beyond the still tank (the lattice start's release, 1.0 J/m, would exceed it fifty times)."""
    kh = 2 * math.pi * 0.1
    overrides = pedal_overrides(0.1, 1.0, 0.02, 0.025, 2.5, ramp=1.0, fit=1.0, **{
        "wave.omega_bar": round(math.sqrt(math.tanh(kh)), 9), "wave.mode": '"free-wave"'})
    r = run_tank("resonance", overrides)
    still = run_tank("resonance, still", overrides + ["wave.amplitude=0", f"sph.c0={r['c0']!r}"])
    assert abs(still["wall_work"]) < 1e-9 and still["t_end"] == pytest.approx(r["t_end"], rel=0.01)
    assert abs(still["energy_gained"]) < 0.5 * r["wall_work"]  # a residual, not the lattice start's release
    _check_sound(r, still_gain=max(0.0, still["energy_gained"]))
    # the drive really is at ω² = g k tanh(kh)
    assert 2 * math.pi / r["period"] == pytest.approx(math.sqrt(G * 2 * math.pi * math.tanh(kh)), rel=1e-8)


def test_very_shallow_tank():
    r = run_tank("shallow", pedal_overrides(0.05, 2.0, 0.005, 0.0125, 1.5, ramp=0.5, fit=1.0))
    _check_sound(r)


def test_steep_paddle_wave():
    r = run_tank("paddle", ["tank.kind=\"paddle\"", "tank.depth=0.5", "tank.length=3.0", "wave.wavelength=1.0",
                            "wave.amplitude=0.05", "wave.ramp_periods=1.0", "sph.dx=0.1", "sph.threads=1",
                            "run.periods=2.5", "output.fit_periods=1.0", "output.probes_x=[0.75, 1.0, 1.25]",
                            "paddle.type=\"piston\""])
    _check_sound(r)


def test_slamming_drop_falls_freely_then_is_stopped_by_the_water():
    drop, dx, h_factor = 0.2, 0.04, 1.3
    r = slamming_drop(dx=dx, drop=drop, t_end=0.45)
    _check_sound(r)
    free_fall = math.sqrt(2 * G * drop)
    # before the kernel support (2 h) reaches the water the box is in free fall; it can never be faster
    untouched = math.sqrt(2 * G * (drop - 2 * h_factor * dx))
    assert untouched <= -r["min_heave_velocity"] <= 1.02 * free_fall, (r["min_heave_velocity"], free_fall)
    assert r["peak_force_over_weight"] > 1.0  # the water decelerates it
    assert r["max_submergence_over_draft"] < 3.0  # it does not sink through the tank


def test_a_user_step_above_the_stable_limit_is_refused():
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.config import load_config
    from fsiwave.sph import Solver

    scene = build_scene(load_config(overrides=pedal_overrides(0.1, 1.0, 0.01, 0.025, 2.0, ramp=1.0, fit=1.0)
                                    + ['wave.start="rest"']))
    solver = Solver(scene.particles, scene.params, driven=list(scene.driven))
    limit = solver.stable_dt()
    h = scene.params.smoothing_length
    # the limit is the acoustic CFL condition at rest (no flow, no acceleration yet)
    assert limit == pytest.approx(scene.params.cfl * h / scene.params.c0, rel=1e-12)
    for bad in (2.0 * limit, 1.01 * limit, 0.0, -limit, math.nan):
        with pytest.raises(ValueError, match="dt: .* must be positive and at most the stable step"):
            solver.step(bad)
    assert solver.n_steps == 0 and solver.t == 0.0  # refused steps change nothing
    assert solver.step(0.5 * limit) == 0.5 * limit
    np.testing.assert_array_less(solver.stable_dt(), 1.0001 * limit)


def test_body_in_steep_waves_pitches_and_stays_sound():
    hull = pathlib.Path(__file__).resolve().parents[1] / "experiments" / "hulls_rao" / "box_030.stl"
    body = [f'body.mesh="{hull}"', "body.draft=0.08", "body.cog=[0.0, 0.05]", "body.x=0.5"]
    r = run_tank("body", pedal_overrides(0.3, 1.0, 0.08, 0.025, 2.0, ramp=1.0, fit=1.0, **{
        "tank.length": 2.0, "output.probes_x": "[0.25, 1.25, 1.75]"}) + body)
    _check_sound(r)
    assert 0.0 < r["body_pitch_max_deg"] < 45.0  # it moves, and does not capsize
    assert 0.0 < r["body_heave_range"] < 0.3  # it neither sticks nor leaves the 0.3 m deep tank


@pytest.mark.parametrize("name, overrides", [
    ("resonance", pedal_overrides(0.1, 1.0, 0.02, 0.025, 2.5, ramp=1.0, fit=1.0, **{
        "wave.omega_bar": round(math.sqrt(math.tanh(2 * math.pi * 0.1)), 9), "wave.mode": '"free-wave"'})),
    ("shallow", pedal_overrides(0.05, 2.0, 0.005, 0.0125, 1.5, ramp=0.5, fit=1.0)),
])
def test_the_lattice_start_breaks_the_energy_budget_the_settled_start_keeps(name, overrides):
    """The wrong answer the budget above excludes: the same tanks started on the unsettled lattice gain more
    energy than the bed gives them (the lattice creeping into the scheme's own equilibrium, docs/sph.md)."""
    r = run_tank(name, overrides + ["sph.settle=false"])
    assert r["status"] == "complete"
    assert r["energy_gained"] > 1.5 * r["wall_work"], r
