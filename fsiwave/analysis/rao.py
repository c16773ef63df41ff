"""Response amplitude operators (RAOs) of a floating body from motion and wave histories.

Definitions (complex amplitudes of e^{-iωt}, see :mod:`fsiwave.analysis.harmonics`): with the incident
wave's complex amplitude A_b at the body's centre x_b (crest at x_b when ωt = arg A_b), the body's
motion amplitudes Z (heave of G, m), Θ (pitch, rad, positive counter-clockwise: the +x end rises) and
X (surge of G, m) give

    heave RAO  = Z / A_b           (|z|/a),
    pitch RAO  = Θ / (k A_b)       (|θ|/(ka)),
    surge RAO  = X / A_b           (|x|/a),

and the phases (degrees, in (-180, 180]) are those of these ratios: with the time factor e^{-iωt} a
phase of +φ means the motion reaches its maximum φ/360 of a period *after* the incident crest passes
the body centre (a lag).  In the long-wave limit a freely floating body follows
the surface: heave RAO → 1 at 0°, pitch RAO → 1 at +90° (θ equals the wave slope ∂η/∂x = ikη).

The incident amplitude at the body comes either from a probe in the same tank without the body (a
progressive wave, moved to x_b with e^{ik(x_b - x_p)}) or from incident/reflected separation
(:mod:`fsiwave.analysis.reflection`).  :class:`RAOPoint` is one row of the sweep CSV file.
"""

from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass, fields

import numpy as np

from fsiwave.analysis.harmonics import HarmonicFit, fit_harmonic
from fsiwave.analysis.reflection import ReflectionResult, wavenumber
from fsiwave.constants import GRAVITY

__all__ = ["RAOPoint", "CSV_COLUMNS", "MotionRAO", "incident_from_probe", "incident_from_separation",
           "motion_rao", "motion_rao_from_columns", "MOTION_COLUMNS", "points_from_section", "write_rao_csv",
           "read_rao_csv"]

MOTION_COLUMNS = ("x", "y", "z", "roll", "pitch", "yaw")
"""Column order of the body recorder's ``motion`` array (G position in m, attitude angles in rad)."""


