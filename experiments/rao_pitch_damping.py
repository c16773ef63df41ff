"""Does the SPH box's own pitch added inertia and damping account for its low pitch RAO at resonance?

The RAO box of ``rao_box_sweep.py`` (0.3 m long, draft 0.08 m, G 0.05 m above the keel, water 0.3 m deep)
forced in pitch (``body_radiation.py <ω> 0.002 --pitch 0.03 --periods 7 --tank-length 6 --h-factor 2
--slip free-slip --rao-box``: dx 0.02 m, h 2 dx, α 0.002, free-slip hull, the sweep's setting) at the
three frequencies around the pitch resonance (λ/L = 3.5, 4, 4.5 in deep water). Heave and pitch of this
symmetric box do not couple and surge is held, so the pitch RAO is
θ/(ka) = F5 / (k (C55 − ω²(I55 + A55) − iωB55)). With bem2d's exciting moment F5 (deep-water incident
wave, the pedal design) the script puts in once bem2d's A55, B55 (which gives bem2d's own RAO: a check) and
once the forced-pitch SPH values, and prints the predicted change of the RAO beside the one the free SPH
box shows in the sweep (``rao_box_sweep.py --variant h2_freeslip_alpha002_L4_ka012_fixedbed_long``).
Writes ``results/rao_pitch_damping.md``.
"""

import json
import math
from pathlib import Path

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY

RESULTS = Path(__file__).resolve().parent / "results"
MASS = WATER_DENSITY * 0.3 * 0.08
COG_Y = -0.03
INERTIA = MASS * (0.3 ** 2 + 0.16 ** 2) / 12 + MASS * 0.03 ** 2
OMEGAS = {3.5: 7.661, 4.0: 7.16, 4.5: 6.757}
SWEEP = RESULTS / "rao_box_h2_freeslip_alpha002_L4_ka012_fixedbed_long" / "points"


def forced(omega):
    path = RESULTS / f"body_radiation_a0.002_dx0.02_h2_free-slip_raobox_w{omega:g}_pitch0.03_T7_L6.json"
    return json.loads(path.read_text())


def pitch_rao(f5, k, omega, stiffness, added, damping):
    """|θ|/(ka) of the uncoupled pitch equation (per unit wave amplitude, ``f5`` N·m/m per m)."""
    return abs(f5 / (k * (stiffness - omega ** 2 * (INERTIA + added) - 1j * omega * damping)))


def main():
    from fsiwave.theory.bem2d import rectangle, section_rao

    sweep = {}
    for path in SWEEP.glob("*.json"):
        r = json.loads(path.read_text())["result"]
        sweep[round(r["wavelength"] / 0.3, 1)] = r
    lines = ["| λ/L | ω (rad/s) | A55 SPH / bem2d | B55 SPH / bem2d | bem2d RAO | check | predicted with SPH A55, B55 |"
             " change | free SPH box in the sweep | change |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for ratio, omega in OMEGAS.items():
        f = forced(omega)
        ref = section_rao(rectangle(0.3, 0.08), omega, 0.3, MASS, (0.0, COG_Y), INERTIA, dofs=("heave", "pitch"),
                          incident="deep")
        k = omega ** 2 / GRAVITY
        f5 = complex(np.asarray(ref.exciting_force)[2])
        stiffness = float(ref.stiffness[2, 2])
        check = pitch_rao(f5, k, omega, stiffness, f["bem_A55"], f["bem_B55"])
        predicted = pitch_rao(f5, k, omega, stiffness, f["sph_A55"], f["sph_B55"])
        bem = abs(complex(ref.pitch_per_ka))
        measured = sweep.get(ratio, {}).get("pitch_amplitude", math.nan)
        lines.append(f"| {ratio:g} | {omega:.3f} | {f['sph_A55']:.4f} / {f['bem_A55']:.4f} | "
                     f"{f['sph_B55']:.3f} / {f['bem_B55']:.3f} | {bem:.2f} | {check:.2f} | {predicted:.2f} | "
                     f"{100 * (predicted / bem - 1):+.0f} % | {measured:.2f} | {100 * (measured / bem - 1):+.0f} % |")
    text = "\n".join(lines) + "\n"
    (RESULTS / "rao_pitch_damping.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
