"""Parameters of the SPH solver and the choice of the speed of sound.

The variants (kernel, equation of state, wall slip) are stored as small
integer codes so that the compiled kernels stay cacheable by numba; the
public constructor takes the readable names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY, TAIT_GAMMA, WATER_DENSITY

KERNEL_CODES = {"wendland": 0, "cubic": 1}
"""Kernel name -> code used by the compiled loops (Wendland C2, cubic B-spline)."""
EOS_CODES = {"tait": 0, "linear": 1}
"""Equation-of-state name -> code (Tait/Cole with exponent gamma, or linear p = c0^2 (rho - rho0))."""
SLIP_CODES = {"no-slip": 0, "free-slip": 1}
"""Wall condition name -> code (Adami et al. 2012 no-slip velocity extrapolation, or free slip)."""
SUPPORT_IN_H = 2.0
"""Kernel support radius in smoothing lengths, for both kernels (Wendland C2 and the cubic B-spline)."""


def kernel_support(h_factor: float, dx: float) -> float:
    """Kernel support radius (m) at smoothing length h = ``h_factor`` ``dx`` (dx in m)."""
    return SUPPORT_IN_H * h_factor * dx


def wall_layers(h_factor: float) -> int:
    """Particle layers of spacing dx that a wall needs to cover the kernel support of a fluid particle next
    to it, at h = ``h_factor`` dx (3 at 1.3 dx, 4 at 2 dx)."""
    return int(math.ceil(SUPPORT_IN_H * h_factor - 1e-9))


def sound_speed(depth: float, u_max: float = 0.0, g: float = GRAVITY, mach: float = 0.1) -> float:
    """Numerical speed of sound c0 (m/s) for a weakly-compressible scene.

    c0 = max(10 sqrt(g depth), u_max / mach): ten times the long-wave speed of a column of
    ``depth`` (m), and the largest expected flow speed ``u_max`` (m/s) divided by the Mach
    number ``mach`` (0.1: density variations near 1 %, Monaghan 1994). ``g`` is the gravity
    magnitude (m/s^2).
    """
    if not depth > 0.0:
        raise ValueError(f"depth: must be positive, got {depth}")
    if u_max < 0.0:
        raise ValueError(f"u_max: must be non-negative, got {u_max}")
    if not 0.0 < mach <= 1.0:
        raise ValueError(f"mach: must be in (0, 1], got {mach}")
    if not g > 0.0:
        raise ValueError(f"g: must be positive, got {g}")
    return max(10.0 * math.sqrt(g * depth), u_max / mach)


def _tuple(name, value, dim, kind=float):
    try:
        out = tuple(kind(v) for v in value)
    except TypeError:
        raise ValueError(f"{name}: expected a sequence of {dim} values, got {value!r}") from None
    if len(out) != dim:
        raise ValueError(f"{name}: expected {dim} values for dim={dim}, got {len(out)}")
    return out


@dataclass(frozen=True)
class SPHParams:
    """Numerical and physical parameters of a weakly-compressible SPH run (SI units).

    dim: 2 or 3; dx: particle spacing (m); h_factor: smoothing length h = h_factor dx;
    kernel: "wendland" (C2, support 2h) or "cubic" (B-spline, support 2h); rho0: reference
    density (kg/m^3); c0: numerical speed of sound (m/s, see :func:`sound_speed`); eos:
    "tait" (exponent ``gamma``) or "linear"; alpha: Monaghan artificial viscosity; nu:
    laminar kinematic viscosity (m^2/s, Morris et al. 1997 form); delta: density-diffusion
    coefficient (Antuono et al. 2010 form with the hydrostatic correction); gravity: vector
    (m/s^2); cfl: Courant number on h/(c0 + |v|max); domain_min/domain_max: box (m) the
    particles must stay in; periodic: per-axis flags (x and z only); slip: wall condition;
    body_slip: the condition on BODY particles (None: the same as ``slip``), e.g. a free-slip hull
    in a no-slip pedal tank, whose bed must drive the fluid through its Stokes layer;
    threads: numba thread count (None = numba's default); neighbour_skin: Verlet-list skin as
    a fraction of the kernel support (lists are rebuilt when a particle moved half of it);
    max_mach: the setup check demands c0 >= max(sqrt(g H), |v|max) / max_mach; gradient_correction:
    divide the kernel gradient by its first moment on the initial lattice (see :attr:`lattice_gradient_moment`),
    which removes the lattice part of the pressure-gradient error at small h_factor (off by default);
    shifting: particle-shifting coefficient A (dimensionless; 0 = off, 1 = the delta+-SPH shifting of
    Sun et al. 2017, scaled by the largest fluid speed), see :mod:`fsiwave.sph.shifting`.
    """

    dim: int = 2
    dx: float = 0.01
    h_factor: float = 2.0
    kernel: str = "wendland"
    rho0: float = WATER_DENSITY
    c0: float = 20.0
    eos: str = "tait"
    gamma: float = TAIT_GAMMA
    alpha: float = 0.002
    nu: float = 0.0
    delta: float = 0.1
    gravity: tuple = (0.0, -GRAVITY)
    cfl: float = 0.25
    domain_min: tuple = (0.0, -0.3)
    domain_max: tuple = (2.0, 0.5)
    periodic: tuple = (True, False)
    slip: str = "no-slip"
    body_slip: str | None = None
    threads: int | None = None
    neighbour_skin: float = 0.15
    max_mach: float = 0.1
    gradient_correction: bool = False
    shifting: float = 0.0

    def __post_init__(self):
        if self.dim not in (2, 3):
            raise ValueError(f"dim: must be 2 or 3, got {self.dim!r}")
        dim = self.dim
        for name in ("dx", "h_factor", "rho0", "c0", "cfl"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float, np.floating, np.integer)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: must be a positive finite number, got {value!r}")
        for name in ("alpha", "nu", "delta", "neighbour_skin", "shifting"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float, np.floating, np.integer)) and math.isfinite(value) and value >= 0):
                raise ValueError(f"{name}: must be a non-negative finite number, got {value!r}")
        if self.kernel not in KERNEL_CODES:
            raise ValueError(f"kernel: must be one of {sorted(KERNEL_CODES)}, got {self.kernel!r}")
        if self.eos not in EOS_CODES:
            raise ValueError(f"eos: must be one of {sorted(EOS_CODES)}, got {self.eos!r}")
        if self.slip not in SLIP_CODES:
            raise ValueError(f"slip: must be one of {sorted(SLIP_CODES)}, got {self.slip!r}")
        if self.body_slip is not None and self.body_slip not in SLIP_CODES:
            raise ValueError(f"body_slip: must be one of {sorted(SLIP_CODES)} or None, got {self.body_slip!r}")
        if not (self.gamma >= 1.0 and math.isfinite(self.gamma)):
            raise ValueError(f"gamma: must be >= 1, got {self.gamma!r}")
        if self.cfl > 1.0:
            raise ValueError(f"cfl: must be <= 1 (0.2-0.25 is usual), got {self.cfl}")
        if not 0.0 < self.max_mach <= 1.0:
            raise ValueError(f"max_mach: must be in (0, 1], got {self.max_mach}")
        if not 0.8 <= self.h_factor <= 3.0:
            raise ValueError(f"h_factor: must be within [0.8, 3] (1.3-2 is usual), got {self.h_factor}")
        object.__setattr__(self, "gravity", _tuple("gravity", self.gravity, dim))
        object.__setattr__(self, "domain_min", _tuple("domain_min", self.domain_min, dim))
        object.__setattr__(self, "domain_max", _tuple("domain_max", self.domain_max, dim))
        object.__setattr__(self, "periodic", _tuple("periodic", self.periodic, dim, bool))
        for a in range(dim):
            if not self.domain_max[a] > self.domain_min[a]:
                raise ValueError(f"domain_max: must exceed domain_min on axis {a}, got "
                                 f"{self.domain_min[a]} .. {self.domain_max[a]}")
        if self.periodic[1]:
            raise ValueError("periodic: the vertical axis y cannot be periodic")
        for a in range(dim):
            if self.periodic[a] and (self.domain_max[a] - self.domain_min[a]) < 3.0 * self.cutoff:
                raise ValueError(f"periodic: axis {a} is periodic but the domain is shorter than three "
                                 f"neighbour cells ({3 * self.cutoff:.4g} m)")
        if self.threads is not None and (int(self.threads) != self.threads or self.threads < 1):
            raise ValueError(f"threads: must be a positive integer or None, got {self.threads!r}")

    @property
    def smoothing_length(self) -> float:
        """Smoothing length h = h_factor dx (m)."""
        return self.h_factor * self.dx

    @property
    def support(self) -> float:
        """Kernel support radius 2h (m) for both kernels."""
        return kernel_support(self.h_factor, self.dx)

    @property
    def cutoff(self) -> float:
        """Verlet-list radius: kernel support plus skin (m)."""
        return self.support * (1.0 + self.neighbour_skin)

    @property
    def wall_layers(self) -> int:
        """Number of wall-particle layers that cover the kernel support of a fluid particle next to a wall."""
        return wall_layers(self.h_factor)

    @property
    def lattice_gradient_moment(self) -> float:
        """M = sum_j V_j (x_j - x_i) dW_ij/dx_i over a square (cubic) lattice of spacing dx (dimensionless);
        1 for an exact gradient, 0.974 for Wendland C2 at h = 1.3 dx in 2D."""
        from .kernels import kernel_f, kernel_sigma

        h = self.smoothing_length
        n = int(math.ceil(2.0 * self.h_factor)) + 1
        r = np.arange(-n, n + 1, dtype=float) * self.dx
        grids = np.meshgrid(*([r] * self.dim), indexing="ij")
        pts = np.stack([g.ravel() for g in grids], axis=1)
        dist = np.linalg.norm(pts, axis=1)
        code = KERNEL_CODES[self.kernel]
        sig = kernel_sigma(code, self.dim, h) / (h * h)
        f = np.array([sig * kernel_f(d / h, code) if d > 0 else 0.0 for d in dist])
        # grad_i W(r_i - r_j) with r_i = 0 is f * (0 - x_j)
        return float(np.sum(self.dx**self.dim * pts[:, 0] * f * (-pts[:, 0])))

    @property
    def g_magnitude(self) -> float:
        """Magnitude of the gravity vector (m/s^2)."""
        return float(np.linalg.norm(self.gravity))

    @property
    def codes(self) -> tuple:
        """(kernel code, eos code, wall slip code, body slip code) used by the compiled loops."""
        body = self.slip if self.body_slip is None else self.body_slip
        return KERNEL_CODES[self.kernel], EOS_CODES[self.eos], SLIP_CODES[self.slip], SLIP_CODES[body]

    def to_dict(self) -> dict:
        """Plain dictionary of the fields (for checkpoints and run files)."""
        return {f: (list(v) if isinstance(v, tuple) else v) for f, v in self.__dict__.items()}

    @classmethod
    def from_dict(cls, d: dict) -> "SPHParams":
        """Inverse of :meth:`to_dict`."""
        return cls(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in d.items()})
