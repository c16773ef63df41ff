"""RAO points: relaxation zone against its closed form, body attachment, the warm pedal start against Airy,
one reduced SPH RAO point against the 2D linear potential-flow reference, and the command's bad input."""

from __future__ import annotations

import dataclasses
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from fsiwave.scenes import build_scene
from fsiwave.scenes.config import ConfigError, load_config
from fsiwave.sph.relaxation import RelaxationZone
from fsiwave.sph.state import FLUID, MOVING

ROOT = Path(__file__).resolve().parents[1]
BOX = ROOT / "experiments" / "hulls_rao" / "box_030.stl"  # 0.3 m long, 0.16 m high, keel at y = 0


def _zone(**kw):
    y = np.linspace(-0.3, 0.0, 31)
    args = dict(centre=1.0, half_width=0.5, sigma_max=4.0, y_grid=y, u_profile=0.1 * np.exp(3 * y) * (1 + 0.5j),
                w_profile=0.1j * np.exp(3 * y), k=3.0, omega=5.4, period_length=2.0)
    args.update(kw)
    return RelaxationZone(**args)


def test_relaxation_keeps_the_target_and_damps_the_rest_at_the_closed_form_rate():
    """v = target + d becomes target + d exp(-sigma(x) dt), sigma = sigma_max (1 - |x - c|/w)^2 (periodic)."""
    rng = np.random.default_rng(3)
    n = 400
    zone = _zone()
    x = np.zeros((n, 3))
    x[:, 0] = rng.uniform(0.0, 2.0, n)
    x[:, 1] = rng.uniform(-0.3, 0.0, n)
    t, dt = 0.37, 0.01
    target = zone.target_velocity(x[:, 0], x[:, 1], t)
    d = rng.normal(size=(n, 3))
    v = np.zeros((n, 3))
    v[:, :2] = target + d[:, :2]
    v[:, 2] = d[:, 2]
    kind = np.full(n, FLUID, dtype=np.int32)
    kind[:10] = MOVING
    v_before = v.copy()
    zone.fluid_hook(t, dt, x, v, kind)
    dist = np.abs(x[:, 0] - 1.0)
    sigma = 4.0 * np.clip(1 - dist / 0.5, 0, 1) ** 2
    expected = v_before.copy()
    f = np.exp(-sigma * dt)[:, None]
    expected[:, :2] = target + d[:, :2] * f
    expected[:, 2] = d[:, 2] * f[:, 0]
    expected[:10] = v_before[:10]  # only fluid is relaxed
    np.testing.assert_allclose(v, expected, rtol=1e-10, atol=1e-12)
    # a particle exactly on the target stays there
    on = np.zeros((1, 3))
    on[0, :2] = zone.target_velocity([1.1], [-0.1], t)[0]
    pos = np.array([[1.1, -0.1, 0.0]])
    zone.fluid_hook(t, dt, pos, on, np.array([FLUID], dtype=np.int32))
    np.testing.assert_allclose(on[0, :2], zone.target_velocity([1.1], [-0.1], t)[0], rtol=1e-6)


def test_relaxation_zone_wraps_round_a_periodic_tank_and_refuses_bad_input():
    zone = _zone(centre=0.1)
    np.testing.assert_allclose(zone.rate([1.9, 0.3]), [4.0 * (1 - 0.2 / 0.5) ** 2, 4.0 * (1 - 0.2 / 0.5) ** 2])
    with pytest.raises(ValueError, match="half_width"):
        _zone(half_width=1.5)
    with pytest.raises(ValueError, match="y_grid"):
        _zone(y_grid=np.array([0.0, -0.1]), u_profile=np.zeros(2), w_profile=np.zeros(2))
    with pytest.raises(ValueError, match="sigma_max"):
        _zone(sigma_max=-1.0)


