"""One RAO point: the tank of one swept wave, its body-free and body runs, and their analysis.

One point (SI units):

- **pedal**: a periodic pedal tank (deep-water orbit design, ω = √(gk)) holding the smallest whole
  number m of wavelengths that reaches ``tank.length``, the wavelength nudged so that m λ is a whole
  number of spacings; the body at mid-tank; the tank starts inside the steady pedal wave
  (:func:`fsiwave.scenes.body.start_with_pedal_wave`); a relaxation zone centred half a tank away
  (±(L/2 − B/2 − g λ), B the hull length, g = ``sweep.relaxation_gap``, default 1/2) relaxes the fluid
  velocity toward the pedal theory's field at rate up to 3ω, so the body's own waves do not circulate.
  Run length and fit window: ``sweep.run_periods`` and the last ``sweep.fit_periods`` periods.
- **paddle**: the paddle tank of the config's ``[paddle]``/``[beach]`` sections, the body 2λ (at least
  3h) from the paddle, the absorber behind it; the fit window ends when the wave reflected by the body
  and re-reflected by the paddle is back at the body (3 x_b / c_g after the ramp's middle) and starts
  two periods after the front has passed the body.
- The incident wave at the body centre comes from a second run of the same tank without the body
  (probe at the body's x, same window). RAOs: heave |z|/a, pitch |θ|/(ka), phases relative to the
  incident crest at the body centre (:mod:`fsiwave.analysis.rao`).
- Pedal only: ``returned_fraction``, the amplitude of the body's disturbance (body run minus
  body-free run) that comes back to the body after one trip round the tank, relative to what left
  it, from two-probe incident/reflected separation of the disturbance on each side of the body.
  ``incident_body_run`` (m): the right-going wave separated from the body run's own records on the up-wave
  probe pair, i.e. what reaches the body with the body in place; ``incident_body_run_ratio`` is it over the
  body-free incident amplitude (the RAOs stay per the body-free wave).
"""

from __future__ import annotations

import math
import time as wallclock
import warnings
from pathlib import Path

import numpy as np

from fsiwave.constants import GRAVITY

__all__ = ["run_rao_point", "analyse_point", "point_config", "point_probes", "hull_on_cell_faces",
           "relaxation_half_width", "warn_if_narrow_zone", "relaxed_wavelengths", "hull_length", "RELAXATION_RATE",
           "RELAXED_MIN_WAVELENGTHS", "RELAXATION_MIN_WIDTH"]

RELAXATION_RATE = 3.0
"""Relaxation rate at the centre of the pedal tank's relaxation zone, in units of ω (1/s per rad/s)."""
RELAXED_MIN_WAVELENGTHS = 3
"""Fewest wavelengths of a pedal RAO tank with a relaxation zone: the zone, the tank less the hull and one
wavelength around it, is then at least a wavelength wide for hulls up to λ long. Measured on the 0.3 m box
(docs/archive/rao_measurements.md): a zone of 0.75 λ returns enough of the scattered wave to put the heave
exciting force 18 % low, one of 1.8–2.75 λ gets it within 5 %."""


RELAXATION_MIN_WIDTH = 1.8
"""Narrowest relaxation zone of a pedal RAO tank, in wavelengths. Measured on the 0.3 m box
(docs/archive/rao_measurements.md): the heave exciting force is 18 % low with a zone 0.75 λ wide and within
5 % with one 1.8-2.75 λ wide."""


def relaxed_wavelengths(wavelength: float, body_length: float, gap: float) -> int:
    """Fewest whole wavelengths of a pedal RAO tank whose relaxation zone (the tank less the hull, of
    ``body_length`` m, and ``gap`` wavelengths of free water at each of its ends) is RELAXATION_MIN_WIDTH
    wavelengths (``wavelength`` m) wide; at least RELAXED_MIN_WAVELENGTHS."""
    return max(RELAXED_MIN_WAVELENGTHS,
               math.ceil(RELAXATION_MIN_WIDTH + 2.0 * gap + body_length / wavelength - 1e-6))


def hull_length(base) -> float:
    """Length (m) along x of the hull mesh of ``base`` (a Config with a body)."""
    from fsiwave.bodies.mesh import load_mesh

    return float(np.ptp(load_mesh(base.body.mesh, argument="body.mesh").vertices[:, 0]))


