"""Coarse dam break against Martin & Moyce (1952); the full convergence study is experiments/sph/dam_break.py."""

import numpy as np

from fsiwave.sph import FLUID, Solver
from fsiwave.sph.tanks import MARTIN_MOYCE_1952, dam_break, surge_front


def test_dam_break_front_follows_martin_moyce_at_coarse_resolution():
    a, n, g = 0.1, 10, 9.81
    dx = a / n
    parts, prm = dam_break(a, dx, threads=1)
    s = Solver(parts, prm)
    ref = MARTIN_MOYCE_1952[MARTIN_MOYCE_1952[:, 1] <= 3.05]   # the first two lengths of travel
    Z = []
    for T in ref[:, 0]:
        s.advance(T / np.sqrt(2 * g / a))
        Z.append(surge_front(s.particles, dx) / a)
    Z = np.array(Z)
    # 5 % of the measured position plus the front's resolution: the leading particle layer is one or two
    # spacings thick, i.e. 2 dx/a = 0.2 in Z at a/dx = 10
    assert np.all(np.abs(Z - ref[:, 1]) < 0.05 * ref[:, 1] + 2 * dx / a), (Z, ref[:, 1])
    assert np.all(np.diff(Z) > 0)
    P = s.particles
    f = P.kind == FLUID
    assert P.pos[f, 1].min() > 0.0 and P.pos[f, 0].min() > 0.0, "leak through the floor or the back wall"
    assert P.mass[f].sum() == parts.mass[parts.kind == FLUID].sum()
