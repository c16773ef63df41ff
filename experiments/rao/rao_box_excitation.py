"""The wave exciting force on the fixed box of ``rao_box_sweep`` in the pedal tank, against the 2D linear
reference: which part of the RAO gap is the excitation?

The box of ``rao_box.toml`` held fixed (``body.dofs = []``) at λ/L = 3, 4, 5 in the same pedal tank as the RAO
points (relaxation zone, steady start, the default RAO protocol), dx = 20 mm. The vertical force and the pitch
moment about G are fitted at ω over the RAO window and divided by the incident amplitude measured without the
body; reference: ``fsiwave.theory.bem2d.section_rao(...).exciting_force`` (direct diffraction, deep-water
incident wave, the pedal design). The heave force per body-free wave is also fitted over successive 6-period
windows 3 periods apart, to show whether it settles through the run.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box.toml"
SETTINGS = ["body.dofs=[]", "sweep.wavelengths=[0.9, 1.2, 1.5]"]
SMOKE = ["sph.dx=0.05", "sph.settle=false", "sweep.run_periods=1", "sweep.fit_periods=1", "sweep.wavelengths=[0.9]"]


def excitation(records: Path, inputs: dict, depth: float) -> dict:
    """Heave force and pitch moment per unit incident wave of the point whose records are ``records`` (.npz),
    against bem2d's exciting force of the section ``inputs`` (:func:`fsiwave.rao.reference_inputs`) in
    ``depth`` (m): amplitudes (N/m², N/m), errors and phase differences (deg); and the heave force per wave
    over 6-period windows."""
    from fsiwave.analysis.harmonics import fit_harmonic
    from fsiwave.theory.bem2d import section_rao

    with np.load(records) as d:
        data = {name: d[name] for name in d.files}
    omega, t0, t1 = float(data["fig_omega"]), float(data["fig_window_start"]), float(data["fig_window_end"])

    def per_wave(signal, start, end):
        wave = fit_harmonic(data["free_time"], data["free_eta"][:, 0], omega, t_start=start, t_end=end)
        load = fit_harmonic(data["motion_time"], signal, omega, t_start=start, t_end=end)
        return load.complex_amplitude / wave.complex_amplitude, wave.amplitude

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = section_rao(inputs["polygon"], omega, depth, inputs["mass"], inputs["cog"], inputs["inertia_pitch"],
                          dofs=("heave", "pitch"), incident="deep")
    out = {"omega": omega, "wavelength": float(2 * math.pi / data["fig_k"])}
    force, wave = per_wave(data["fluid_force"][:, 1], t0, t1)
    moment, _ = per_wave(data["fluid_moment"][:, 1], t0, t1)
    out["incident_mm"] = 1e3 * float(wave)
    for name, sph, expected in (("heave_force", force, ref.exciting_force[1]),
                                ("pitch_moment", moment, ref.exciting_force[2])):
        out[f"{name}_per_wave"] = float(abs(sph))
        out[f"{name}_bem2d"] = float(abs(expected))
        out[f"{name}_error"] = float(abs(sph) / abs(expected) - 1)
        out[f"{name}_phase_diff_deg"] = float((math.degrees(np.angle(sph / expected)) + 180) % 360 - 180)
    period = 2 * math.pi / omega
    windows = []
    for start in range(3, int(float(data["motion_time"][-1]) / period) - 5, 3):
        value, _ = per_wave(data["fluid_force"][:, 1], start * period, (start + 6) * period)
        windows.append({"periods": [start, start + 6], "heave_force_per_wave": float(abs(value)),
                        "error": float(abs(value) / abs(ref.exciting_force[1]) - 1)})
    out["heave_force_windows"] = windows
    return out


def run(args) -> Iterator[dict]:
    """One row per wavelength and spacing (smoke: one point at 50 mm over one period)."""
    from fsiwave.rao import load_study, reference_inputs, run_points
    from fsiwave.sweep import sweep_points

    for dx in (0.05,) if args.smoke else args.dx or (0.02,):
        base = load_study(SCENE, overrides=[f"sph.dx={dx}", *SETTINGS, *(SMOKE if args.smoke else [])])
        out = args.out / "raw" / f"rao_box_excitation_dx{1e3 * dx:g}{'_smoke' if args.smoke else ''}"
        study = run_points(base, out, method="pedal")
        inputs, body_length = reference_inputs(base)
        for point, row in zip(sweep_points(base, "pedal"), study.rows):
            result = excitation(out / "records" / f"{point.key}.npz", inputs, base.tank.depth)
            yield runner.stamp({"dx": dx, "lambda_over_L": result["wavelength"] / body_length, **result,
                                "incident_error": row["incident_error"], "particles": row["particles"],
                                "steps": row["steps"], "wall_s": round(row["wall_seconds"] + row["wall_seconds_free"], 1)},
                               base)
