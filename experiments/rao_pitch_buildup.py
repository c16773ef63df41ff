"""How far has a lightly damped pitch resonance built up in an RAO run's fitting window?

A pedal RAO point starts with the body at rest inside the steady wave (``fsiwave rao``), so its motion is
the steady response minus a free oscillation that decays at the body's own damping; near resonance the
fitted amplitude is low until that transient has died out. This script puts the uncoupled pitch equation
(I55 + A55) θ'' + B55 θ' + C55 θ = Re(F5 e^{-iωt}) with bem2d's coefficients at the forcing frequency
(held constant: the free oscillation rings near ω at resonance) through the same start, θ(0) = θ'(0) = 0,
and fits it like a sweep point (``fit_harmonic`` over the last ``fit`` of ``periods`` periods). The ratio
to the steady amplitude is what the window alone costs the RAO, for the sharp RAO box and for the box with
bilges rounded to 0.04 m (``rao_rounded_box.py``), at the sweeps' three run lengths: 8 periods fitted over
4, 12 over 6 and 24 over 12. Beside it, the same windows on the SPH points' own records (the 36-period
rounded-box points of ``rao_rounded_box.py --resonance --periods 36``, its 24-period points at dx = 10 mm
(``--resonance --dx 0.01``) and the 24-period sharp-box points of
``rao_box_sweep.py --variant h2_freeslip_alpha002_L4_ka012_fixedbed_sweep24``, where they exist): heave and
pitch RAO fitted over successive windows, each against the body-free wave over the same window. Writes
``results/rao_pitch_buildup.md``.
Run: ``cd experiments && python rao_pitch_buildup.py``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import rao_box_sweep  # noqa: E402
import rao_rounded_box  # noqa: E402

RESULTS = HERE / "results"
WINDOWS = ((8, 4), (12, 6), (24, 12))
RECORD_WINDOWS = ((6, 12), (12, 18), (18, 24), (24, 30), (30, 36), (12, 24), (18, 36))  # periods from the start
RECORDS = {"bilges rounded 0.04 m, 36 periods": RESULTS / "rao_rounded_box_r40_resonance36" / "records",
           "bilges rounded 0.04 m, dx 10 mm, 24 periods": RESULTS / "rao_rounded_box_r40_resonance_dx10" / "records",
           "sharp box, 24 periods": RESULTS / "rao_box_h2_freeslip_alpha002_L4_ka012_fixedbed_sweep24" / "records"}
RATIOS = (3.0, 3.25, 3.5, 3.75, 4.0, 4.5)


def body_inputs(mesh: str) -> dict:
    """Mass, G, pitch inertia and outline of the sweep's body built from ``rao_box.toml`` with ``mesh``."""
    from fsiwave.rao import point_config
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.body import body_reference_inputs
    from fsiwave.scenes.config import load_config
    from fsiwave.sweep import sweep_points

    base = load_config(text=(HERE / "rao_box.toml").read_text(), sweep_base=True,
                       overrides=[f'body.mesh="{mesh}"', "sweep.wavelengths=[1.2]", "tank.length=4.0"])
    inputs = body_reference_inputs(build_scene(point_config(base, sweep_points(base, "pedal")[0], 3)[0]))
    inputs["polygon"] = inputs["polygon"] - np.array([inputs["cog"][0], 0.0])
    inputs["cog"] = inputs["cog"] - np.array([inputs["cog"][0], 0.0])
    return inputs


def started_from_rest(inertia, damping, stiffness, force, omega, t):
    """θ(t) (rad) of I θ'' + B θ' + C θ = Re(F e^{-iωt}) from rest at t = 0 (I kg·m²/m, B kg·m²/s/m,
    C N·m/m, F N·m/m, ω rad/s, t s); the steady amplitude is |θ_steady|."""
    steady = force / (stiffness - omega ** 2 * inertia - 1j * omega * damping)
    roots = np.roots([inertia, damping, stiffness])  # the free oscillation's two complex exponents
    # free part c1 e^{r1 t} + c2 e^{r2 t} cancelling the steady part's value and rate at t = 0
    value, rate = steady.real, (-1j * omega * steady).real
    c = np.linalg.solve(np.array([[1, 1], roots]), np.array([-value, -rate]))
    free = (c[:, None] * np.exp(roots[:, None] * t[None, :])).sum(axis=0).real
    return (steady * np.exp(-1j * omega * t)).real + free, abs(steady)


