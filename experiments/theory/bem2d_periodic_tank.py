"""Linear RAOs of a section in a periodic pedal tank against open water (``fsiwave.theory.bem2d``; theory only).

A pedal tank is periodic: the waves the body radiates and scatters travel round the tank and come back. The
inviscid linear steady state then has no radiation damping and depends on how close the body's own
wavenumber k_h (finite depth, rigid bottom for the body's waves) brings k_h·L to a multiple of 2π. Both use
the pedal design's incident wave (a deep-water wave sustained by the driven bottom). The box: B = 0.4 m,
T = 0.1 m, tank depth 0.5 m, G 0.02 m below the waterline; one row per λ/B (1.5 … 25) with |heave RAO| and
|pitch|/ka in open water and in tanks 1, 2 and 4 wavelengths long.

Rows are stamped with the TOML text of the section. Smoke: λ/B = 2.5 and 10, tanks 1 and 2 wavelengths long.
"""

from __future__ import annotations

import time

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml
from fsiwave.theory import bem2d

BEAM, DRAFT, DEPTH = 0.4, 0.1, 0.5
LAMBDA_OVER_BEAM = (1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.5, 10.0, 25.0)
TANKS = (1, 2, 4)
"""Tank lengths in wavelengths."""


def row(lam_over_b: float, tanks) -> dict:
    """The stamped row of one wavelength ``lam_over_b`` beams long: open water and each tank of ``tanks``
    (lengths in wavelengths)."""
    mass = WATER_DENSITY * BEAM * DRAFT
    kw = dict(mass=mass, cog=(0.0, -0.2 * DRAFT), inertia_pitch=mass * (0.35 * BEAM) ** 2, incident="deep")
    poly = bem2d.rectangle(BEAM, DRAFT, DRAFT)
    wavelength = lam_over_b * BEAM
    omega = np.sqrt(GRAVITY * 2 * np.pi / wavelength)
    start = time.perf_counter()
    open_water = bem2d.section_rao(poly, omega, DEPTH, **kw)
    heave, pitch = [], []
    for n in tanks:
        tank = bem2d.section_rao(poly, omega, DEPTH, tank_length=n * wavelength, **kw)
        heave.append(float(abs(tank.rao[1])))
        pitch.append(float(abs(tank.pitch_per_ka)))
    config = tables_toml(bem2d={"body": "rectangle", "beam": BEAM, "draft": DRAFT, "freeboard": DRAFT,
                                    "depth": DEPTH, "wavelength": wavelength, "cog": [0.0, -0.2 * DRAFT],
                                    "inertia_pitch": mass * (0.35 * BEAM) ** 2, "incident": "deep",
                                    "tank_wavelengths": list(tanks)})
    return runner.stamp({"lambda_over_beam": lam_over_b, "k_radiated_over_k": float(open_water.k_radiated / open_water.k),
                         "heave_open": float(abs(open_water.rao[1])), "pitch_per_ka_open": float(abs(open_water.pitch_per_ka)),
                         "tank_wavelengths": list(tanks), "heave_tank": heave, "pitch_per_ka_tank": pitch,
                         "wall_s": round(time.perf_counter() - start, 2)}, config)


def run(args):
    """One row per λ/B (smoke: two, in two tanks)."""
    for lam_over_b in ((2.5, 10.0) if args.smoke else LAMBDA_OVER_BEAM):
        yield row(lam_over_b, TANKS[:2] if args.smoke else TANKS)
