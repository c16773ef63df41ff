"""The result files of an RAO study: rao.csv, rao.h5 and rao.png."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

__all__ = ["write_outputs", "reference_errors", "point_summary", "window_raos"]


def write_outputs(out_dir: Path, rows: list, reference: list, body_length: float) -> dict:
    """Write rao.csv, rao.h5 and rao.png under ``out_dir`` from SPH ``rows`` (dicts) and ``reference``
    RAOPoints; return their paths."""
    import h5py

    from fsiwave.analysis.rao import CSV_COLUMNS, RAOPoint, write_rao_csv
    from fsiwave.analysis.rao_plots import plot_rao

    points = [RAOPoint(**{c: r[c] for c in CSV_COLUMNS}) for r in rows] + list(reference)
    csv_path = out_dir / "rao.csv"
    write_rao_csv(csv_path, points)
    h5_path = out_dir / "rao.h5"
    tmp = out_dir / ".rao.h5.tmp"
    with h5py.File(tmp, "w") as f:
        grp = f.create_group("rao")
        for c in CSV_COLUMNS:
            values = [getattr(p, c) for p in points]
            if c == "method":
                grp.create_dataset(c, data=np.array(values, dtype=h5py.string_dtype()))
            else:
                grp.create_dataset(c, data=np.asarray(values))
        extra = sorted({k for r in rows for k in r} - set(CSV_COLUMNS))
        ex = f.create_group("sph_extra")
        ex.create_dataset("method", data=np.array([r["method"] for r in rows], dtype=h5py.string_dtype()))
        for name in extra:
            ex.create_dataset(name, data=np.asarray([float(r.get(name, math.nan)) for r in rows]))
        f.attrs["columns"] = ",".join(CSV_COLUMNS)
        f.attrs["body_length"] = float(body_length)
    tmp.replace(h5_path)
    png = plot_rao(points, body_length, path=out_dir / "rao.png",
                   reference_methods=("bem2d", "bem2d-pedal", "bem3d"))
    return {"csv": csv_path, "h5": h5_path, "png": Path(png)}


REFERENCE_OF = {"pedal": ("bem2d-pedal", "bem3d"), "paddle": ("bem2d", "bem3d")}
"""The reference rows each wavemaker's SPH points are measured against: the pedal points (a deep-profile
incident wave) against bem2d-pedal in 2D, the paddle points (Airy) against bem2d, either against bem3d in 3D."""


def reference_errors(row: dict, reference: list) -> dict:
    """An SPH point ``row`` (a dict of :data:`~fsiwave.analysis.rao.CSV_COLUMNS`) against the reference
    RAOPoint of its wavemaker (:data:`REFERENCE_OF`) nearest its ω: the reference's ``reference_method``,
    ``heave_ref`` and ``pitch_ref`` (|z|/a, |θ|/(ka)), ``heave_error`` and ``pitch_error`` (SPH / reference
    − 1; None where the reference is 0, a dof held) and ``heave_phase_diff_deg`` and ``pitch_phase_diff_deg``
    (SPH − reference, wrapped to [−180, 180)). Raises ValueError when ``reference`` holds no row for the point's wavemaker."""
    candidates = [p for p in reference if p.method in REFERENCE_OF.get(row["method"], ())]
    if not candidates:
        raise ValueError(f"reference: no {' or '.join(REFERENCE_OF.get(row['method'], ('?',)))} row for a "
                         f"{row['method']} point")
    ref = min(candidates, key=lambda p: abs(p.omega - row["omega"]))
    out = {"reference_method": ref.method}
    for dof in ("heave", "pitch"):
        value, expected = row[f"{dof}_amplitude"], getattr(ref, f"{dof}_amplitude")
        out[f"{dof}_ref"] = float(expected)
        out[f"{dof}_error"] = float(value / expected - 1.0) if expected != 0 else None  # a held dof
        out[f"{dof}_phase_diff_deg"] = float((row[f"{dof}_phase"] - getattr(ref, f"{dof}_phase") + 180.0) % 360.0
                                             - 180.0)
    return out


SUMMARY_KEYS = ("method", "wavelength", "omega", "period", "incident_amplitude", "incident_target", "incident_error",
                "heave_amplitude", "heave_phase", "pitch_amplitude", "pitch_phase", "surge_amplitude",
                "returned_fraction", "incident_body_run_ratio", "calibration_gain", "fit_residual", "steady",
                "tank_length", "particles", "steps", "particles_free", "steps_free")
"""What :func:`point_summary` keeps of a point's row."""


def point_summary(row: dict, reference: list, body_length: float) -> dict:
    """A JSON-able summary of an SPH point ``row`` (from :func:`~fsiwave.rao.point.run_rao_point`): its
    :data:`SUMMARY_KEYS` (NaN and infinities as None), ``lambda_over_L`` (λ over the hull length ``body_length``, m), the
    ``particle_steps`` and ``wall_s`` of both runs (body-free and body), and :func:`reference_errors` (left out
    when ``reference`` is empty: none was computed)."""
    out = {"lambda_over_L": row["wavelength"] / body_length}
    for key in SUMMARY_KEYS:
        value = row.get(key)
        if isinstance(value, (np.generic,)):
            value = value.item()
        out[key] = None if isinstance(value, float) and not math.isfinite(value) else value
    out["particle_steps"] = int(row["particles"] * row["steps"] + row["particles_free"] * row["steps_free"])
    out["wall_s"] = round(float(row["wall_seconds"] + row["wall_seconds_free"]), 1)
    if reference:
        out.update(reference_errors(row, reference))
    return out


def window_raos(path, windows) -> dict:
    """Heave |z|/a and pitch |θ|/(ka) of a stored pedal point (its records ``path``, the .npz
    :func:`~fsiwave.rao.point.run_rao_point` writes) fitted at ω over each window (a, b) of ``windows`` (periods
    from the start) that its run covers, each against the body-free wave at the body centre over the same
    window: {"a-b": [heave, pitch]}. A lightly damped resonance still building up shows as RAOs that move
    from window to window."""
    from fsiwave.analysis.harmonics import fit_harmonic

    out = {}
    with np.load(path) as data:
        omega, k = float(data["fig_omega"]), float(data["fig_k"])
        period, end = 2 * math.pi / omega, float(data["motion_time"][-1])
        for a, b in windows:
            if b * period > end + 0.5 * period:
                continue
            window = dict(t_start=a * period, t_end=b * period)
            wave = fit_harmonic(data["free_time"], data["free_eta"][:, 0], omega, **window).amplitude
            heave = fit_harmonic(data["motion_time"], data["motion"][:, 1], omega, **window).amplitude
            pitch = fit_harmonic(data["motion_time"], data["motion"][:, 4], omega, **window).amplitude
            out[f"{a:g}-{b:g}"] = [float(heave / wave), float(pitch / (k * wave))]
    return out