def point_config(base, point, min_wavelengths: int = 1, body_length: float | None = None):
    """The tank config of one sweep ``point`` built on ``base`` (a validated Config with a body) and a
    dict of its figures: omega (rad/s), k (rad/m), wavelength (m), body_x (m), window (t_start, t_end) s,
    probes (x of the incident probe and of the separation probes, m). A pedal tank holds the fewest whole
    wavelengths reaching ``tank.length``, and at least ``min_wavelengths``; with ``body_length`` (m, the
    hull's), at least those that leave a relaxation zone RELAXATION_MIN_WIDTH wavelengths wide
    (:func:`relaxed_wavelengths`). Raises ConfigError naming a key."""
    from fsiwave.scenes.config import ConfigError
    from fsiwave.theory import dispersion_k, dispersion_omega, group_speed

    tank, sph, sweep = base.tank, base.sph, base.sweep
    dx, h = sph.dx, tank.depth
    if point.method == "pedal":
        lam0 = point.wavelength if point.wavelength is not None else \
            2 * math.pi / float(dispersion_k(2 * math.pi / point.period, math.inf))
        m = max(1, min_wavelengths, math.ceil(tank.length / lam0 - 1e-9))
        if body_length is not None:
            m = max(m, relaxed_wavelengths(lam0, body_length, sweep.relaxation_gap))
        n_cells = max(4 * m, round(m * lam0 / dx))
        length = n_cells * dx
        lam = length / m
        k = 2 * math.pi / lam
        omega = float(dispersion_omega(k, math.inf))
        x_b = 0.5 * length
        values = {"tank.kind": "pedal", "tank.length": length, "wave.wavelength": lam,
                  "wave.amplitude": 0.5 * sweep.steepness * lam, "wave.omega_bar": 1.0, "wave.mode": "deep-water",
                  "body.x": x_b, "wave.start": "rest"}  # run_rao_point starts it inside the wave (start_with_pedal_wave)
        ramp = 0.0  # the point starts inside its steady wave: nothing ramps
        periods, fit = sweep.run_periods, sweep.fit_periods
    elif point.method == "paddle":
        if point.wavelength is not None:
            lam = point.wavelength
            k = 2 * math.pi / lam
            omega = float(dispersion_omega(k, h))
        else:
            omega = 2 * math.pi / point.period
            k = float(dispersion_k(omega, h, GRAVITY))
            lam = 2 * math.pi / k
        period = 2 * math.pi / omega
        cg = float(group_speed(k, h, GRAVITY))
        x_b = round(max(2.0 * lam, 3.0 * h) / dx) * dx
        beach = base.beach.length or lam
        length = round((x_b + 0.75 * lam + beach) / dx) * dx
        ramp = base.wave.ramp_periods
        t_back = 0.5 * ramp * period + 3 * x_b / cg
        t_start = 0.5 * ramp * period + x_b / cg + 0.5 * ramp * period + 2 * period
        if t_back - t_start < period:
            raise ConfigError(f"wave.ramp_periods: the fit window before the paddle's re-reflection reaches the "
                              f"body is shorter than one period at λ = {lam:.4g} m; shorten the ramp")
        periods = t_back / period
        fit = (t_back - t_start) / period
        values = {"tank.kind": "paddle", "tank.length": length, "wave.wavelength": lam,
                  "wave.amplitude": 0.5 * sweep.steepness * lam, "body.x": x_b, "beach.length": beach}
    else:
        raise ConfigError(f"sweep.method: unknown wavemaker {point.method!r}")
    values["run.periods"] = float(periods)
    values["output.fit_periods"] = float(fit)
    values["wave.ramp_periods"] = float(ramp)
    values["output.probes_x"] = [x_b]
    values["output.profile_x"] = -1.0
    config = base.with_values(values)
    period = 2 * math.pi / omega
    t_end = config.run.periods * period
    window = (t_end - config.output.fit_periods * period, t_end)
    return config, {"omega": omega, "k": k, "wavelength": lam, "body_x": x_b, "window": window,
                    "tank_length": config.tank.length}


def point_probes(method: str, x_b: float, half_body: float, k_r: float, depth: float, length: float):
    """The wave probes of an RAO point: (measured, unwrapped) x positions (m). Probe 0 is at the body
    centre ``x_b``; a pedal point adds two pairs, one on each side of the hull (half length ``half_body``)
    beyond its evanescent near field (depth/2 from its ends), each pair λ_r/4 apart (``k_r``: the radiated
    wave's wavenumber, rad/m). The pedal tank is periodic, so a probe beyond an end of the tank (``length``)
    is measured at its image inside it (x mod length), while the separation of the waves about the body
    uses the unwrapped positions, on which they are continuous."""
    probes = [x_b]
    if method != "pedal":
        return probes, probes
    lam_r = 2 * math.pi / k_r
    first = half_body + 0.5 * depth
    probes += [x_b - first - 0.25 * lam_r, x_b - first, x_b + first, x_b + first + 0.25 * lam_r]
    return [x % length for x in probes], probes


