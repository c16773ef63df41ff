"""Damping (sponge) zone: a per-step relaxation of the fluid velocity at the far end of an open tank.

Inside the zone x_start < x < x_start + length (m) every fluid particle's velocity decays as

    v <- v exp(-sigma(x) dt),   sigma(x) = sigma_max s^2,  s = (x - x_start) / length  (clipped to [0, 1]),

once per time step, so that an incoming wave is absorbed progressively: the relaxation rate rises
from zero at the zone's start with a zero slope (no impedance jump that would reflect the wave) to
``sigma_max`` (1/s) at its end. The velocity relaxation of a sponge layer is the form used by, e.g.,
Altomare et al. (2017, Coastal Eng. 127, 37-54) for SPH wave flumes; the quadratic profile follows
Israeli & Orszag (1981, J. Comput. Phys. 41, 115-135), who showed that a slowly rising absorption
coefficient reflects less than a sudden one at the same total damping.

:class:`DampingZone` is a :class:`~fsiwave.sph.state.DrivenGroup` that drives no particles: the
solver calls its ``fluid_hook(t, dt, x, v, kind)`` after the final half kick of every step (see the
call order in :mod:`fsiwave.sph.solver`).

:class:`SettlingDamping` is the same hook over the whole fluid and only at the start of a run: every
fluid velocity decays at a uniform rate until a given time, a dynamic relaxation of a freshly built
particle state (the fluid carved around a held body settles into the gaps the carve left without the
pressure pulses an undamped start sends round).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba
import numpy as np

from .jit import jit
from .state import FLUID, DrivenGroup

__all__ = ["relax_velocity", "damping_rate", "DampingZone", "SettlingDamping"]


@jit(parallel=True)
def relax_velocity(x, v, kind, dt, x_start, length, sigma_max, axis):
    """Multiply the velocity (m/s) of every fluid particle inside the zone by exp(-sigma(x) dt), in place.

    ``x``, ``v``: (N, 3) positions (m) and velocities; ``kind``: (N,) kind codes (only FLUID particles are
    relaxed); ``dt`` (s); the zone spans ``x_start`` .. ``x_start + length`` (m) along coordinate ``axis``
    (0 = x) with sigma = sigma_max s^2 (1/s) and s the clipped fractional position in the zone.
    """
    n = x.shape[0]
    for i in numba.prange(n):
        if kind[i] != FLUID:
            continue
        s = (x[i, axis] - x_start) / length
        if s <= 0.0:
            continue
        if s > 1.0:
            s = 1.0
        f = math.exp(-sigma_max * s * s * dt)
        v[i, 0] *= f
        v[i, 1] *= f
        v[i, 2] *= f


def damping_rate(x, x_start: float, length: float, sigma_max: float) -> np.ndarray:
    """Relaxation rate sigma(x) (1/s) of the zone at positions ``x`` (m): sigma_max s^2, s clipped to [0, 1]."""
    s = np.clip((np.asarray(x, dtype=float) - x_start) / length, 0.0, 1.0)
    return sigma_max * s * s


@dataclass
class _FluidHookGroup(DrivenGroup):
    """A driven group without particles (``indices`` empty) that acts only through its ``fluid_hook``,
    which the solver calls once per step; ``dim`` is the scene's number of space dimensions (2 or 3)."""

    indices: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    reference_pos: np.ndarray = None
    dim: int = 2

    def __post_init__(self):
        if self.dim not in (2, 3):
            raise ValueError(f"dim: must be 2 or 3, got {self.dim!r}")
        self.indices = np.zeros(0, dtype=np.int64)
        self.reference_pos = np.zeros((0, self.dim))

    def kinematics(self, t: float):
        """No particles to move: three empty (0, dim) arrays."""
        empty = np.zeros((0, self.dim))
        return empty, empty.copy(), empty.copy()


@dataclass
class DampingZone(_FluidHookGroup):
    """A damping zone over ``x_start`` .. ``x_start + length`` (m) with end rate ``sigma_max`` (1/s).

    A driven group without particles: the solver calls :meth:`fluid_hook` once per step. ``dim`` is the
    number of space dimensions of the scene (2 or 3). Raises ValueError on a non-positive length, a
    negative rate or a bad dimension.
    """

    x_start: float = 0.0
    length: float = 1.0
    sigma_max: float = 1.0

    def __post_init__(self):
        super().__post_init__()
        if not (math.isfinite(self.length) and self.length > 0):
            raise ValueError(f"length: the damping zone must be longer than 0 m, got {self.length}")
        if not (math.isfinite(self.sigma_max) and self.sigma_max >= 0):
            raise ValueError(f"sigma_max: must be a finite rate >= 0 1/s, got {self.sigma_max}")
        if not math.isfinite(self.x_start):
            raise ValueError(f"x_start: must be finite, got {self.x_start}")

    def rate(self, x) -> np.ndarray:
        """Relaxation rate sigma(x) (1/s) at positions ``x`` (m)."""
        return damping_rate(x, self.x_start, self.length, self.sigma_max)

    def fluid_hook(self, t: float, dt: float, x: np.ndarray, v: np.ndarray, kind: np.ndarray) -> None:
        """Relax the fluid velocities ``v`` (N, 3) in place over the step ``dt`` (s) ending at ``t`` (s)."""
        if self.sigma_max > 0:
            relax_velocity(x, v, kind, float(dt), float(self.x_start), float(self.length), float(self.sigma_max), 0)


@dataclass
class SettlingDamping(_FluidHookGroup):
    """Every fluid velocity multiplied by exp(-``sigma`` dt) in each step that ends at or before ``until`` (s).

    ``sigma``: relaxation rate (1/s); ``dim``: 2 or 3. A driven group without particles, like
    :class:`DampingZone`. Raises ValueError on a negative or non-finite rate or time.
    """

    sigma: float = 0.0
    until: float = 0.0

    def __post_init__(self):
        super().__post_init__()
        if not (math.isfinite(self.sigma) and self.sigma >= 0):
            raise ValueError(f"sigma: must be a finite rate >= 0 1/s, got {self.sigma}")
        if not (math.isfinite(self.until) and self.until >= 0):
            raise ValueError(f"until: must be a finite time >= 0 s, got {self.until}")

    def fluid_hook(self, t: float, dt: float, x: np.ndarray, v: np.ndarray, kind: np.ndarray) -> None:
        """Relax the fluid velocities ``v`` (N, 3) in place over the step ``dt`` (s) ending at ``t`` (s)."""
        if self.sigma > 0 and t <= self.until + 1e-12:
            v[kind == FLUID] *= math.exp(-self.sigma * dt)
