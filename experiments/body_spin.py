"""A half-submerged circular cylinder spun about its axis: does a free-slip hull feel any moment?

Circle radius R = 0.1 m, centre on the still water line, forced in pitch (rotation about its centre)
θ = θ₀ sin ωt (θ₀ = 0.1 rad, ω = 7.16 rad/s, ramp 1 period; rim speed 72 mm/s) in a periodic still tank
3 m long and 0.4 m deep, dx = 0.02 m, h = 2 dx. The hull's normal velocity is zero everywhere, so potential
flow (and a perfect free-slip wall) gives no flow and no moment at all; whatever moment the SPH fluid puts on
the cylinder is the wall treatment's tangential friction. The moment about the centre is fitted over
periods 2–N as M = (ω² A θ₀) sin ωt − (B ω θ₀) cos ωt, reported as the "added inertia" A (kg·m) and
"damping" B (kg·m²/s, per m) beside the RAO box's excess pitch damping (+0.16 kg·m²/s, docs/archive/rao_measurements.md).
Usage: ``python experiments/body_spin.py [--slip no-slip] [--alpha A] [--periods N]``.
"""

import math
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cli_options import float_option, slip_option  # noqa: E402
from fsiwave.simulation import run_body as run  # noqa: E402
from fsiwave.scenes.body_tanks import still_tank  # noqa: E402

RADIUS, OMEGA, THETA = 0.1, 7.16, 0.1


def circle_polygon(radius: float, n: int = 96) -> np.ndarray:
    """Counter-clockwise circle of ``radius`` (m) with its keel at y = 0, centred on x = 0."""
    angle = np.linspace(-0.5 * math.pi, 1.5 * math.pi, n, endpoint=False)
    return np.column_stack([radius * np.cos(angle), radius + radius * np.sin(angle)])


def main(slip="free-slip", alpha=0.002, periods=4.0, dx=0.02):
    """Spin the cylinder and return the fitted moment's A (kg·m per m) and B (kg·m²/s per m)."""
    from fsiwave.bodies import ForcedOscillation

    motion = ForcedOscillation("pitch", THETA, OMEGA, ramp_periods=1.0)
    particles, params, body = still_tank(circle_polygon(RADIUS), dx=dx, length=3.0, depth=0.4, draft=RADIUS,
                                         cog=(0.0, RADIUS), dofs=("pitch",), alpha=alpha, prescribed=motion,
                                         h_factor=2.0, slip=slip)
    period = 2 * math.pi / OMEGA
    start = time.time()
    t, _, _, solver = run(particles, params, body, periods * period, every=2)
    wall = time.time() - start
    moment = body.recorder.arrays()["fluid_moment"][:, 1]
    window = t >= period
    basis = np.column_stack([np.sin(OMEGA * t[window]), np.cos(OMEGA * t[window]), np.ones(window.sum())])
    coef = np.linalg.lstsq(basis, moment[window], rcond=None)[0]
    added = coef[0] / (OMEGA ** 2 * THETA)
    damping = -coef[1] / (OMEGA * THETA)
    print(f"{slip}, α = {alpha:g}: A = {added:+.4f} kg·m, B = {damping:+.4f} kg·m²/s per m (moment amplitude "
          f"{math.hypot(coef[0], coef[1]):.4f} N·m/m; mean {coef[2]:+.4f}); {particles.n} particles, "
          f"{solver.n_steps} steps, {wall:.0f} s")
    return added, damping


if __name__ == "__main__":
    slip, _, argv = slip_option(sys.argv[1:])
    slip = slip if "--slip" in sys.argv else "free-slip"
    alpha, _, argv = float_option(argv, "--alpha", "a", 0.002)
    periods, _, argv = float_option(argv, "--periods", "T", 4.0)
    main(slip, alpha, periods)