def hull_on_cell_faces(x_b: float, half_body: float, dx: float) -> float:
    """The body centre (m) nearest ``x_b`` that puts the hull's ends (half-length ``half_body``, m) on lattice
    cell faces x = j ``dx``, where carving the hull out of the fluid leaves exactly the cells outside it."""
    return half_body + round((x_b - half_body) / dx) * dx


def relaxation_half_width(length: float, half_body: float, wavelength: float, gap: float = 0.5) -> float:
    """Half-width (m) of a pedal RAO tank's relaxation zone, centred half a tank from the body: the tank of
    ``length`` (m) less the hull (half-length ``half_body``, m) and ``gap`` wavelengths (``wavelength``, m;
    ``sweep.relaxation_gap``) of free water beyond each end of the hull. Zero or less: no room for a zone."""
    return 0.5 * length - half_body - gap * wavelength


def warn_if_narrow_zone(length: float, half_width: float, wavelength: float) -> bool:
    """Warn (and return True) when a pedal RAO tank of ``length`` (m) leaves a relaxation zone of
    ``half_width`` (m) narrower in all than one ``wavelength`` (m): measured on the 0.3 m box
    (docs/archive/rao_measurements.md), such a zone (0.75 λ) returns enough of the body's scattered wave to put
    the heave exciting force 18 % low, while one 2.75 λ wide gets it within 5 %."""
    if 2.0 * half_width >= wavelength:
        return False
    warnings.warn(f"tank.length: the pedal tank of {length:.4g} m leaves a relaxation zone {2 * half_width:.3g} m "
                  f"wide, under one wavelength ({wavelength:.3g} m): part of the body's scattered wave comes back; "
                  "the hull is long for this wavelength: a longer tank.length is advised", stacklevel=3)
    return True


