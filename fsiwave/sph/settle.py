"""Settling: the fluid of a freshly built tank relaxed into the SPH scheme's own hydrostatic equilibrium.

A tank's fluid starts on a square (cubic) lattice with the exact hydrostatic pressure ρ g d. That is the
continuum's equilibrium, not the discrete scheme's: near the free surface the kernel is truncated over a
support (2h, four spacings at h = 2 dx), and the lattice there is not in balance. Left alone, it creeps
into the scheme's equilibrium over seconds, and the potential energy that releases is energy the tank
was never given (at h = 2 dx, four particles over a 0.1 m depth: the fluid's centre of mass rises 1.5 mm
in 16 s, +1.47 J/m). The creep is limited by the density diffusion (with δ = 0 it does not move at all),
so settling runs the still tank with walls at rest, a ten times stronger diffusion
(:data:`SETTLE_DELTA`) and every fluid velocity damped (:data:`SETTLE_RATE`), until the mean fluid
height changes by less than :data:`SETTLE_TOLERANCE` spacings over two check intervals in a row. The result is a
still state that stays still under the run's own parameters.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .damping import SettlingDamping
from .params import SPHParams
from .solver import Solver
from .state import FLUID, Particles

SETTLE_DELTA = 1.0
"""Density-diffusion coefficient δ while settling (the run's default is 0.1)."""
SETTLE_RATE = 2.0
"""Relaxation rate of every fluid velocity while settling (1/s)."""
SETTLE_TOLERANCE = 1e-4
"""Settled when the mean fluid height moved by less than this many spacings over each of two check intervals
in a row."""


@dataclass(frozen=True)
class SettleReport:
    """What settling did: simulated ``time`` (s), ``steps``, the change of the mean fluid height
    ``level_change`` (m), and whether it ``converged`` within the allowed time."""

    time: float
    steps: int
    level_change: float
    converged: bool


def settle_fluid(particles: Particles, params: SPHParams, interval: float, max_time: float) -> tuple:
    """Relax the fluid of ``particles`` (walls kept where they are, at rest) under ``params``; return the
    settled :class:`Particles` (fluid velocities zero) and a :class:`SettleReport`.

    ``interval`` (s): how often the mean fluid height is checked; ``max_time`` (s): the longest settling,
    after which the state is returned as it is (``converged`` False). Raises ValueError for non-positive
    times.
    """
    if not (math.isfinite(interval) and interval > 0):
        raise ValueError(f"interval: must be a positive time in s, got {interval}")
    if not (math.isfinite(max_time) and max_time >= interval):
        raise ValueError(f"max_time: must be at least the interval ({interval} s), got {max_time}")
    fluid = particles.kind == FLUID
    still = dataclasses.replace(particles, vel=np.zeros_like(particles.vel))
    damping = SettlingDamping(sigma=SETTLE_RATE, until=max_time, dim=params.dim)
    solver = Solver(still, dataclasses.replace(params, delta=SETTLE_DELTA), driven=[damping])
    start = previous = float(np.mean(particles.pos[fluid, 1]))
    t, steps, change, quiet = 0.0, 0, math.inf, 0
    # The creep can start slowly: settled only after two quiet intervals in a row.
    while t < max_time - 1e-12 and quiet < 2:
        t = min(t + interval, max_time)
        steps += solver.advance(t)
        level = float(np.mean(solver.particles.pos[fluid, 1]))
        change, previous = level - previous, level
        quiet = quiet + 1 if abs(change) < SETTLE_TOLERANCE * params.dx else 0
    settled = solver.particles
    out = dataclasses.replace(particles, pos=settled.pos, rho=settled.rho, pressure=settled.pressure,
                              vel=np.zeros_like(particles.vel))
    report = SettleReport(time=t, steps=int(steps), level_change=previous - start, converged=quiet >= 2)
    return out, report
