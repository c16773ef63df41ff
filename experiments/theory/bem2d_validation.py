"""The 2D Rankine-panel reference (``fsiwave.theory.bem2d``) against closed forms and its own identities,
beyond the unit tests (theory only, no SPH). One row per table line (``table``, ``point``):

1. ``semicircle``: the heaving half-immersed circle (a = 1 m) against Ursell's (1949) deep-water multipole
   solution (the independent implementation in fsiwave.theory.ursell), at h/a = 10 and 20 (the finite-depth
   effect), K a = 0.1 … 2.5.
2. ``convergence``: the same at K a = 1, h/a = 16, against panel density; the energy error of the fixed body.
3. ``identities``: a rectangle (beam 0.4 m, draft 0.1 m, depth 0.5 m): far-field damping, Haskind exciting
   forces, energy, reciprocity and sensitivity to the truncation distance, k = 1 … 20 rad/m.
4. ``box_profile``: RAOs of a box profile (L = 1 m, draft 0.08 m, depth 0.6 m) at 24 λ/L from 0.5 to 4.
5. ``haskind_newman``: B_ii = |X_i|²/(2ρ g c_g) for the rectangle at kB = 8 against panel density.

Rows are stamped with the TOML text of their section and panels. Smoke: one point of each table.
"""

from __future__ import annotations

import time

import numpy as np

from fsiwave.analysis.rao import points_from_section
from fsiwave.analysis.reflection import wavenumber
from fsiwave.constants import GRAVITY as G, WATER_DENSITY as RHO
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml
from fsiwave.theory import bem2d, dispersion_omega, group_speed
from fsiwave.theory.ursell import ursell_semicircle_heave

SEMICIRCLE_MASS = RHO * np.pi / 2
RECTANGLE = {"beam": 0.4, "draft": 0.1, "depth": 0.5}


def _config(**section) -> str:
    return tables_toml(bem2d={k: v for k, v in section.items()})


def semicircle_rows(krs, depths):
    """Heave added mass and damping of the semicircle against Ursell at each K a of ``krs`` and h/a of ``depths``."""
    for kr in krs:
        ref = ursell_semicircle_heave(kr)
        for depth in depths:
            start = time.perf_counter()
            res = bem2d.section_rao(bem2d.semicircle(1.0), np.sqrt(G * kr), depth, SEMICIRCLE_MASS, (0.0, -0.2),
                                    SEMICIRCLE_MASS * 0.3)
            a = res.added_mass[1, 1] / SEMICIRCLE_MASS
            b = res.damping[1, 1] / (SEMICIRCLE_MASS * np.sqrt(G * kr))
            yield runner.stamp({
                "table": "semicircle", "point": f"Ka={kr:g}, h/a={depth:g}", "Ka": kr, "depth_over_a": depth,
                "added_mass_ursell": float(ref[0]), "damping_ursell": float(ref[1]), "added_mass": float(a),
                "damping": float(b), "added_mass_error": float(a / ref[0] - 1), "damping_error": float(b / ref[1] - 1),
                "panels": int(res.panel_count), "wall_s": round(time.perf_counter() - start, 2)},
                _config(body="semicircle", radius=1.0, Ka=kr, depth=depth, mass=SEMICIRCLE_MASS, cog=[0.0, -0.2],
                        inertia_pitch=SEMICIRCLE_MASS * 0.3))


def convergence_rows(settings):
    """The semicircle at K a = 1, h/a = 16 at each (body panel m, panels per wavelength) of ``settings``."""
    ref = ursell_semicircle_heave(1.0)
    for size, ppw in settings:
        start = time.perf_counter()
        res = bem2d.section_rao(bem2d.semicircle(1.0), np.sqrt(G), 16.0, SEMICIRCLE_MASS, (0.0, -0.2),
                                SEMICIRCLE_MASS * 0.3, panel_size=size, panels_per_wavelength=ppw)
        a = res.added_mass[1, 1] / SEMICIRCLE_MASS
        b = res.damping[1, 1] / (SEMICIRCLE_MASS * np.sqrt(G))
        yield runner.stamp({
            "table": "convergence", "point": f"panel={size:.4f}, ppw={ppw}", "panel_size": size,
            "panels_per_wavelength": ppw, "panels": int(res.panel_count), "added_mass_error": float(a / ref[0] - 1),
            "damping_error": float(b / ref[1] - 1),
            "energy_error": float(abs(res.reflection) ** 2 + abs(res.transmission) ** 2 - 1),
            "wall_s": round(time.perf_counter() - start, 2)},
            _config(body="semicircle", radius=1.0, Ka=1.0, depth=16.0, panel_size=size, panels_per_wavelength=ppw))