PEDAL = f"""
[tank]
kind = "pedal"
depth = 0.3
length = 2.0
[wave]
wavelength = 1.0
amplitude = 0.0075
start = "rest"
[sph]
dx = 0.02
threads = 1
settle = false
[output]
probes_x = [1.0]
[body]
mesh = "{BOX}"
draft = 0.08
cog = [0.0, 0.05]
x = 1.15
"""


def test_attached_body_carves_exactly_its_cells_and_keeps_the_wavemaker_indices():
    """Hull ends on cell faces (x = 1.0 .. 1.3, keel at -0.08): 15 x 4 cells of fluid removed."""
    config = load_config(text=PEDAL)
    bare = build_scene(config.replace(body=type(config.body)()))
    scene = build_scene(config)
    removed = bare.n_fluid - scene.n_fluid
    assert removed == round(0.3 / 0.02) * round(0.08 / 0.02)
    bottom_old, bottom_new = bare.driven[0], scene.driven[0]
    np.testing.assert_array_equal(scene.particles.pos[bottom_new.indices], bare.particles.pos[bottom_old.indices])
    assert np.all(scene.particles.kind[bottom_new.indices] == MOVING)
    body = scene.driven[-1]
    assert np.all(scene.particles.group[body.indices] == len(scene.driven) - 1)
    assert body.mass == pytest.approx(1000.0 * 0.3 * 0.08, rel=1e-6)
    assert scene.params.domain_max[1] >= float(np.max(scene.particles.pos[body.indices, 1]))


def test_heave_offset_lowers_the_hull_and_the_carving_with_it():
    """Released one spacing (20 mm) deep, the hull's particles sit 20 mm lower than at equilibrium and one
    more row of 15 fluid cells is carved under the waterline; the body still knows its equilibrium."""
    config = load_config(text=PEDAL)
    level = build_scene(config)
    deep = build_scene(config.replace(body=dataclasses.replace(config.body, heave_offset=-0.02)))
    body_level, body_deep = level.driven[-1], deep.driven[-1]
    np.testing.assert_allclose(deep.particles.pos[body_deep.indices, 1] - level.particles.pos[body_level.indices, 1],
                               -0.02, atol=1e-12)
    assert level.n_fluid - deep.n_fluid == round(0.3 / 0.02)
    assert body_deep.hydrostatics.cog_position[1] == pytest.approx(body_level.hydrostatics.cog_position[1])
    with pytest.raises(ConfigError, match=r"^body\.heave_offset: the offset hull reaches"):
        build_scene(config.replace(body=dataclasses.replace(config.body, heave_offset=-0.25)))
    with pytest.raises(ConfigError, match=r"^body\.heave_offset: must be smaller than tank\.depth"):
        load_config(text=PEDAL, overrides=["body.heave_offset=-0.5"])


def test_attach_body_bad_input_names_the_body_key():
    with pytest.raises(ConfigError, match=r"^body\.x"):
        build_scene(load_config(text=PEDAL.replace("x = 1.15", "x = 0.05")))
    with pytest.raises(ConfigError, match=r"^body\.mesh"):
        build_scene(load_config(text=PEDAL.replace(str(BOX), str(BOX.with_name("missing.stl")))))


def test_warm_pedal_start_is_the_deep_water_airy_wave():
    """Deep-water design: the particle displacement and velocity of the start are Airy's
    (ξ_y = a e^{ky} cos kx, u = aω e^{ky} cos kx) outside the viscous boundary layers of the linear
    viscous solution (thickness √(2ν/ω) ≈ 0.012 m here at the surface and at the bottom)."""
    from fsiwave.scenes.body import start_with_pedal_wave

    config = load_config(text=PEDAL)
    bare = build_scene(config.replace(body=type(config.body)()))
    warm = start_with_pedal_wave(bare)
    fluid = np.flatnonzero(bare.particles.kind == FLUID)
    y0 = bare.particles.pos[fluid, 1]
    x0 = bare.particles.pos[fluid, 0]
    upper = (y0 > -0.15) & (y0 < -0.03)
    k, omega, a = 2 * math.pi, math.sqrt(9.81 * 2 * math.pi), 0.0075
    xi_y = warm.particles.pos[fluid, 1] - y0
    np.testing.assert_allclose(xi_y[upper], a * np.exp(k * y0[upper]) * np.cos(k * x0[upper]), atol=0.02 * a)
    u = warm.particles.vel[fluid, 0]
    np.testing.assert_allclose(u[upper], a * omega * np.exp(k * y0[upper]) * np.cos(k * x0[upper]),
                               atol=0.02 * a * omega)
    assert warm.driven[0].ramp.duration == 0.0


