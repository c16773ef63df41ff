"""How far has a lightly damped pitch resonance built up in an RAO run's fitting window?

A pedal RAO point starts with the body at rest inside the steady wave, so its motion is the steady response
minus a free oscillation that decays at the body's own damping; near resonance the fitted amplitude is low
until that transient has died out. This case puts the uncoupled pitch equation (I55 + A55) θ'' + B55 θ' +
C55 θ = Re(F5 e^{−iωt}), bem2d's coefficients at the forcing frequency (held constant: the free oscillation
rings near ω at resonance), through the same start θ(0) = θ'(0) = 0 and fits it as a sweep point is fitted
(``fit_harmonic`` over the last ``fit`` of ``periods`` periods): the ratio to the steady amplitude is what the
window alone costs the RAO, for the sharp RAO box (``rao_box.toml``) and the box with bilges rounded to 0.04 m,
at λ/L = 3 ... 4.5 (deep-water incident wave, the pedal design), for runs of 8 periods fitted over 4, 12 over 6
and 24 over 12 (the default). The SPH points' own RAOs over successive windows are in the rows of
``rao_box_sweep`` and ``rao_rounded_box`` (``windows_heave_pitch``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import numpy as np

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box.toml"
HULLS = {"sharp box": HERE.parent / "hulls_rao" / "box_030.stl",
         "bilges rounded 0.04 m": HERE.parent / "hulls_rao" / "rounded_box_030_r40.stl"}
WINDOWS = ((8, 4), (12, 6), (24, 12))
RATIOS = (3.0, 3.25, 3.5, 3.75, 4.0, 4.5)


def started_from_rest(inertia, damping, stiffness, force, omega, t):
    """θ(t) (rad) of I θ'' + B θ' + C θ = Re(F e^{−iωt}) from rest at t = 0 (I kg·m²/m, B kg·m²/s/m, C N·m/m,
    F N·m/m, ω rad/s, t s), and the steady amplitude |θ_steady| (rad)."""
    steady = force / (stiffness - omega ** 2 * inertia - 1j * omega * damping)
    roots = np.roots([inertia, damping, stiffness])  # the free oscillation's two complex exponents
    # free part c1 e^{r1 t} + c2 e^{r2 t} cancelling the steady part's value and rate at t = 0
    value, rate = steady.real, (-1j * omega * steady).real
    c = np.linalg.solve(np.array([[1, 1], roots]), np.array([-value, -rate]))
    free = (c[:, None] * np.exp(roots[:, None] * t[None, :])).sum(axis=0).real
    return (steady * np.exp(-1j * omega * t)).real + free, abs(steady)


def buildup(inputs: dict, depth: float, ratio: float, body_length: float) -> dict:
    """The window's cost at λ/L = ``ratio`` for the section ``inputs`` (:func:`fsiwave.rao.reference_inputs`)
    in ``depth`` (m): ω, the damping ratio B55 / (2ω(I55 + A55)) and fitted / steady per :data:`WINDOWS`."""
    from fsiwave.analysis.harmonics import fit_harmonic
    from fsiwave.constants import GRAVITY
    from fsiwave.theory.bem2d import section_rao

    k = 2 * np.pi / (ratio * body_length)
    omega = float(np.sqrt(GRAVITY * k))  # deep-water incident wave (the pedal design)
    ref = section_rao(inputs["polygon"], omega, depth, inputs["mass"], inputs["cog"], inputs["inertia_pitch"],
                      dofs=("heave", "pitch"), incident="deep")
    inertia = inputs["inertia_pitch"] + float(ref.added_mass[2, 2])
    damping, stiffness = float(ref.damping[2, 2]), float(ref.stiffness[2, 2])
    force = complex(np.asarray(ref.exciting_force)[2])
    period = 2 * np.pi / omega
    fitted = {}
    for periods, fit in WINDOWS:
        t = np.linspace(0.0, periods * period, 40 * periods + 1)
        theta, steady = started_from_rest(inertia, damping, stiffness, force, omega, t)
        fitted[f"{periods}_over_last_{fit}"] = float(fit_harmonic(t, theta, omega, t_start=(periods - fit) * period)
                                                     .amplitude / steady)
    return {"lambda_over_L": ratio, "omega": omega, "damping_ratio": damping / (2 * omega * inertia),
            "fitted_over_steady": fitted}


def run(args) -> Iterator[dict]:
    """One row per hull and λ/L (smoke: the sharp box at λ/L = 3.5)."""
    from fsiwave.rao import load_study, reference_inputs

    hulls = dict(list(HULLS.items())[:1]) if args.smoke else HULLS
    for name, mesh in hulls.items():
        base = load_study(SCENE, overrides=[f'body.mesh="{mesh.as_posix()}"', "sweep.wavelengths=[1.2]",
                                            "sph.settle=false", *(["sph.dx=0.05"] if args.smoke else [])])
        inputs, body_length = reference_inputs(base)
        for ratio in (3.5,) if args.smoke else RATIOS:
            yield runner.stamp({"hull": name, **buildup(inputs, base.tank.depth, ratio, body_length)}, base)
