"""Periodic boundaries: a uniform stream over a free-slip bed in a periodic channel stays uniform."""

import numpy as np

from fsiwave.sph import FLUID, Solver
from test_sph_helpers import channel

DX, H, L, C0 = 0.02, 0.2, 0.4, 15.0


def _run(u0, t_end):
    parts, prm, _ = channel(L, H, DX, C0, u0=u0, gravity=9.81, periodic=True, slip="free-slip", alpha=0.02,
                            threads=1)
    s = Solver(parts, prm)
    s.advance(t_end)
    return parts, s


def _layer_means(pos, u, nb=4):
    yb = np.floor(pos[:, 1] / (H / nb)).clip(0, nb - 1).astype(int)
    return np.array([u[yb == b].mean() for b in range(nb)])


def test_uniform_flow_in_periodic_channel_stays_uniform_and_conserves_momentum():
    u0 = 0.5
    t_end = 2.0 * L / u0  # the stream passes the whole period twice
    parts, s = _run(u0, t_end)
    fl = parts.kind == FLUID
    p0 = (parts.mass[fl] * parts.vel[fl, 0]).sum()
    P = s.particles
    f = P.kind == FLUID
    assert np.all((P.pos[f, 0] >= 0) & (P.pos[f, 0] < L)), "periodic wrap failed"
    assert f.sum() == fl.sum()
    u = P.vel[f]
    p1 = (P.mass[f] * u[:, 0]).sum()
    assert abs(p1 / p0 - 1) < 1e-3  # free-slip walls exert no mean tangential force
    xb = np.floor(P.pos[f, 0] / (L / 4)).astype(int)
    for b in range(4):
        assert abs(u[xb == b, 0].mean() / u0 - 1) < 0.01
    # no shear layer grows: layer means stay within 3 % of u0 (the bed's particle lattice, which the
    # stream slides over, drives a small oscillating exchange between layers: 1.3 % of u0 at this dx)
    dev = _layer_means(P.pos[f], u[:, 0]) - u0
    assert np.all(np.abs(dev) < 0.03 * u0), dev / u0
    # still hydrostatic across the seam: the pressure at x = 0 and x = L/2 agree
    _, pr = s.probe(np.array([[0.0, 0.5 * H], [0.5 * L, 0.5 * H], [L - 1e-9, 0.5 * H]]))
    assert abs(pr[0] / pr[1] - 1) < 0.02 and abs(pr[2] / pr[1] - 1) < 0.02
