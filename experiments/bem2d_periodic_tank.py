"""Linear RAOs of a section in a periodic pedal tank against open water (fsiwave.theory.bem2d).

A pedal tank is periodic: the waves the body radiates and scatters travel round the tank and come back.
The inviscid linear steady state then has no radiation damping and depends on how close the body's own
wavenumber k_h (finite depth, rigid bottom for the body's waves) brings k_h·L to a multiple of 2π.
Both cases use the pedal design's incident wave (deep-water wave sustained by the driven bottom).

Run: python experiments/bem2d_periodic_tank.py [--beam 0.4 --draft 0.1 --depth 0.5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.theory import bem2d


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--beam", type=float, default=0.4)
    parser.add_argument("--draft", type=float, default=0.1)
    parser.add_argument("--depth", type=float, default=0.5)
    parser.add_argument("--waves", type=int, nargs="+", default=[1, 2, 4], help="tank lengths in wavelengths")
    args = parser.parse_args()
    beam, draft, depth = args.beam, args.draft, args.depth
    mass = WATER_DENSITY * beam * draft
    kw = dict(mass=mass, cog=(0.0, -0.2 * draft), inertia_pitch=mass * (0.35 * beam) ** 2, incident="deep")
    poly = bem2d.rectangle(beam, draft, draft)
    print(f"box B = {beam} m, T = {draft} m, tank depth {depth} m; |heave RAO| (pitch/ka) open vs periodic")
    header = " ".join(f"{'L=' + str(n) + 'λ':>16}" for n in args.waves)
    print(f"{'λ/B':>6} {'k_h/k':>6} {'open':>16} {header}")
    t0 = time.perf_counter()
    for lam_over_b in (1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.5, 10.0, 25.0):
        wavelength = lam_over_b * beam
        omega = np.sqrt(GRAVITY * 2 * np.pi / wavelength)
        open_water = bem2d.section_rao(poly, omega, depth, **kw)
        cells = []
        for n in args.waves:
            tank = bem2d.section_rao(poly, omega, depth, tank_length=n * wavelength, **kw)
            cells.append(f"{abs(tank.rao[1]):7.3f} ({abs(tank.pitch_per_ka):6.3f})")
        print(f"{lam_over_b:6.1f} {open_water.k_radiated / open_water.k:6.3f} "
              f"{abs(open_water.rao[1]):7.3f} ({abs(open_water.pitch_per_ka):6.3f}) " + " ".join(cells))
    print(f"({time.perf_counter() - t0:.1f} s)")


if __name__ == "__main__":
    main()