REDUCED = f"""
[tank]
kind = "pedal"
depth = 0.2
length = 1.8
[wave]
wavelength = 1.8
ramp_periods = 1.0
[sph]
dx = 0.025
threads = 1
[run]
periods = 5.0
[output]
fit_periods = 3.0
[body]
mesh = "{BOX}"
draft = 0.08
cog = [0.0, 0.05]
[sweep]
wavelengths = [1.8]
steepness = 0.015
run_periods = 5
fit_periods = 3
"""


def test_reduced_pedal_rao_point_against_the_periodic_linear_reference():
    """Coarse 2D box (length 12 dx, draft 3.2 dx) in a periodic pedal tank one wavelength long
    (λ/L_body = 6, ka = 0.047), no relaxation zone, so the reference is bem2d's periodic tank of the
    same length with the deep-water incident wave. Measured at the defaults: |heave|/a 1.111 against 1.108
    (+0.2 %), phase 4.8° off. Tolerance 5 % and 10°: at 3 particles over the draft the wetted depth and the
    hull's effective beam are uncertain by about dx/2, and the fit window is only 3 periods; a hull riding
    the surface (|heave|/a = 1, -9.7 % here) falls outside it, as the former default's 20 % did not."""
    from fsiwave.rao import run_rao_point
    from fsiwave.sweep import SweepPoint
    from fsiwave.theory.bem2d import section_rao

    row = run_rao_point(SweepPoint("pedal", 0, wavelength=1.8), load_config(text=REDUCED, sweep_base=True),
                        relaxation=False)
    assert row["method"] == "pedal" and row["tank_length"] == pytest.approx(1.8)
    assert row["omega"] == pytest.approx(math.sqrt(9.81 * 2 * math.pi / 1.8))
    poly = np.array([[0.15, -0.08], [0.15, 0.08], [-0.15, 0.08], [-0.15, -0.08]])
    mass = 1000.0 * 0.3 * 0.08
    inertia = mass * (0.3 ** 2 + 0.16 ** 2) / 12 + mass * 0.03 ** 2  # uniform box about G (0.05 above the keel)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = section_rao(poly, row["omega"], 0.2, mass, (0.0, -0.03), inertia, dofs=("heave", "pitch"),
                          incident="deep", tank_length=row["tank_length"])
    heave = complex(ref.rao[1])
    assert row["heave_amplitude"] == pytest.approx(abs(heave), rel=0.05)
    assert abs((row["heave_phase"] - math.degrees(np.angle(heave)) + 180) % 360 - 180) < 10
    assert 1.0 != pytest.approx(abs(heave), rel=0.05)  # the wrong answer the tolerance excludes
    assert 0 < row["incident_amplitude"] < 0.1 and math.isfinite(row["returned_fraction"])