@dataclass(frozen=True)
class RAOPoint:
    """One RAO sample, one row of the sweep CSV (columns in this order, see :data:`CSV_COLUMNS`).

    ``omega`` (rad/s), ``period`` (s), ``wavelength`` (m), ``method`` (e.g. "sph", "bem2d"),
    ``incident_amplitude`` a (m, at the body centre), ``heave_amplitude`` |z|/a (-), ``heave_phase``
    (deg), ``pitch_amplitude`` |θ|/(ka) (-), ``pitch_phase`` (deg), ``fit_residual`` (largest rms
    misfit / amplitude of the harmonic fits, -), ``particles`` (count), ``steps`` (time steps),
    ``wall_seconds`` (s of wall-clock time for the run; 0 for a reference).
    """

    omega: float
    period: float
    wavelength: float
    method: str
    incident_amplitude: float
    heave_amplitude: float
    heave_phase: float
    pitch_amplitude: float
    pitch_phase: float
    fit_residual: float
    particles: int
    steps: int
    wall_seconds: float

    def as_row(self) -> dict:
        """The point as a {column: value} dict in CSV column order."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


CSV_COLUMNS = tuple(f.name for f in fields(RAOPoint))
"""Sweep CSV header, in order."""

_COLUMN_TYPES = {f.name: f.type for f in fields(RAOPoint)}


def write_rao_csv(path, points) -> None:
    """Write RAO points to a CSV file at ``path`` with the :data:`CSV_COLUMNS` header (atomic replace)."""
    points = list(points)
    tmp = f"{os.fspath(path)}.tmp"
    with open(tmp, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=CSV_COLUMNS)
        writer.writeheader()
        for p in points:
            if not isinstance(p, RAOPoint):
                raise ValueError(f"points must be RAOPoint instances, got {type(p).__name__}")
            writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in p.as_row().items()})
    os.replace(tmp, path)


def read_rao_csv(path) -> list[RAOPoint]:
    """Read a sweep CSV written by :func:`write_rao_csv`; raises ValueError naming a missing column."""
    with open(path, newline="") as fh:
        reader = csv.DictReader(fh)
        missing = [c for c in CSV_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: missing CSV column(s) {missing}")
        out = []
        for row in reader:
            values = {}
            for name in CSV_COLUMNS:
                kind = _COLUMN_TYPES[name]
                raw = row[name]
                values[name] = raw if kind == "str" else int(float(raw)) if kind == "int" else float(raw)
            out.append(RAOPoint(**values))
    return out


def _incident_k(omega, depth, g, k):
    if k is not None:
        if not np.isfinite(k) or k <= 0:
            raise ValueError(f"k must be a positive wavenumber (rad/m), got {k}")
        return float(k)
    return float(wavenumber(omega, depth, g))


def incident_from_probe(t, eta, probe_x, body_x, omega, depth, g=GRAVITY, t_start=None, t_end=None, k=None):
    """Complex incident amplitude (m) at the body centre ``body_x`` (m) from a surface-elevation record
    ``eta`` (m, (n_t,)) at ``probe_x`` (m) of a body-free run of a progressive wave, fitted at ``omega``
    (rad/s) over [t_start, t_end] (s) and moved by e^{ik(x_b - x_p)} with k from depth ``depth`` (m), or
    the given ``k`` (rad/m; a pedal tank's wave obeys the deep-water k = ω²/g, or 2πn/L of the periodic
    tank). Returns (complex amplitude, HarmonicFit)."""
    fit = fit_harmonic(t, eta, omega, t_start=t_start, t_end=t_end)
    k = _incident_k(omega, depth, g, k)
    return fit.complex_amplitude * np.exp(1j * k * (float(body_x) - float(probe_x))), fit


def incident_from_separation(result: ReflectionResult, body_x) -> complex:
    """Complex incident amplitude (m) at the body centre ``body_x`` (m) from an incident/reflected
    separation (:class:`~fsiwave.analysis.reflection.ReflectionResult`)."""
    return complex(result.incident_at(float(body_x)))


@dataclass(frozen=True)
class MotionRAO:
    """Complex RAOs from fitted motions: ``heave`` Z/A_b (-), ``pitch`` Θ/(k A_b) (-), ``surge`` X/A_b
    (-, None if not given); ``incident`` A_b (m); ``omega`` (rad/s); ``k`` (rad/m); the fits
    (``heave_fit``, ``pitch_fit``, ``surge_fit``); ``fit_residual`` (largest residual, -); ``steady``
    (all fits steady)."""

    omega: float
    k: float
    incident: complex
    heave: complex
    pitch: complex
    surge: complex | None
    heave_fit: HarmonicFit
    pitch_fit: HarmonicFit
    surge_fit: HarmonicFit | None
    fit_residual: float
    steady: bool

    @property
    def heave_phase_deg(self) -> float:
        """Phase of the heave RAO (deg)."""
        return math.degrees(np.angle(self.heave))

    @property
    def pitch_phase_deg(self) -> float:
        """Phase of the pitch RAO (deg)."""
        return math.degrees(np.angle(self.pitch))

    def to_point(self, method: str, particles: int = 0, steps: int = 0, wall_seconds: float = 0.0,
                 extra_residual: float = 0.0) -> RAOPoint:
        """This RAO as a CSV row; ``extra_residual`` (e.g. the incident-wave fit's) joins the maximum."""
        return RAOPoint(omega=float(self.omega), period=2 * math.pi / self.omega, wavelength=2 * math.pi / self.k,
                        method=str(method), incident_amplitude=float(abs(self.incident)),
                        heave_amplitude=float(abs(self.heave)), heave_phase=self.heave_phase_deg,
                        pitch_amplitude=float(abs(self.pitch)), pitch_phase=self.pitch_phase_deg,
                        fit_residual=float(max(self.fit_residual, extra_residual)), particles=int(particles),
                        steps=int(steps), wall_seconds=float(wall_seconds))


def motion_rao(t, heave, pitch, omega, incident, depth, surge=None, g=GRAVITY, t_start=None, t_end=None,
               steady_tolerance=0.05, k=None) -> MotionRAO:
    """RAOs from body-motion histories over the steady window [t_start, t_end] (s).

    ``t`` (s, (n_t,)); ``heave`` (m, vertical position of G; any constant offset is fitted away);
    ``pitch`` (rad, counter-clockwise positive); ``surge`` (m, optional; fitted with a linear drift,
    as a free body in waves drifts); ``omega`` (rad/s); ``incident`` complex incident amplitude (m) at
    the body centre (see :func:`incident_from_probe`, :func:`incident_from_separation`); ``depth`` (m)
    for the wavenumber of the incident wave, or ``k`` (rad/m) to give it directly (pedal tanks: the
    deep-water k = ω²/g). Raises ValueError for a zero incident amplitude or bad records.
    """
    incident = complex(incident)
    if not np.isfinite(incident) or abs(incident) == 0:
        raise ValueError(f"incident must be a non-zero complex wave amplitude (m), got {incident}")
    k = _incident_k(omega, depth, g, k)
    kw = dict(t_start=t_start, t_end=t_end, steady_tolerance=steady_tolerance)
    heave_fit = fit_harmonic(t, heave, omega, **kw)
    pitch_fit = fit_harmonic(t, pitch, omega, **kw)
    surge_fit = fit_harmonic(t, surge, omega, drift=True, **kw) if surge is not None else None
    fits = [f for f in (heave_fit, pitch_fit, surge_fit) if f is not None]
    return MotionRAO(
        omega=float(omega), k=k, incident=incident,
        heave=heave_fit.complex_amplitude / incident,
        pitch=pitch_fit.complex_amplitude / (k * incident),
        surge=None if surge_fit is None else surge_fit.complex_amplitude / incident,
        heave_fit=heave_fit, pitch_fit=pitch_fit, surge_fit=surge_fit,
        fit_residual=float(max(f.residual for f in fits)), steady=all(bool(f.steady) for f in fits))


def motion_rao_from_columns(t, motion, omega, incident, depth, g=GRAVITY, t_start=None, t_end=None,
                            columns=MOTION_COLUMNS, **kwargs) -> MotionRAO:
    """:func:`motion_rao` from a body-recorder ``motion`` array (n_t, 6) whose columns are named by
    ``columns`` (default x, y, z, roll, pitch, yaw): surge = x, heave = y, pitch = pitch."""
    motion = np.asarray(motion, dtype=float)
    columns = tuple(columns)
    if motion.ndim != 2 or motion.shape[1] != len(columns):
        raise ValueError(f"motion must have shape (n_t, {len(columns)}) for columns {columns}, got {motion.shape}")
    for name in ("x", "y", "pitch"):
        if name not in columns:
            raise ValueError(f"columns must include {name!r}, got {columns}")
    col = {name: motion[:, i] for i, name in enumerate(columns)}
    return motion_rao(t, col["y"], col["pitch"], omega, incident, depth, surge=col["x"], g=g, t_start=t_start,
                      t_end=t_end, **kwargs)


def points_from_section(result, method: str = "bem2d", wall_seconds: float = 0.0) -> list[RAOPoint]:
    """RAO points of a linear reference (:class:`fsiwave.theory.bem2d.SectionRAO`, modes surge, heave,
    pitch, or :class:`fsiwave.theory.bem3d.HullRAO`, its six tank modes; per unit incident amplitude,
    phases relative to the crest at the centre of gravity) as CSV rows."""
    omega = np.atleast_1d(result.omega)
    k = np.atleast_1d(result.k)
    rao = np.atleast_2d(result.rao)
    pitch_mode = 4 if rao.shape[1] == 6 else 2
    points = []
    for w, kk, r in zip(omega, k, rao):
        pitch = r[pitch_mode] / kk
        points.append(RAOPoint(omega=float(w), period=2 * math.pi / w, wavelength=2 * math.pi / kk,
                               method=method, incident_amplitude=1.0, heave_amplitude=float(abs(r[1])),
                               heave_phase=math.degrees(np.angle(r[1])), pitch_amplitude=float(abs(pitch)),
                               pitch_phase=math.degrees(np.angle(pitch)), fit_residual=0.0, particles=0,
                               steps=0, wall_seconds=float(wall_seconds) / len(omega)))
    return points
