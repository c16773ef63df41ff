"""Forced heave oscillation of a 2D box (prescribed motion): SPH radiation force against bem2d.

Box 0.32 m x 0.2 m, draft 0.1 m, heaving ξ = A sin(ωt) (A = 5 mm, ramp 1 period) in a periodic tank
3.0 m long and 0.4 m deep, dx = 0.02 m.  The fluid force minus the weight-balancing mean is fitted by
least squares over periods 2-3 as F = F_s sin ωt + F_c cos ωt; linear theory gives
F = (-C33 + ω² A33) ξ - B33 dξ/dt with A33, B33 from fsiwave.theory.bem2d in the same depth.
Writes experiments/results/body_radiation.json (``_a<alpha>_dx<DX>_h<H>[_free-slip]`` for other settings).
Usage: python experiments/body_radiation.py [omega [alpha]] [--dx DX] [--h-factor H] [--slip free-slip]
[--rao-box]; ``--rao-box`` forces the box of ``rao_box_sweep.py`` instead (0.3 m x 0.16 m, draft 0.08 m,
water 0.3 m deep; names get ``_raobox_w<omega>``).
"""

import json
import math
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from body_tank import G, RHO0, box_polygon, options, run, slip_option, still_tank  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_radiation.json"
BEAM, HEIGHT, DRAFT, DEPTH, AMPLITUDE = 0.32, 0.2, 0.1, 0.4, 0.005


def main(omega=6.7, alpha=0.02, periods=3.0, dx=0.02, h_factor=None, slip="no-slip", out=OUT):
    from fsiwave.bodies import ForcedOscillation
    from fsiwave.theory.bem2d import rectangle, section_rao

    mass = RHO0 * BEAM * DRAFT
    r = section_rao(rectangle(BEAM, DRAFT), omega, DEPTH, mass, (0.0, 0.0), mass * (BEAM ** 2 + HEIGHT ** 2) / 12)
    a33, b33 = float(r.added_mass[1, 1]), float(r.damping[1, 1])
    c33 = RHO0 * G * BEAM
    motion = ForcedOscillation("heave", AMPLITUDE, omega, ramp_periods=1.0)
    particles, params, body = still_tank(box_polygon(BEAM, HEIGHT), dx=dx, length=3.0, depth=DEPTH, draft=DRAFT,
                                         cog=(0.0, HEIGHT / 2), dofs=("heave",), alpha=alpha, prescribed=motion,
                                         h_factor=h_factor, slip=slip)
    period = 2 * math.pi / omega
    start = time.time()
    t, m, f, solver = run(particles, params, body, periods * period, every=2)
    wall = time.time() - start
    window = t >= periods * period - 2 * period
    fy = f[window, 1] - mass * G
    basis = np.column_stack([np.sin(omega * t[window]), np.cos(omega * t[window]), np.ones(window.sum())])
    coef = np.linalg.lstsq(basis, fy, rcond=None)[0]
    expected_sin = (-c33 + omega ** 2 * a33) * AMPLITUDE
    expected_cos = -b33 * omega * AMPLITUDE
    sph_a33 = (coef[0] / AMPLITUDE + c33) / omega ** 2
    sph_b33 = -coef[1] / (omega * AMPLITUDE)
    result = {"omega": omega, "alpha": alpha, "dx": dx, "h_factor": params.h_factor, "slip": slip,
              "amplitude": AMPLITUDE, "bem_A33": a33, "bem_B33": b33,
              "sph_A33": float(sph_a33), "sph_B33": float(sph_b33), "fit_sin": float(coef[0]),
              "fit_cos": float(coef[1]), "expected_sin": expected_sin, "expected_cos": expected_cos,
              "particles": int(particles.n), "steps": int(solver.n_steps), "wall_seconds": wall}
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    print(f"omega {omega}: A33 SPH {sph_a33:.2f} vs bem2d {a33:.2f} kg/m ({100 * (sph_a33 / a33 - 1):+.1f} %); "
          f"B33 SPH {sph_b33:.1f} vs bem2d {b33:.1f} kg/m/s ({100 * (sph_b33 / b33 - 1):+.1f} %); "
          f"{particles.n} particles, {solver.n_steps} steps, {wall:.0f} s")
    return result


if __name__ == "__main__":
    (dx, h_factor, suffix), argv = options(sys.argv[1:])
    slip, slip_suffix, argv = slip_option(argv)
    suffix += slip_suffix
    if "--rao-box" in argv:
        argv.remove("--rao-box")
        BEAM, HEIGHT, DRAFT, DEPTH = 0.3, 0.16, 0.08, 0.3
        suffix += f"_raobox_w{float(argv[0]) if argv else 6.7:g}"
    values = [float(a) for a in argv[:2]]
    if suffix and len(values) > 1:
        suffix = f"_a{values[1]:g}" + suffix
    main(*values, dx=dx, h_factor=h_factor, slip=slip, out=OUT.with_name(f"body_radiation{suffix}.json"))