def run_rao_point(point, base, relaxation: bool = True, records_dir=None, free_width: float | None = None) -> dict:
    """Run one RAO point (body-free run, then the run with the body) and return its results.

    ``point``: a :class:`fsiwave.sweep.SweepPoint`; ``base``: the sweep's scene, a
    :class:`~fsiwave.scenes.config.Config` loaded with ``sweep_base=True`` (see :func:`load_study`);
    ``relaxation``: the pedal tank's relaxation zone; ``records_dir``:
    folder for ``<point.key>.npz`` with the records (re-analysable by :func:`analyse_point`);
    ``free_width`` (m): in a 3D tank with periodic sides, the width of the body-free run (the incident
    wave does not vary across the tank, so a narrower tank measures it at less cost). Returns the
    :class:`~fsiwave.analysis.rao.RAOPoint` columns plus ``incident_target`` (m), ``incident_error``
    (measured/target − 1), ``returned_fraction`` (pedal, -), ``radiated_amplitude`` (m),
    ``incident_body_run`` (pedal, m) and ``incident_body_run_ratio`` (pedal, -), ``steady``,
    ``tank_length``, ``body_x`` (m), ``surge_amplitude`` (|x|/a, -) and ``surge_phase`` (deg; NaN with surge
    held), ``particles_free`` of the body-free run, ``steps_free`` and ``wall_seconds_free`` (s) of the
    body-free runs (both when calibrated), ``calibration_gain`` (with ``sweep.calibrate``: target /
    measured of the first body-free run, by which the wave amplitude of the second body-free run and of
    the body run is scaled; 1 without).
    """
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.body import (add_pedal_relaxation, attach_body, hull_half_length, scene_body,
                                     start_with_pedal_wave)
    from fsiwave.analysis.rao import incident_from_probe
    from fsiwave.scenes.config import BodyConfig, ConfigError
    from fsiwave.simulation import Simulation
    from fsiwave.theory import dispersion_k

    config, fig = point_config(base, point, *((RELAXED_MIN_WAVELENGTHS, hull_length(base)) if relaxation else (1,)))
    omega, k, x_b = fig["omega"], fig["k"], fig["body_x"]
    h, length = config.tank.depth, config.tank.length
    t0, t1 = fig["window"]

    body = scene_body(build_scene(config))
    half_body = hull_half_length(body)
    x_b = hull_on_cell_faces(x_b, half_body, config.sph.dx)
    config = config.with_values({"body.x": x_b})
    fig["body_x"] = x_b
    free_config = config.replace(body=BodyConfig())
    k_r = float(dispersion_k(omega, h, GRAVITY))
    measured, probes = point_probes(point.method, x_b, half_body, k_r, h, length)
    probe_values = {"output.probes_x": measured}
    free_config = free_config.with_values(probe_values)
    config = config.with_values(probe_values)
    # The body-free run; the body's run is built on free_config (the pedal warm start comes before the body).
    incident_config = free_config
    if free_width is not None and config.tank.dim == 3:
        incident_config = free_config.with_values({"tank.width": float(free_width)})

    zone = 0.0
    if point.method == "pedal" and relaxation:
        zone = relaxation_half_width(length, half_body, fig["wavelength"], base.sweep.relaxation_gap)
        warn_if_narrow_zone(length, zone, fig["wavelength"])
    zone_centre = (x_b + 0.5 * length) % length

    def tank_scene(with_body: bool):
        if point.method != "pedal":
            return build_scene(config if with_body else incident_config)
        scene = start_with_pedal_wave(build_scene(free_config if with_body else incident_config))
        if with_body:
            scene = attach_body(scene, body_config=config.body)
        if zone > 2 * config.sph.dx:
            scene = add_pedal_relaxation(scene, zone, RELAXATION_RATE * omega, centre=zone_centre)
        return scene

    start = wallclock.perf_counter()
    free_scene = tank_scene(False)
    free = Simulation(free_scene, write=False, progress=False).run()
    target = float(free_scene.theory_amplitude)
    gain, steps_free = 1.0, free.steps
    if point.method == "pedal" and base.sweep.calibrate:
        # A linear tank: the wave at the body scales with the forcing, so one rescaled run meets the target.
        first_wave, _ = incident_from_probe(free.time, free.eta[:, 0], x_b, x_b, omega, h, g=GRAVITY, t_start=t0,
                                            t_end=t1, k=k)
        gain = float(target / abs(first_wave)) if abs(first_wave) > 0 else math.inf
        if not 0.5 <= gain <= 2.0:  # a wave that far off is a tank problem, not a gain to correct
            raise ConfigError(f"sweep.calibrate: the body-free wave at the body is {abs(first_wave):.4g} m against "
                              f"its target {target:.4g} m at λ = {fig['wavelength']:.4g} m, too far off to calibrate")
        scaled = {"wave.amplitude": gain * config.wave.amplitude}
        config, free_config = config.with_values(scaled), free_config.with_values(scaled)
        incident_config = incident_config.with_values(scaled)
        free = Simulation(tank_scene(False), write=False, progress=False).run()
        steps_free += free.steps
    wall_free = wallclock.perf_counter() - start

    scene = tank_scene(True)
    start = wallclock.perf_counter()
    result = Simulation(scene, write=False, progress=False).run()
    wall = wallclock.perf_counter() - start
    record = scene_body(scene).recorder.arrays()

    t_body, motion = record["time"], record["motion"]
    # The recorder samples every (variable) time step: resample on the probes' uniform clock.
    grid = result.time[(result.time >= t_body[0]) & (result.time <= t_body[-1])]
    def resample(columns):
        return np.stack([np.interp(grid, t_body, columns[:, j]) for j in range(columns.shape[1])], axis=1)

    records = {"free_time": free.time, "free_eta": free.eta, "body_time": result.time, "body_eta": result.eta,
               "motion_time": grid, "motion": resample(motion), "fluid_force": resample(record["fluid_force"]),
               "fluid_moment": resample(record["fluid_moment"]), "probes_x": np.asarray(probes)}
    figures = {"method": point.method, "omega": omega, "k": k, "depth": h, "body_x": x_b, "window_start": t0,
               "window_end": t1, "k_radiated": k_r, "incident_target": target, "calibration_gain": gain,
               "particles": int(result.particles), "steps": int(result.steps), "wall_seconds": wall,
               "particles_free": int(free.particles), "steps_free": int(steps_free), "wall_seconds_free": wall_free,
               "tank_length": length, "relaxation_half_width": zone}
    if records_dir is not None:
        path = Path(records_dir) / f"{point.key}.npz"
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.stem}.tmp.npz")
        np.savez_compressed(tmp, **records, **{f"fig_{name}": value for name, value in figures.items()})
        tmp.replace(path)
    return analyse_point(records, figures)