def test_calibrated_pedal_point_meets_its_incident_target():
    """``sweep.calibrate``: the body-free run is repeated with the amplitude scaled by target / measured.
    At the default scheme the reduced tank's wave is within 3 % of its target uncalibrated, which leaves the
    calibration nothing to show; with h = 1.3 dx and α = 0.01 (one wavelength, no relaxation zone, 3 particles
    over the draft)
    it overshoots by about 20 % (gain 0.83), and calibrated the incident wave at the body must be within the
    3 % the pedal tank is asked for (the residual is the tank's departure from linearity: a beat with the free
    mode in the short fit window)."""
    from fsiwave.rao import run_rao_point
    from fsiwave.sweep import SweepPoint

    text = REDUCED.replace("steepness = 0.015", "steepness = 0.015\ncalibrate = true").replace(
        "threads = 1", "threads = 1\nh_factor = 1.3\nalpha = 0.01")
    row = run_rao_point(SweepPoint("pedal", 0, wavelength=1.8), load_config(text=text, sweep_base=True),
                        relaxation=False)
    assert row["calibration_gain"] < 0.9  # the uncalibrated wave was more than 10 % high: there was work to do
    assert abs(row["incident_error"]) < 0.03
    assert row["steps_free"] > 1.8 * row["steps"]  # both body-free runs are counted in the point's cost
    assert row["incident_amplitude"] == pytest.approx(0.5 * 0.015 * 1.8, rel=0.03)  # a = H/2, H = steepness λ


def test_rao_command_bad_input_exits_2_naming_the_key(tmp_path, capsys):
    from fsiwave.cli import main

    no_body = tmp_path / "nobody.toml"
    no_body.write_text("[sweep]\nwavelengths = [1.0]\n")
    assert main(["rao", "--config", str(no_body), "--out", str(tmp_path / "o")]) == 2
    assert "body.mesh" in capsys.readouterr().err
    no_sweep = tmp_path / "nosweep.toml"
    no_sweep.write_text(REDUCED.split("[sweep]")[0])
    assert main(["rao", "--config", str(no_sweep), "--out", str(tmp_path / "o")]) == 2
    assert "sweep.periods" in capsys.readouterr().err
    assert not (tmp_path / "o" / "rao.csv").exists()


def _fake_point(point, base=None, relaxation=True, records_dir=None, free_width=None):
    """Stand-in for a tank run: a row with every column, from the point's request alone."""
    lam = point.wavelength
    omega = math.sqrt(9.81 * 2 * math.pi / lam)
    return {"omega": omega, "period": 2 * math.pi / omega, "wavelength": lam, "method": point.method,
            "incident_amplitude": 0.007, "heave_amplitude": 1.0, "heave_phase": 5.0, "pitch_amplitude": 0.5,
            "pitch_phase": 80.0, "fit_residual": 0.01, "particles": 10, "steps": 20, "wall_seconds": 1.0,
            "incident_error": 0.01, "returned_fraction": 0.1}


def test_rao_command_writes_csv_h5_and_figure_with_the_reference(tmp_path, monkeypatch):
    import h5py

    import fsiwave.rao.study as rao_study
    from fsiwave.analysis.rao import CSV_COLUMNS, read_rao_csv
    from fsiwave.cli import main

    calls = []

    def counting(point, *args, **kwargs):
        calls.append(point.key)
        return _fake_point(point, *args, **kwargs)

    monkeypatch.setattr(rao_study, "run_rao_point", counting)
    scene = tmp_path / "box.toml"
    scene.write_text(REDUCED.replace("wavelengths = [1.8]", "wavelengths = [0.9, 1.8]"))
    out = tmp_path / "out"
    assert main(["rao", "--config", str(scene), "--out", str(out), "--quiet", "--workers", "1"]) == 0
    assert len(calls) == 2
    header = (out / "rao.csv").read_text().splitlines()[0].split(",")
    assert tuple(header) == CSV_COLUMNS
    points = read_rao_csv(out / "rao.csv")
    assert [p.method for p in points[:2]] == ["pedal", "pedal"]
    reference = [p for p in points if p.method == "bem2d-pedal"]
    assert len(reference) >= 2 and all(p.heave_amplitude > 0 for p in reference)
    with h5py.File(out / "rao.h5") as f:
        assert tuple(f.attrs["columns"].split(",")) == CSV_COLUMNS
        assert f["rao/omega"].shape == (len(points),)
    assert (out / "rao.png").stat().st_size > 0
    assert main(["rao", "--config", str(scene), "--out", str(out), "--quiet"]) == 0
    assert len(calls) == 2  # the rerun finds both points stored


