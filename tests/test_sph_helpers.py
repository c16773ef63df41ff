"""Shared scene builders for the SPH tests (small, fast)."""

import numpy as np

from fsiwave.sph import MOVING, WALL, Particles, SPHParams, fluid_block, wall_block


class Piston:
    """Prescribed-motion wall moving along x at constant speed ``u`` from t = 0 (a DrivenGroup)."""

    def __init__(self, indices, reference_pos, u):
        self.indices = np.asarray(indices)
        self.reference_pos = np.asarray(reference_pos, dtype=float).copy()
        self.u = u
        self.forces = []

    def kinematics(self, t):
        pos = self.reference_pos.copy()
        pos[:, 0] += self.u * t
        vel = np.zeros_like(pos)
        vel[:, 0] = self.u
        return pos, vel, np.zeros_like(pos)

    def receive_forces(self, t, forces):
        self.forces.append((t, forces.sum(axis=0)))


def channel(length, height, dx, c0, u0=0.0, gravity=0.0, piston_layers=0, periodic=True, slip="free-slip",
            **kw):
    """Fluid of ``height`` between a bottom and a top wall (no gravity unless given), periodic in x, or
    closed by a piston on the left and a fixed wall on the right. Returns (particles, params, piston indices)."""
    prm0 = SPHParams(dim=2, dx=dx, c0=c0, domain_min=(0, 0), domain_max=(1, 1), periodic=(False, False), **kw)
    nl = prm0.wall_layers
    t = nl * dx
    blocks = []
    fl = fluid_block((0.0, 0.0), (length, height), dx, 1000.0, gravity, height, c0, prm0.eos, prm0.gamma)
    fl.vel[:, 0] = u0
    blocks.append(fl)
    xlo, xhi = (0.0, length) if periodic else (-t, length + t)
    # bottom and top walls start at x = 0; in a closed channel the piston block covers the corners x < 0
    blocks.append(wall_block((0.0, -t), (xhi, 0.0), dx, 1000.0, WALL))
    blocks.append(wall_block((0.0, height), (xhi, height + t), dx, 1000.0, WALL))
    piston = None
    if not periodic:
        # the piston face covers the corners too, so that it receives the whole fluid force
        pw = wall_block((-t, -t), (0.0, height + t), dx, 1000.0, MOVING)
        blocks.append(wall_block((length, 0.0), (length + t, height), dx, 1000.0, WALL))
        blocks.append(pw)
    parts = Particles.concatenate(blocks)
    if not periodic:
        piston = np.flatnonzero(parts.kind == MOVING)
    if periodic:
        dom_lo, dom_hi = (0.0, -t - dx), (length, height + t + dx)
    else:
        dom_lo, dom_hi = (xlo - dx, -t - dx), (xhi + dx, height + t + dx)
    params = SPHParams(dim=2, dx=dx, c0=c0, domain_min=dom_lo, domain_max=dom_hi, periodic=(periodic, False),
                       gravity=(0.0, -gravity), slip=slip, **kw)
    return parts, params, piston