def analyse_point(records: dict, figures: dict) -> dict:
    """The result row of one point from its stored records (see :func:`run_rao_point`).

    ``records``: free_time, free_eta (n_t, n_p) (body-free run; probe 0 at the body centre, then the
    separation probes), body_time, body_eta, motion_time, motion (n, 6), fluid_force (N) and fluid_moment
    (N m about G; per metre in 2D) (n, 3) on the probes' clock, probes_x (m); ``figures``: method, omega (rad/s), k (rad/m), depth (m), body_x (m), window_start/end (s),
    k_radiated (rad/m), incident_target (m), the run sizes and times. Heave and pitch are fitted at ω
    after removing their mean and a linear drift over the window (a floating body settles slowly onto
    the SPH equilibrium), the incident wave at the body centre from the body-free run.
    """
    from fsiwave.analysis.harmonics import fit_harmonic
    from fsiwave.analysis.rao import incident_from_probe, motion_rao
    from fsiwave.analysis.reflection import separate_amplitudes

    f = figures
    method, omega, k, h, x_b = f["method"], float(f["omega"]), float(f["k"]), float(f["depth"]), float(f["body_x"])
    t0, t1 = float(f["window_start"]), float(f["window_end"])
    k_incident = k if method == "pedal" else None
    incident, incident_fit = incident_from_probe(records["free_time"], records["free_eta"][:, 0], x_b, x_b, omega,
                                                 h, g=GRAVITY, t_start=t0, t_end=t1, k=k_incident)
    grid, motion = records["motion_time"], np.array(records["motion"], dtype=float)
    for j in (1, 4):  # heave (y of G) and pitch
        trend = fit_harmonic(grid, motion[:, j], omega, t_start=t0, t_end=t1, drift=True)
        motion[:, j] -= trend.mean + trend.drift * (grid - trend.t_reference)
    # A held surge (constant x) has no harmonic to fit: leave it out rather than report its 0/0 residual.
    surge = motion[:, 0] if np.ptp(motion[:, 0]) > 1e-12 else None
    rao = motion_rao(grid, motion[:, 1], motion[:, 4], omega, incident, h, surge=surge, g=GRAVITY, t_start=t0, t_end=t1,
                     k=k_incident)
    row = rao.to_point(method, particles=int(f["particles"]), steps=int(f["steps"]),
                       wall_seconds=float(f["wall_seconds"]), extra_residual=float(incident_fit.residual)).as_row()
    target = float(f["incident_target"])
    extra = {"incident_target": target, "incident_error": float(abs(incident) / target - 1.0),
             "steady": bool(rao.steady and incident_fit.steady), "tank_length": float(f["tank_length"]),
             "body_x": x_b, "window_start": t0, "window_end": t1, "particles_free": int(f["particles_free"]),
             "steps_free": int(f["steps_free"]), "wall_seconds_free": float(f["wall_seconds_free"]),
             "returned_fraction": math.nan, "radiated_amplitude": math.nan,
             "incident_body_run": math.nan, "incident_body_run_ratio": math.nan,
             "relaxation_half_width": float(f["relaxation_half_width"]),
             "calibration_gain": float(f.get("calibration_gain", 1.0)),
             "surge_amplitude": float(abs(rao.surge)) if rao.surge is not None else math.nan,
             "surge_phase": float(np.degrees(np.angle(rao.surge))) if rao.surge is not None else math.nan}
    if method == "pedal":
        # Disturbance of the body = body run - body-free run at the same probes; separate it on each side.
        # (the fit is linear in the signal, so the disturbance's amplitudes are the difference of the runs')
        n = min(records["body_time"].size, records["free_time"].size)
        body_amps, free_amps = (np.asarray(fit_harmonic(records["body_time"][:n], records[name][:n, 1:], omega,
                                                        t_start=t0, t_end=t1).complex_amplitude)
                                for name in ("body_eta", "free_eta"))
        amps = body_amps - free_amps
        xs = np.asarray(records["probes_x"][1:], dtype=float)
        k_r = float(f["k_radiated"])
        left = separate_amplitudes(xs[:2], amps[:2], k_r, x_reference=xs[1])
        right = separate_amplitudes(xs[2:], amps[2:], k_r, x_reference=xs[2])
        # left side: right-going = came back round the tank; left-going = leaving the body (and vice versa)
        returned = abs(left.incident) + abs(right.reflected)
        outgoing = abs(right.incident) + abs(left.reflected)
        extra["returned_fraction"] = float(returned / outgoing) if outgoing > 0 else math.nan
        extra["radiated_amplitude"] = float(0.5 * outgoing)
        # The wave that actually reaches the body: the right-going part of the body run's own field on the
        # up-wave pair (forced wave plus whatever came back round the tank), beside the body-free figure.
        arriving = abs(separate_amplitudes(xs[:2], body_amps[:2], k_r).incident)
        extra["incident_body_run"] = float(arriving)
        extra["incident_body_run_ratio"] = float(arriving / abs(incident))
    row.update(extra)
    return row