def test_rao_command_flags_points_whose_fit_window_is_not_steady(tmp_path, monkeypatch, capsys):
    """A point whose fit-window halves disagree (``steady`` false) is marked on its summary line, so that a
    user knows to raise run.periods; a steady point is not."""
    import fsiwave.rao.study as rao_study
    from fsiwave.cli import main

    def flagged(point, *args, **kwargs):
        return {**_fake_point(point, *args, **kwargs), "steady": point.wavelength > 1.0}

    monkeypatch.setattr(rao_study, "run_rao_point", flagged)
    scene = tmp_path / "box.toml"
    scene.write_text(REDUCED.replace("wavelengths = [1.8]", "wavelengths = [0.9, 1.8]"))
    assert main(["rao", "--config", str(scene), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if line.startswith("pedal")]
    assert len(lines) == 2
    assert "not steady" in lines[0] and "not steady" not in lines[1]


def test_narrow_relaxation_zone_is_warned_about():
    """The 2 m tank of the box sweep leaves 0.9 m of zone at λ = 1.2 m (warned: its heave exciting force
    came out 18 % low); the 4.8 m tank leaves 3.3 m (no warning)."""
    import warnings

    from fsiwave.rao import warn_if_narrow_zone

    with pytest.warns(UserWarning, match="tank.length: the pedal tank of 2.4 m leaves a relaxation zone 0.9 m"):
        assert warn_if_narrow_zone(2.4, 0.45, 1.2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert not warn_if_narrow_zone(4.8, 1.65, 1.2)


def test_relaxation_zone_leaves_the_asked_gap_of_free_water_beyond_each_end_of_the_hull():
    """The zone is the tank less the hull and sweep.relaxation_gap wavelengths beyond each end: in the
    3 x 1.8 m tank round a 0.3 m hull, ±1.65 m at the default half wavelength (its two edges 0.9 m from the
    hull's ends, the zone's centre half a tank from the body's), ±2.1 m at a quarter wavelength; a gap that
    leaves no room gives no positive half-width, and a negative gap is refused naming the key."""
    from fsiwave.rao import relaxation_half_width
    from fsiwave.scenes.config import ConfigError, load_config

    length, half_body, lam = 5.4, 0.15, 1.8
    assert relaxation_half_width(length, half_body, lam) == pytest.approx(1.65)
    assert 0.5 * length - relaxation_half_width(length, half_body, lam) - half_body == pytest.approx(0.5 * lam)
    assert relaxation_half_width(length, half_body, lam, gap=0.25) == pytest.approx(2.1)
    assert relaxation_half_width(length, half_body, lam, gap=1.5) <= 0.0
    assert load_config(text=REDUCED).sweep.relaxation_gap == 0.5
    with pytest.raises(ConfigError, match="sweep.relaxation_gap"):
        load_config(text=REDUCED, overrides=["sweep.relaxation_gap=-0.1"])


def test_pedal_points_with_a_relaxation_zone_hold_at_least_three_wavelengths():
    """With its relaxation zone a pedal point's tank holds at least RELAXED_MIN_WAVELENGTHS wavelengths, so
    the zone (tank less hull and one wavelength) is at least a wavelength wide; without the zone the tank
    is the fewest whole wavelengths reaching tank.length."""
    from fsiwave.rao import RELAXED_MIN_WAVELENGTHS, point_config
    from fsiwave.scenes.config import load_config
    from fsiwave.sweep import SweepPoint

    base = load_config(text=REDUCED)
    point = SweepPoint("pedal", 0, wavelength=1.8)
    bare, _ = point_config(base, point)
    relaxed, fig = point_config(base, point, RELAXED_MIN_WAVELENGTHS)
    assert bare.tank.length == pytest.approx(1.8)
    assert relaxed.tank.length == pytest.approx(3 * 1.8)
    assert fig["wavelength"] == pytest.approx(1.8) and fig["body_x"] == pytest.approx(0.5 * 3 * 1.8)
    long_tank, _ = point_config(base.with_values({"tank.length": 9.0}), point, RELAXED_MIN_WAVELENGTHS)
    assert long_tank.tank.length == pytest.approx(5 * 1.8)  # tank.length still sets the minimum above that


def test_a_pedal_point_leaves_its_relaxation_zone_at_least_1_8_wavelengths_wide():
    """The tank holds the fewest wavelengths whose zone (tank less hull and half a wavelength of free water
    at each end) is RELAXATION_MIN_WIDTH = 1.8 λ wide: for the 0.3 m hull 4 wavelengths at λ = 1.05 and
    1.2 m (three would leave 1.71 and 1.75 λ), three at 1.5 m (1.8 λ exactly)."""
    from fsiwave.rao import RELAXATION_MIN_WIDTH, RELAXED_MIN_WAVELENGTHS, hull_length, point_config
    from fsiwave.rao.point import relaxation_half_width
    from fsiwave.sweep import SweepPoint

    base = load_config(text=REDUCED)
    body = hull_length(base)
    assert body == pytest.approx(0.3)
    for wavelength, expected in ((1.05, 4), (1.2, 4), (1.5, 3), (0.6, 4)):
        config, fig = point_config(base, SweepPoint("pedal", 0, wavelength=wavelength), RELAXED_MIN_WAVELENGTHS, body)
        lam = fig["wavelength"]
        assert config.tank.length == pytest.approx(expected * lam, abs=0.5 * base.sph.dx)
        width = 2 * relaxation_half_width(config.tank.length, 0.5 * body, lam)
        assert width >= RELAXATION_MIN_WIDTH * lam - 1e-6  # the STL holds float32 vertices
        if expected > RELAXED_MIN_WAVELENGTHS:  # one wavelength fewer would be too narrow
            assert width - lam < RELAXATION_MIN_WIDTH * lam


def test_sweep_base_needs_no_wave_of_its_own_but_its_other_keys_are_checked(tmp_path, monkeypatch, capsys):
    """Every sweep point sets its own tank length, wavelength, body position and probes, so a sweep file
    whose wave does not fit its tank (1.7 m in 1.8 m), with a probe and the body beyond the tank's end, runs;
    a bad key no point sets (sph.dx) is still refused before any run, and so is a fit window longer than the
    run (sweep.fit_periods > sweep.run_periods), each with exit code 2 and the key named."""
    import fsiwave.rao.study as rao_study
    from fsiwave.cli import main

    calls = []
    monkeypatch.setattr(rao_study, "run_rao_point", lambda point, *a, **k: calls.append(point) or _fake_point(point))
    loose = REDUCED.replace("wavelength = 1.8", "wavelength = 1.7").replace(
        "fit_periods = 3.0", "fit_periods = 3.0\nprobes_x = [2.5]").replace("draft = 0.08", "draft = 0.08\nx = 2.0")
    with pytest.raises(ConfigError, match="tank.length"):
        load_config(text=loose)
    assert load_config(text=loose, sweep_base=True).wave.wavelength == 1.7
    scene = tmp_path / "loose.toml"
    scene.write_text(loose)
    assert main(["rao", "--config", str(scene), "--out", str(tmp_path / "a"), "--quiet", "--workers", "1"]) == 0
    assert len(calls) == 1
    for bad, key in ((loose.replace("dx = 0.025", "dx = -0.025"), "sph.dx"),
                     (loose.replace("fit_periods = 3\n", "fit_periods = 9\n"), "sweep.fit_periods")):
        scene.write_text(bad)
        assert main(["rao", "--config", str(scene), "--out", str(tmp_path / "b"), "--quiet", "--workers", "1"]) == 2
        assert key in capsys.readouterr().err
    assert len(calls) == 1 and not (tmp_path / "b" / "rao.csv").exists()


def test_pedal_probes_beyond_the_tank_end_are_measured_at_their_periodic_image():
    """At λ = 0.9 m in a one-wavelength tank the outer separation probes of a 0.3 m hull lie beyond both
    ends; they are measured at x mod L (inside the tank, where the config accepts them) and analysed at
    their unwrapped positions, λ_r/4 apart on each side."""
    from fsiwave.rao import point_probes
    from fsiwave.theory import dispersion_k

    length, x_b = 0.9, 0.45
    k_r = float(dispersion_k(math.sqrt(9.81 * 2 * math.pi / length), 0.2, 9.81))
    measured, unwrapped = point_probes("pedal", x_b, 0.15, k_r, 0.2, length)
    assert unwrapped[0] == measured[0] == x_b and unwrapped[1] < 0 < length < unwrapped[4]
    assert all(0 <= x < length for x in measured)
    assert np.allclose(np.subtract(unwrapped, measured) / length, np.round(np.subtract(unwrapped, measured) / length))
    assert unwrapped[2] - unwrapped[1] == pytest.approx(0.5 * math.pi / k_r)
    assert unwrapped[4] - unwrapped[3] == pytest.approx(0.5 * math.pi / k_r)
    base = load_config(text=REDUCED)
    assert list(base.with_values({"output.probes_x": measured}).output.probes_x) == pytest.approx(measured)
    assert point_probes("paddle", 3.0, 0.15, k_r, 0.2, 9.0) == ([3.0], [3.0])


def test_pedal_point_reports_the_wave_that_reaches_the_body_in_the_body_run():
    """Synthetic records of a pedal point: a 2 mm wave in the body-free run; in the body run, up-wave of the
    body, a 2.1 mm right-going wave (the forced wave plus one come back round the tank) and a 1.5 mm wave
    reflected by the body. Two-probe separation must give back the 2.1 mm (ratio 1.05) while the RAO stays
    per the body-free 2 mm wave: heave 2.4 mm is 1.2."""
    from fsiwave.rao import analyse_point, point_probes
    from fsiwave.theory import dispersion_k

    omega, depth, x_b = 7.0, 0.3, 2.0
    k_r = float(dispersion_k(omega, depth, 9.81))
    _, probes = point_probes("pedal", x_b, 0.15, k_r, depth, 4.0)
    x = np.asarray(probes)
    t = np.arange(0.0, 12 * 2 * math.pi / omega, 0.01)

    def wave(amplitude, sign, phase=0.0):  # sign +1: travelling towards +x
        return amplitude * np.cos(sign * k_r * (x[None, :] - x_b) - omega * t[:, None] + phase)

    free = wave(2e-3, 1)
    body = wave(2.1e-3, 1) + wave(1.5e-3, -1, 0.7)
    body[:, 3:] = wave(0.4e-3, 1)[:, 3:]  # lee side: transmitted wave only
    motion = np.zeros((t.size, 6))
    motion[:, 1] = 2.4e-3 * np.cos(omega * t - 0.3)
    records = {"free_time": t, "free_eta": free, "body_time": t, "body_eta": body, "motion_time": t,
               "motion": motion, "fluid_force": np.zeros((t.size, 3)), "fluid_moment": np.zeros((t.size, 3)),
               "probes_x": x}
    figures = {"method": "pedal", "omega": omega, "k": k_r, "depth": depth, "body_x": x_b,
               "window_start": t[-1] / 2, "window_end": t[-1], "k_radiated": k_r, "incident_target": 2e-3,
               "particles": 1, "steps": 1, "wall_seconds": 0.0, "tank_length": 4.0, "particles_free": 1,
               "steps_free": 1, "wall_seconds_free": 0.0, "relaxation_half_width": 1.0}
    row = analyse_point(records, figures)
    assert row["incident_amplitude"] == pytest.approx(2e-3, rel=1e-3)
    assert row["incident_body_run"] == pytest.approx(2.1e-3, rel=1e-3)
    assert row["incident_body_run_ratio"] == pytest.approx(1.05, rel=1e-3)
    assert row["heave_amplitude"] == pytest.approx(1.2, rel=1e-3)
