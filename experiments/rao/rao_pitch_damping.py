"""Does the SPH box's own pitch added inertia and damping account for its low pitch RAO at resonance?

The RAO box of ``rao_box.toml`` (0.3 m long, 0.16 m high, draft 0.08 m, G 0.05 m above the keel, water 0.3 m
deep) forced in pitch in still water (``fsiwave.studies.radiation.forced_radiation``: 0.03 rad about G, 7
periods in a 6 m tank, dx = 20 mm, the library's defaults) at the three frequencies round its pitch resonance
(λ/L = 3.5, 4, 4.5 in deep water). Heave and pitch of this symmetric box do not couple and surge is held, so
the pitch RAO is θ/(ka) = F5 / (k (C55 − ω²(I55 + A55) − iωB55)). With bem2d's exciting moment F5 (deep-water
incident wave, the pedal design) the case puts in once bem2d's A55, B55 (which gives bem2d's own RAO: a check)
and once the forced-pitch SPH values: the change of the RAO the SPH coefficients alone predict, to set beside
the free SPH box's pitch RAO in ``rao_box_sweep``.
"""

from __future__ import annotations

from typing import Iterator

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml

MASS = WATER_DENSITY * 0.3 * 0.08
COG_Y = -0.03
INERTIA = MASS * (0.3 ** 2 + 0.16 ** 2) / 12 + MASS * 0.03 ** 2
OMEGAS = {3.5: 7.661, 4.0: 7.16, 4.5: 6.757}
"""λ/L: ω (rad/s) of the deep-water wave of that length."""
RAO_BOX = {"beam": 0.3, "height": 0.16, "draft": 0.08, "depth": 0.3, "cog_above_keel": 0.05}


def pitch_rao(f5, k, omega, stiffness, added, damping) -> float:
    """|θ|/(ka) of the uncoupled pitch equation: exciting moment ``f5`` (N·m/m per m of wave amplitude), wave
    number ``k`` (rad/m), ``omega`` (rad/s), stiffness C55 (N·m/m), added inertia A55 (kg·m²/m), damping B55
    (kg·m²/s/m)."""
    return float(abs(f5 / (k * (stiffness - omega ** 2 * (INERTIA + added) - 1j * omega * damping))))


def predicted(ratio: float, omega: float, dx: float, periods: float, length: float) -> dict:
    """The forced-pitch coefficients at ``omega`` and the pitch RAO they predict against bem2d's."""
    from fsiwave.studies.radiation import forced_radiation
    from fsiwave.theory.bem2d import rectangle, section_rao

    forced = forced_radiation(omega, mode="pitch", amplitude=0.03, periods=periods, length=length, dx=dx, **RAO_BOX)
    ref = section_rao(rectangle(0.3, 0.08), omega, 0.3, MASS, (0.0, COG_Y), INERTIA, dofs=("heave", "pitch"),
                      incident="deep")
    k = omega ** 2 / GRAVITY
    f5 = complex(np.asarray(ref.exciting_force)[2])
    stiffness = float(ref.stiffness[2, 2])
    bem = float(abs(complex(ref.pitch_per_ka)))
    with_sph = pitch_rao(f5, k, omega, stiffness, forced["sph_A55"], forced["sph_B55"])
    row = {"lambda_over_L": ratio, "omega": omega, "dx": dx, "periods": periods, "tank_length": length,
           "sph_A55": forced["sph_A55"], "bem_A55": forced["bem_A55"], "sph_B55": forced["sph_B55"],
           "bem_B55": forced["bem_B55"], "pitch_rao_bem2d": bem,
           "pitch_rao_check": pitch_rao(f5, k, omega, stiffness, forced["bem_A55"], forced["bem_B55"]),
           "pitch_rao_with_sph_coefficients": with_sph, "predicted_change": with_sph / bem - 1,
           "particles": forced["particles"], "steps": forced["steps"], "wall_s": round(forced["wall_seconds"], 1)}
    config = tables_toml(
        tank={"kind": "periodic still tank (body_tanks.still_tank)", "length": length, "depth": 0.3},
        body={"shape": "box", **{k: v for k, v in RAO_BOX.items() if k != "depth"}, "dofs": ["pitch"]},
        motion={"mode": "pitch", "amplitude": 0.03, "omega": omega, "ramp_periods": 1.0}, run={"periods": periods},
        sph={k: forced[k] for k in ("dx", "h_factor", "alpha", "delta", "shifting", "slip", "body_slip")})
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per frequency and spacing (smoke: λ/L = 4 at 50 mm, 3 periods in a 3 m tank)."""
    if args.smoke:
        yield predicted(4.0, OMEGAS[4.0], 0.05, 3.0, 3.0)
        return
    for dx in args.dx or (0.02,):
        for ratio, omega in OMEGAS.items():
            yield predicted(ratio, omega, dx, 7.0, 6.0)