def identity_rows(ks):
    """The rectangle's identities (relative errors) at each wavenumber of ``ks`` (rad/m)."""
    beam, draft, depth = RECTANGLE["beam"], RECTANGLE["draft"], RECTANGLE["depth"]
    mass = RHO * beam * draft
    poly = bem2d.rectangle(beam, draft, 0.1)
    omega = dispersion_omega(np.asarray(ks, dtype=float), depth)
    kw = dict(depth=depth, mass=mass, cog=(0.0, -0.02), inertia_pitch=mass * (0.35 * beam) ** 2)
    res = bem2d.section_rao(poly, omega, **kw)
    far = bem2d.section_rao(poly, omega, truncation=6 * depth, **kw)
    for i, k in enumerate(ks):
        z = omega[i] ** 2 * res.added_mass[i, 1, 1] + 1j * omega[i] * res.damping[i, 1, 1]
        z_far = omega[i] ** 2 * far.added_mass[i, 1, 1] + 1j * omega[i] * far.damping[i, 1, 1]
        yield runner.stamp({
            "table": "identities", "point": f"k={k:g}", "k": float(k), "kB": float(k * beam),
            "farfield_damping_error": [float(res.damping_farfield[i, j, j] / res.damping[i, j, j] - 1) for j in range(3)],
            "haskind_error_heave_pitch": [float(abs(res.exciting_force_haskind[i, j] / res.exciting_force[i, j]) - 1)
                                          for j in (1, 2)],
            "energy_error": float(abs(res.reflection[i]) ** 2 + abs(res.transmission[i]) ** 2 - 1),
            "reciprocity_A13_over_A31_error": float(res.added_mass[i, 0, 2] / res.added_mass[i, 2, 0] - 1),
            "truncation_heave_impedance_change": float(abs(z - z_far) / abs(z_far)),
            "heave_rao": float(abs(res.rao[i, 1])), "pitch_per_ka": float(abs(res.pitch_per_ka[i]))},
            _config(body="rectangle", **RECTANGLE, freeboard=0.1, k=float(k), cog=[0.0, -0.02],
                    inertia_pitch=mass * (0.35 * beam) ** 2, truncation_far=6 * depth))


def box_profile_rows(n):
    """RAOs of the box profile at ``n`` wavelengths from 0.5 to 4 hull lengths."""
    length, draft, depth = 1.0, 0.08, 0.6
    mass = RHO * length * draft
    wavelengths = np.linspace(0.5, 4.0, n) * length
    omegas = dispersion_omega(2 * np.pi / wavelengths, depth)
    assert np.allclose(2 * np.pi / wavenumber(omegas, depth), wavelengths)
    start = time.perf_counter()
    res = bem2d.section_rao(bem2d.rectangle(length, draft, 0.08), omegas, depth, mass, (0.0, -0.02),
                            mass * (0.29 * length) ** 2)
    wall = time.perf_counter() - start
    for p, panels in zip(points_from_section(res, wall_seconds=wall), np.atleast_1d(res.panel_count)):
        yield runner.stamp({
            "table": "box_profile", "point": f"λ/L={p.wavelength / length:.4f}", "wavelength_over_length":
            float(p.wavelength / length), "omega": float(p.omega), "heave": float(p.heave_amplitude),
            "heave_phase_deg": float(p.heave_phase), "pitch_per_ka": float(p.pitch_amplitude),
            "pitch_phase_deg": float(p.pitch_phase), "panels": int(panels), "wall_s_all": round(wall, 2)},
            _config(body="rectangle", length=length, draft=draft, freeboard=0.08, depth=depth,
                    wavelength=float(p.wavelength), cog=[0.0, -0.02], inertia_pitch=mass * (0.29 * length) ** 2))


def haskind_newman_rows(ppws):
    """The rectangle's Haskind-Newman misfit at kB = 8 at each panel density of ``ppws`` (per wavelength)."""
    beam, draft, depth, k = RECTANGLE["beam"], RECTANGLE["draft"], RECTANGLE["depth"], 20.0
    mass = RHO * beam * draft
    omega = dispersion_omega(k, depth)
    c_g = group_speed(k, depth)
    for ppw in ppws:
        res = bem2d.section_rao(bem2d.rectangle(beam, draft, 0.1), omega, depth, mass, (0.0, -0.02),
                                mass * (0.35 * beam) ** 2, panels_per_wavelength=ppw)
        misfit = [float(abs(res.exciting_force[i]) ** 2 / (2 * RHO * G * c_g) / res.damping[i, i] - 1) for i in range(3)]
        yield runner.stamp({
            "table": "haskind_newman", "point": f"ppw={ppw}", "panels_per_wavelength": ppw,
            "panels": int(res.panel_count), "misfit_surge_heave_pitch": misfit},
            _config(body="rectangle", **RECTANGLE, freeboard=0.1, k=k, panels_per_wavelength=ppw))


def run(args):
    """Every table (smoke: one point of each)."""
    smoke = args.smoke
    yield from semicircle_rows([1.0] if smoke else [0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5],
                               (10.0,) if smoke else (10.0, 20.0))
    yield from convergence_rows(((np.pi / 24, 30),) if smoke else ((np.pi / 24, 30), (np.pi / 48, 60), (np.pi / 96, 120)))
    yield from identity_rows([5.0] if smoke else [1.0, 2.0, 5.0, 8.0, 10.0, 15.0, 20.0])
    yield from box_profile_rows(2 if smoke else 24)
    yield from haskind_newman_rows((40,) if smoke else (40, 80, 160))
