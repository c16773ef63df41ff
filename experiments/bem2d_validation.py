"""Validation tables of the 2D Rankine-panel reference (fsiwave.theory.bem2d), larger than the unit tests.

1. Heaving half-immersed circle against Ursell's (1949) deep-water multipole solution (the independent
   implementation in tests/test_bem2d.py), at two depths to show the finite-depth effect.
2. Panel convergence of the same case at K a = 1.
3. A rectangular section (beam 0.4 m, draft 0.1 m, depth 0.5 m): energy and Haskind identities,
   reciprocity, sensitivity to the truncation distance, across frequencies.
4. RAOs of a box profile (L = 1 m) against λ/L: CSV and figure under out/bem2d/ (git-ignored).
5. Haskind-Newman relation B_ii = |X_i|²/(2ρ g c_g) for the rectangle at kB = 8 against panel density.

Run: python experiments/bem2d_validation.py [--quick]
"""

from __future__ import annotations

import argparse
import importlib.util
import pathlib
import time

import numpy as np

from fsiwave.analysis.rao import points_from_section, write_rao_csv
from fsiwave.analysis.reflection import wavenumber
from fsiwave.analysis.rao_plots import plot_rao
from fsiwave.constants import GRAVITY as G, WATER_DENSITY as RHO
from fsiwave.theory import bem2d, dispersion_omega, group_speed

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _ursell():
    spec = importlib.util.spec_from_file_location("test_bem2d", ROOT / "tests" / "test_bem2d.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.ursell_semicircle_heave


def semicircle_table(krs, depths):
    ursell = _ursell()
    mass = RHO * np.pi / 2
    print("\n1. heaving semicircle (a = 1 m) vs Ursell multipoles (deep water)")
    columns = " | ".join(f"h/a={d:<4g} dA%     dB%   panels  s" for d in depths)
    print(f"{'Ka':>5} {'A_ref':>8} {'B_ref':>8} | {columns}")
    for kr in krs:
        ref = ursell(kr)
        cells = []
        for depth in depths:
            t0 = time.perf_counter()
            res = bem2d.section_rao(bem2d.semicircle(1.0), np.sqrt(G * kr), depth, mass, (0.0, -0.2), mass * 0.3)
            dt = time.perf_counter() - t0
            a = res.added_mass[1, 1] / mass
            b = res.damping[1, 1] / (mass * np.sqrt(G * kr))
            cells.append(f"{100 * (a / ref[0] - 1):+7.2f} {100 * (b / ref[1] - 1):+7.2f} {res.panel_count:6d} "
                         f"{dt:5.1f}")
        print(f"{kr:5.2f} {ref[0]:8.4f} {ref[1]:8.4f} | " + " | ".join(f"        {c}" for c in cells))


def convergence_table():
    ursell = _ursell()
    mass = RHO * np.pi / 2
    ref = ursell(1.0)
    print("\n2. convergence at Ka = 1, h/a = 16 (errors vs Ursell, energy error of the fixed body)")
    print(f"{'body panel':>10} {'ppw':>4} {'panels':>6} {'dA%':>7} {'dB%':>7} {'|R|²+|T|²-1':>12} {'s':>5}")
    for size, ppw in ((np.pi / 24, 30), (np.pi / 48, 60), (np.pi / 96, 120)):
        t0 = time.perf_counter()
        res = bem2d.section_rao(bem2d.semicircle(1.0), np.sqrt(G), 16.0, mass, (0.0, -0.2), mass * 0.3,
                                panel_size=size, panels_per_wavelength=ppw)
        dt = time.perf_counter() - t0
        a = res.added_mass[1, 1] / mass
        b = res.damping[1, 1] / (mass * np.sqrt(G))
        energy = abs(res.reflection) ** 2 + abs(res.transmission) ** 2 - 1
        print(f"{size:10.4f} {ppw:4d} {res.panel_count:6d} {100 * (a / ref[0] - 1):+7.2f} "
              f"{100 * (b / ref[1] - 1):+7.2f} {energy:+12.2e} {dt:5.1f}")


def box_identities(ks):
    beam, draft, depth = 0.4, 0.1, 0.5
    mass = RHO * beam * draft
    poly = bem2d.rectangle(beam, draft, 0.1)
    omega = dispersion_omega(ks, depth)
    kw = dict(depth=depth, mass=mass, cog=(0.0, -0.02), inertia_pitch=mass * (0.35 * beam) ** 2)
    res = bem2d.section_rao(poly, omega, **kw)
    far = bem2d.section_rao(poly, omega, truncation=6 * depth, **kw)
    print("\n3. rectangle B = 0.4 m, T = 0.1 m, h = 0.5 m (default panels): identities (relative errors %)")
    print(f"{'k':>5} {'kB':>5} {'B11ff':>7} {'B22ff':>7} {'B33ff':>7} {'X2hask':>7} {'X3hask':>7} {'E-1':>7} "
          f"{'A13/A31':>8} {'trunc dZ22':>10} {'heave':>6} {'pitch/ka':>8}")
    for i, k in enumerate(ks):
        bff = [100 * (res.damping_farfield[i, j, j] / res.damping[i, j, j] - 1) for j in range(3)]
        hk = [100 * (abs(res.exciting_force_haskind[i, j] / res.exciting_force[i, j]) - 1) for j in (1, 2)]
        energy = 100 * (abs(res.reflection[i]) ** 2 + abs(res.transmission[i]) ** 2 - 1)
        recip = 100 * (res.added_mass[i, 0, 2] / res.added_mass[i, 2, 0] - 1)
        z = omega[i] ** 2 * res.added_mass[i, 1, 1] + 1j * omega[i] * res.damping[i, 1, 1]
        z_far = omega[i] ** 2 * far.added_mass[i, 1, 1] + 1j * omega[i] * far.damping[i, 1, 1]
        print(f"{k:5.1f} {k * beam:5.2f} {bff[0]:+7.2f} {bff[1]:+7.2f} {bff[2]:+7.2f} {hk[0]:+7.2f} {hk[1]:+7.2f} "
              f"{energy:+7.2f} {recip:+8.2f} {100 * abs(z - z_far) / abs(z_far):10.2f} "
              f"{abs(res.rao[i, 1]):6.3f} {abs(res.pitch_per_ka[i]):8.3f}")


def box_profile_rao(out_dir, n):
    length, draft, depth = 1.0, 0.08, 0.6
    mass = RHO * length * draft
    poly = bem2d.rectangle(length, draft, 0.08)
    wavelengths = np.linspace(0.5, 4.0, n) * length
    k = 2 * np.pi / wavelengths
    omegas = dispersion_omega(k, depth)
    assert np.allclose(2 * np.pi / wavenumber(omegas, depth), wavelengths)
    t0 = time.perf_counter()
    res = bem2d.section_rao(poly, omegas, depth, mass, (0.0, -0.02), mass * (0.29 * length) ** 2)
    dt = time.perf_counter() - t0
    points = points_from_section(res, wall_seconds=dt)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_rao_csv(out_dir / "bem2d_box_profile_rao.csv", points)
    plot_rao(points, length, path=out_dir / "bem2d_box_profile_rao.png",
             title="box profile L = 1 m, T = 0.08 m, h = 0.6 m (bem2d)")
    print(f"\n4. box profile RAO sweep: {n} wavelengths in {dt:.1f} s, panels {res.panel_count.min()}-"
          f"{res.panel_count.max()}; files in {out_dir}")
    for p in points[:: max(1, n // 8)]:
        print(f"   λ/L = {p.wavelength / length:4.2f}  heave {p.heave_amplitude:6.3f} ({p.heave_phase:+7.1f}°)  "
              f"pitch/ka {p.pitch_amplitude:6.3f} ({p.pitch_phase:+7.1f}°)")


def haskind_newman_convergence():
    beam, draft, depth, k = 0.4, 0.1, 0.5, 20.0
    mass = RHO * beam * draft
    omega = dispersion_omega(k, depth)
    c_g = group_speed(k, depth)
    print("\n5. Haskind-Newman B_ii = |X_i|²/(2ρ g c_g), rectangle at kB = 8: relative misfit %")
    print(f"{'ppw':>4} {'panels':>6} {'surge':>7} {'heave':>7} {'pitch':>7}")
    for ppw in (40, 80, 160):
        res = bem2d.section_rao(bem2d.rectangle(beam, draft, 0.1), omega, depth, mass, (0.0, -0.02),
                                mass * (0.35 * beam) ** 2, panels_per_wavelength=ppw)
        mis = [100 * (abs(res.exciting_force[i]) ** 2 / (2 * RHO * G * c_g) / res.damping[i, i] - 1) for i in range(3)]
        print(f"{ppw:4d} {res.panel_count:6d} {mis[0]:+7.2f} {mis[1]:+7.2f} {mis[2]:+7.2f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer frequencies")
    args = parser.parse_args()
    krs = [0.5, 1.0, 2.0] if args.quick else [0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5]
    semicircle_table(krs, (10.0, 20.0))
    convergence_table()
    box_identities(np.array([2.0, 5.0, 10.0, 20.0] if args.quick else [1.0, 2.0, 5.0, 8.0, 10.0, 15.0, 20.0]))
    box_profile_rao(ROOT / "out" / "bem2d", 8 if args.quick else 24)
    haskind_newman_convergence()


if __name__ == "__main__":
    main()
