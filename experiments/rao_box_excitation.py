"""Wave exciting force on the fixed box of ``rao_box_sweep.py`` in the pedal tank, against the 2D linear
reference: which part of the RAO gap is the excitation?

The box (0.3 m long, 0.16 m high, draft 0.08 m, water 0.3 m deep, dx = 0.02 m, h = 2 dx, ka = 0.047) is
held fixed (``body.dofs = []``) at λ/L = 3, 4, 5 in the same pedal tank as the RAO points (relaxation
zone, steady start; free-slip hull, α = 0.002, where the forced-heave radiation coefficients are within
3 % of bem2d, docs/archive/rao_measurements.md). The vertical force and the pitch moment about G are fitted at ω over the
RAO window and divided by the incident amplitude measured without the body; reference:
``fsiwave.theory.bem2d.section_rao(...).exciting_force`` (direct diffraction, deep-water incident wave).

Writes ``results/rao_box_excitation/`` (the sweep) and ``results/rao_box_excitation.md``; with
``--tank-length L`` (m) the pedal tank holds the fewest whole wavelengths reaching L instead of 2 m, the
relaxation zone grows with it (the body keeps half a wavelength to the zone) and the names get ``_L<L>``.
``--radius R``: the box with its bilges rounded to R m (``rao_rounded_box.py``; reference of the same rounded
section; names get ``_r<mm>``); ``--dx DX`` (m; ``_dx<mm>``); ``--steepness S`` (H/λ; ``_s<S>``); ``--periods N``
(run N periods, fit the last N/2; ``_T<N>``). From 18 periods on the ``.md`` adds the heave force fitted over
successive 6-period windows, and with ``--rao DIR`` (an RAO sweep of the same hull and tank at the same
wavelengths, e.g. ``results/rao_rounded_box_r40_resonance_dx10``) the heave the uncoupled heave equation
gives from each window's force with the forced-heave A33, B33 of ``body_radiation.py`` beside the heave
that sweep's floating body shows over the same window.
Run: ``cd experiments && python rao_box_excitation.py [--tank-length L] [--wavelengths 0.9,1.2] [--radius R]
[--dx DX] [--steepness S] [--periods N] [--rao DIR]``.
"""

from __future__ import annotations

import math
import sys
import warnings
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
SETTINGS = ["sph.h_factor=2.0", "sph.alpha=0.002", 'body.slip="free-slip"', "body.dofs=[]",
            "sweep.wavelengths=[0.9, 1.2, 1.5]"]