def record_windows() -> list:
    """Markdown rows: heave |z|/a and pitch |θ|/(ka) of each stored SPH point fitted over ``RECORD_WINDOWS``
    (periods from the start; the window's incident amplitude from the body-free run over the same window)."""
    from fsiwave.analysis.harmonics import fit_harmonic

    lines = ["| points | λ/L | " + " | ".join(f"periods {a}–{b}: heave / pitch" for a, b in RECORD_WINDOWS) + " |",
             "|" + "---|" * (2 + len(RECORD_WINDOWS))]
    for name, folder in RECORDS.items():
        for path in sorted(folder.glob("pedal_*.npz"), key=lambda p: float(p.stem.split("_L")[-1])):
            with np.load(path) as data:
                omega, k = float(data["fig_omega"]), float(data["fig_k"])
                period, end = 2 * np.pi / omega, float(data["motion_time"][-1])
                cells = [name, f"{2 * np.pi / k / 0.3:.3g}"]
                for a, b in RECORD_WINDOWS:
                    if b * period > end + 0.5 * period:
                        cells.append("–")
                        continue
                    window = dict(t_start=a * period, t_end=b * period)
                    wave = fit_harmonic(data["free_time"], data["free_eta"][:, 0], omega, **window).amplitude
                    heave = fit_harmonic(data["motion_time"], data["motion"][:, 1], omega, **window).amplitude
                    pitch = fit_harmonic(data["motion_time"], data["motion"][:, 4], omega, **window).amplitude
                    cells.append(f"{heave / wave:.3f} / {pitch / (k * wave):.3f}")
            lines.append("| " + " | ".join(cells) + " |")
    return lines


def main():
    import os

    from fsiwave.analysis.harmonics import fit_harmonic
    from fsiwave.constants import GRAVITY
    from fsiwave.theory.bem2d import section_rao

    os.chdir(HERE)
    rao_box_sweep.ensure_hull()
    sharp, rounded = rao_box_sweep.HULL, rao_rounded_box.rounded_hull(0.04)
    header = "| hull | λ/L | ω (rad/s) | damping ratio B55 / (2ω(I55 + A55)) | " + " | ".join(
        f"fitted / steady, {p} periods over the last {f}" for p, f in WINDOWS) + " |"
    lines = [header, "|" + "---|" * (4 + len(WINDOWS))]
    for name, mesh in (("sharp box", sharp), ("bilges rounded 0.04 m", rounded)):
        inputs = body_inputs(str(mesh.relative_to(HERE)))
        for ratio in RATIOS:
            k = 2 * np.pi / (ratio * 0.3)
            omega = float(np.sqrt(GRAVITY * k))  # deep-water incident wave (the pedal design)
            ref = section_rao(inputs["polygon"], omega, 0.3, inputs["mass"], inputs["cog"], inputs["inertia_pitch"],
                              dofs=("heave", "pitch"), incident="deep")
            inertia = inputs["inertia_pitch"] + float(ref.added_mass[2, 2])
            damping, stiffness = float(ref.damping[2, 2]), float(ref.stiffness[2, 2])
            force = complex(np.asarray(ref.exciting_force)[2])
            cells = [name, f"{ratio:g}", f"{omega:.3f}", f"{damping / (2 * omega * inertia):.3f}"]
            period = 2 * np.pi / omega
            for periods, fit in WINDOWS:
                t = np.linspace(0.0, periods * period, 40 * periods + 1)
                theta, steady = started_from_rest(inertia, damping, stiffness, force, omega, t)
                amp = fit_harmonic(t, theta, omega, t_start=(periods - fit) * period).amplitude
                cells.append(f"{amp / steady:.3f}")
            lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n\n" + "\n".join(record_windows()) + "\n"
    (RESULTS / "rao_pitch_buildup.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
