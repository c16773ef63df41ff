"""Relaxation zone: a per-step relaxation of the fluid velocity toward a known target wave field.

Inside the zone every fluid particle's velocity is pulled toward a prescribed progressive-wave field

    v_target(x, y, t) = r(t) Re( V(y) e^{i(k x - ω t)} ),    V(y) = (U(y), W(y)) complex profiles,

as  v <- v_target + (v - v_target) exp(-sigma(x) dt)  once per time step, with the rate rising smoothly
from zero at the zone's edges,  sigma = sigma_max s^2,  s = 1 - |d| / half_width  (d: the periodic distance
from the zone centre, clipped to s in [0, 1]). A wave that equals the target passes the zone unchanged;
anything else (a body's radiated and scattered waves) decays across it. This is the relaxation-zone idea
of Jacobsen, Fuhrman & Fredsøe (2012, Int. J. Numer. Meth. Fluids 70, 1073-1088) applied to the velocity
only; the quadratic rate profile is the one of :mod:`fsiwave.sph.damping`.

The profiles are tabulated on an increasing grid of mean depths y (m) and interpolated linearly; a
particle above the top of the grid (a crest) takes the top value, one below the bottom the bottom value.
``r(t)`` is a start-up factor supplied as a callable (e.g. the wavemaker's ramp). The zone knows nothing
about wave theory: the scene builder evaluates the theory and hands the tables over.

:class:`RelaxationZone` is a :class:`~fsiwave.sph.state.DrivenGroup` without particles: the solver calls
its ``fluid_hook(t, dt, x, v, kind)`` after the final half kick of every step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numba
import numpy as np

from .jit import jit
from .state import FLUID, DrivenGroup

__all__ = ["relax_toward_wave", "relaxation_rate", "RelaxationZone"]


@jit(parallel=True)
def relax_toward_wave(x, v, kind, dt, centre, half_width, period_length, sigma_max, y_grid, u_re, u_im, w_re,
                      w_im, k, phase, ramp):
    """Relax fluid velocities (m/s) toward ramp·Re(V(y) e^{i(kx - phase)}) inside the zone, in place.

    ``x``, ``v``: (N, 3) positions (m) and velocities; ``kind``: (N,) kind codes (only FLUID particles
    change); ``dt`` (s); zone centred at ``centre`` (m) with ``half_width`` (m) along x, distances taken
    modulo ``period_length`` (m; 0 = not periodic); ``sigma_max`` (1/s); ``y_grid`` (n,) increasing
    mean depths (m) with the real and imaginary parts of the horizontal (``u_*``) and vertical (``w_*``)
    complex velocity amplitudes (m/s); ``k`` (rad/m); ``phase`` = ω t (rad); ``ramp`` (-).
    """
    n = x.shape[0]
    n_y = y_grid.shape[0]
    for i in numba.prange(n):
        if kind[i] != FLUID:
            continue
        d = x[i, 0] - centre
        if period_length > 0.0:
            d = d - period_length * math.floor(d / period_length + 0.5)
        s = 1.0 - abs(d) / half_width
        if s <= 0.0:
            continue
        if s > 1.0:
            s = 1.0
        f = math.exp(-sigma_max * s * s * dt)
        y = x[i, 1]
        if y <= y_grid[0]:
            j, t = 0, 0.0
        elif y >= y_grid[n_y - 1]:
            j, t = n_y - 2, 1.0
        else:
            lo, hi = 0, n_y - 1
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if y_grid[mid] <= y:
                    lo = mid
                else:
                    hi = mid
            j = lo
            t = (y - y_grid[j]) / (y_grid[j + 1] - y_grid[j])
        ur = u_re[j] + t * (u_re[j + 1] - u_re[j])
        ui = u_im[j] + t * (u_im[j + 1] - u_im[j])
        wr = w_re[j] + t * (w_re[j + 1] - w_re[j])
        wi = w_im[j] + t * (w_im[j + 1] - w_im[j])
        arg = k * x[i, 0] - phase
        c = math.cos(arg)
        sn = math.sin(arg)
        ut = ramp * (ur * c - ui * sn)
        wt = ramp * (wr * c - wi * sn)
        v[i, 0] = ut + (v[i, 0] - ut) * f
        v[i, 1] = wt + (v[i, 1] - wt) * f
        v[i, 2] = v[i, 2] * f


def relaxation_rate(x, centre: float, half_width: float, sigma_max: float, period_length: float = 0.0) -> np.ndarray:
    """Relaxation rate sigma(x) (1/s) of the zone at positions ``x`` (m): sigma_max s^2 with
    s = 1 - |d|/half_width clipped to [0, 1], d the (periodic, if ``period_length`` > 0) distance to ``centre``."""
    d = np.asarray(x, dtype=float) - centre
    if period_length > 0:
        d = d - period_length * np.floor(d / period_length + 0.5)
    s = np.clip(1.0 - np.abs(d) / half_width, 0.0, 1.0)
    return sigma_max * s * s


def _no_ramp(t: float) -> float:
    return 1.0


@dataclass
class RelaxationZone(DrivenGroup):
    """A relaxation zone centred at ``centre`` (m) over ±``half_width`` (m) along x, rate ``sigma_max``
    (1/s) at its centre, pulling the fluid toward the wave with complex velocity profiles ``u_profile``,
    ``w_profile`` (m/s, tabulated at the increasing mean depths ``y_grid``, m), wavenumber ``k`` (rad/m)
    and frequency ``omega`` (rad/s), times ``ramp(t)`` (-). ``period_length`` (m) wraps distances in a
    periodic tank (0: open). ``dim`` 2 or 3. Raises ValueError naming a bad argument.
    """

    indices: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    reference_pos: np.ndarray = None
    centre: float = 0.0
    half_width: float = 1.0
    sigma_max: float = 1.0
    y_grid: np.ndarray = None
    u_profile: np.ndarray = None
    w_profile: np.ndarray = None
    k: float = 1.0
    omega: float = 1.0
    ramp: Callable[[float], float] = _no_ramp
    period_length: float = 0.0
    dim: int = 2

    def __post_init__(self):
        if self.dim not in (2, 3):
            raise ValueError(f"dim: must be 2 or 3, got {self.dim!r}")
        for name in ("half_width", "k", "omega"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: must be a finite positive number, got {value}")
        if not (math.isfinite(self.sigma_max) and self.sigma_max >= 0):
            raise ValueError(f"sigma_max: must be a finite rate >= 0 1/s, got {self.sigma_max}")
        if not (math.isfinite(self.period_length) and self.period_length >= 0):
            raise ValueError(f"period_length: must be >= 0 m, got {self.period_length}")
        if self.period_length > 0 and 2 * self.half_width > self.period_length:
            raise ValueError(f"half_width: the zone ({2 * self.half_width:g} m) is longer than the periodic "
                             f"tank ({self.period_length:g} m)")
        y = np.asarray(self.y_grid, dtype=float)
        if y.ndim != 1 or y.size < 2 or not np.all(np.diff(y) > 0) or not np.all(np.isfinite(y)):
            raise ValueError("y_grid: must be at least two increasing finite depths (m)")
        u = np.asarray(self.u_profile, dtype=complex)
        w = np.asarray(self.w_profile, dtype=complex)
        for name, arr in (("u_profile", u), ("w_profile", w)):
            if arr.shape != y.shape or not np.all(np.isfinite(arr)):
                raise ValueError(f"{name}: must be finite with the shape of y_grid {y.shape}, got {arr.shape}")
        self.y_grid, self.u_profile, self.w_profile = y, u, w
        self._tables = (np.ascontiguousarray(u.real), np.ascontiguousarray(u.imag),
                        np.ascontiguousarray(w.real), np.ascontiguousarray(w.imag))
        self.indices = np.zeros(0, dtype=np.int64)
        self.reference_pos = np.zeros((0, self.dim))

    def kinematics(self, t: float):
        """No particles to move: three empty (0, dim) arrays."""
        empty = np.zeros((0, self.dim))
        return empty, empty.copy(), empty.copy()

    def rate(self, x) -> np.ndarray:
        """Relaxation rate sigma(x) (1/s) at positions ``x`` (m)."""
        return relaxation_rate(x, self.centre, self.half_width, self.sigma_max, self.period_length)

    def target_velocity(self, x, y, t: float) -> np.ndarray:
        """Target velocity (m/s), shape (n, 2), at positions ``x``, ``y`` (m) and time ``t`` (s)."""
        x = np.asarray(x, dtype=float)
        yy = np.clip(np.asarray(y, dtype=float), self.y_grid[0], self.y_grid[-1])
        u = np.interp(yy, self.y_grid, self.u_profile.real) + 1j * np.interp(yy, self.y_grid, self.u_profile.imag)
        w = np.interp(yy, self.y_grid, self.w_profile.real) + 1j * np.interp(yy, self.y_grid, self.w_profile.imag)
        e = np.exp(1j * (self.k * x - self.omega * t)) * float(self.ramp(t))
        return np.stack([(u * e).real, (w * e).real], axis=-1)

    def fluid_hook(self, t: float, dt: float, x: np.ndarray, v: np.ndarray, kind: np.ndarray) -> None:
        """Relax the fluid velocities ``v`` (N, 3) in place over the step ``dt`` (s) ending at ``t`` (s)."""
        if self.sigma_max > 0:
            ur, ui, wr, wi = self._tables
            relax_toward_wave(x, v, kind, float(dt), float(self.centre), float(self.half_width),
                              float(self.period_length), float(self.sigma_max), self.y_grid, ur, ui, wr, wi,
                              float(self.k), float(self.omega * t), float(self.ramp(t)))