def main():
    import os

    from fsiwave.analysis.harmonics import fit_harmonic
    from fsiwave.cli import main as cli
    from fsiwave.theory.bem2d import section_rao

    from rao_box_sweep import HULL, ensure_hull
    from rao_pitch_buildup import body_inputs
    from rao_rounded_box import rounded_hull

    def option(name):
        return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else None

    os.chdir(HERE)
    ensure_hull()
    settings, tag = list(SETTINGS), ""
    if option("--tank-length"):
        length = float(option("--tank-length"))
        settings.append(f"tank.length={length}")
        tag = f"_L{length:g}"
    if option("--wavelengths"):
        settings.append(f"sweep.wavelengths=[{option('--wavelengths')}]")
    hull = HULL
    if option("--radius"):
        hull = rounded_hull(float(option("--radius")))
        settings.append(f'body.mesh="{hull.relative_to(HERE)}"')
        tag += f"_r{round(1e3 * float(option('--radius')))}"
    if option("--dx"):
        settings.append(f"sph.dx={option('--dx')}")
        tag += f"_dx{round(1e3 * float(option('--dx')))}"
    if option("--steepness"):
        settings.append(f"sweep.steepness={option('--steepness')}")
        tag += f"_s{option('--steepness')}"
    periods_run = 24.0  # sweep.run_periods, its default
    if option("--periods"):
        periods = periods_run = float(option("--periods"))
        settings += [f"sweep.run_periods={periods:g}", f"sweep.fit_periods={periods / 2:g}"]
        tag += f"_T{periods:g}"
    out = RESULTS / f"rao_box_excitation{tag}"
    args = ["rao", "--config", "rao_box.toml", "--out", str(out), "--method", "pedal", "--workers", "2", "--quiet"]
    for s in settings:
        args += ["--set", s]
    code = cli(args)
    if code != 0:
        raise SystemExit(code)
    body = body_inputs(str(hull.relative_to(HERE)))
    lines = ["| point | λ/L | a_inc (mm) | F_y / a SPH (N/m²) | bem2d | err % | Δφ (°) | M / a SPH (N/m) | bem2d | err % | Δφ (°) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    references = {}  # bem2d at each point's ω, for the window table too
    for path in sorted((out / "records").glob("*.npz")):
        with np.load(path) as d:
            omega, t0, t1 = float(d["fig_omega"]), float(d["fig_window_start"]), float(d["fig_window_end"])
            lam, x_b = float(2 * math.pi / d["fig_k"]), float(d["fig_body_x"])
            incident = fit_harmonic(d["free_time"], d["free_eta"][:, 0], omega, t_start=t0, t_end=t1)
            force = fit_harmonic(d["motion_time"], d["fluid_force"][:, 1], omega, t_start=t0, t_end=t1)
            moment = fit_harmonic(d["motion_time"], d["fluid_moment"][:, 1], omega, t_start=t0, t_end=t1)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ref = section_rao(body["polygon"], omega, 0.3, body["mass"], body["cog"], body["inertia_pitch"],
                              dofs=("heave", "pitch"), incident="deep")
        references[path] = ref
        a = incident.complex_amplitude
        cells = [path.stem, f"{lam / 0.3:.3g}", f"{1e3 * abs(a):.2f}"]
        for sph, ref_value in ((force.complex_amplitude / a, ref.exciting_force[1]),
                               (moment.complex_amplitude / a, ref.exciting_force[2])):
            dphi = (math.degrees(np.angle(sph / ref_value)) + 180) % 360 - 180
            cells += [f"{abs(sph):.4g}", f"{abs(ref_value):.4g}", f"{100 * (abs(sph) / abs(ref_value) - 1):+.1f}",
                      f"{dphi:+.0f}"]
        lines.append("| " + " | ".join(cells) + " |")
    if periods_run >= 18:
        radiation_names = (f"_dx{float(option('--dx') or 0.02):g}_",
                           f"_r{float(option('--radius')):g}" if option("--radius") else None)
        lines += ["", *window_table(references, body, option("--rao"), radiation_names)]
    text = "\n".join(lines) + "\n"
    (RESULTS / f"rao_box_excitation{tag}.md").write_text(text)
    print(text)


def window_table(references: dict, body: dict, rao_folder: str | None, radiation_names: tuple) -> list:
    """Markdown rows: the heave exciting force per body-free wave of each point (``references``: records
    path -> its bem2d ``SectionRAO``) fitted over successive 6-period windows (3 periods apart); with ``rao_folder`` (an RAO sweep of the
    same hull, tank and wavelengths), beside it the heave the uncoupled heave equation gives from that force
    and the forced-heave A33, B33 of ``body_radiation.py`` at the same ω (its file names holding
    ``radiation_names`` = (dx part, bilge-radius part or None for the sharp box), where such a file exists),
    |z|/a = |F/a| / |C33 − ω² (m + A33) − iω B33|, and the heave RAO the floating body's run measures over
    the same window."""
    import json

    from fsiwave.analysis.harmonics import fit_harmonic

    lines = ["| point | periods | F_y / a | err % vs bem2d | heave / a from F, SPH A33 B33 | heave / a measured |",
             "|---|---|---|---|---|---|"]
    for path, ref in references.items():
        with np.load(path) as d:
            data = {name: d[name] for name in d.files}
        omega = float(data["fig_omega"])
        period = 2 * math.pi / omega
        dx_name, radius_name = radiation_names
        radiation = next((json.loads(p.read_text()) for p in RESULTS.glob(f"body_radiation_*raobox_w{omega:.4g}_*.json")
                          if dx_name in p.name and "pitch" not in p.name
                          and (radius_name in p.name if radius_name else "_r0" not in p.name)), None)
        # the floating body's point of the same wavelength (file names end _L<λ>)
        floating = next(Path(rao_folder, "records").glob(f"pedal_*_L{path.stem.split('_L')[-1]}.npz"), None) \
            if rao_folder is not None else None
        if floating is not None:
            with np.load(floating) as d:
                floating = {name: d[name] for name in d.files}
        end = float(data["motion_time"][-1])
        for start in range(3, int(end / period) - 5, 3):
            window = dict(t_start=start * period, t_end=(start + 6) * period)
            a = fit_harmonic(data["free_time"], data["free_eta"][:, 0], omega, **window).complex_amplitude
            force = fit_harmonic(data["motion_time"], data["fluid_force"][:, 1], omega, **window).complex_amplitude
            per_wave = abs(force / a)
            cells = [path.stem, f"{start}–{start + 6}", f"{per_wave:.4g}",
                     f"{100 * (per_wave / abs(ref.exciting_force[1]) - 1):+.1f}"]
            if radiation is not None:
                impedance = abs(radiation["C33"] - omega ** 2 * (body["mass"] + radiation["sph_A33"])
                                - 1j * omega * radiation["sph_B33"])
                cells.append(f"{per_wave / impedance:.3f}")
            else:
                cells.append("–")
            if floating is not None:
                wave = fit_harmonic(floating["free_time"], floating["free_eta"][:, 0], omega, **window).amplitude
                heave = fit_harmonic(floating["motion_time"], floating["motion"][:, 1], omega, drift=True,
                                     **window).amplitude
                cells.append(f"{heave / wave:.3f}")
            else:
                cells.append("–")
            lines.append("| " + " | ".join(cells) + " |")
    return lines


if __name__ == "__main__":
    main()
