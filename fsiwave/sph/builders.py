"""Lattice builders for fluid and wall particle blocks."""

from __future__ import annotations

import numpy as np

from fsiwave.constants import TAIT_GAMMA

from .eos import density_from_pressure
from .state import FLUID, KIND_NAMES, WALL, Particles


def _lattice(lo, hi, dx, what):
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    if lo.shape != hi.shape or lo.ndim != 1 or lo.size not in (2, 3):
        raise ValueError(f"lo, hi: expected two sequences of 2 or 3 coordinates, got {lo.tolist()} and {hi.tolist()}")
    if not dx > 0:
        raise ValueError(f"dx: must be positive, got {dx}")
    counts = []
    for a in range(lo.size):
        extent = hi[a] - lo[a]
        n = int(round(extent / dx))
        if extent <= 0 or n < 1:
            raise ValueError(f"hi: the {what} box must be at least one spacing dx={dx} wide on axis {a} "
                             f"(got {lo[a]} .. {hi[a]})")
        if abs(n * dx - extent) > 1e-6 * max(dx, extent):
            raise ValueError(f"hi: the {what} box extent {extent:.6g} m on axis {a} is not a whole number of "
                             f"spacings dx={dx}")
        counts.append(n)
    axes = [lo[a] + (np.arange(counts[a]) + 0.5) * dx for a in range(lo.size)]
    grids = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grids], axis=1)


def fluid_block(lo, hi, dx: float, rho0: float, g: float, surface_y: float, c0: float, eos: str = "tait",
                gamma: float = TAIT_GAMMA) -> Particles:
    """Lattice of fluid particles filling the box lo..hi (m) with spacing dx (m), centred in their cells.

    Density and pressure are hydrostatic below the still level ``surface_y`` (m):
    p = rho0 g (surface_y - y) (zero above), rho = EOS^-1(p) for ``eos`` ("tait" with ``gamma`` or
    "linear") with reference density rho0 (kg/m^3) and sound speed c0 (m/s); g is the gravity
    magnitude (m/s^2, along -y). Mass = rho dx^dim (kg, per metre in 2D), so every particle
    occupies exactly dx^dim. Raises ValueError if dx exceeds the block height (the depth).
    """
    lo_arr = np.asarray(lo, dtype=float)
    hi_arr = np.asarray(hi, dtype=float)
    if lo_arr.size >= 2 and hi_arr.size == lo_arr.size and dx > (hi_arr[1] - lo_arr[1]):
        raise ValueError(f"dx: the spacing {dx} m is larger than the depth of the fluid block "
                         f"({hi_arr[1] - lo_arr[1]} m)")
    pos = _lattice(lo, hi, dx, "fluid")
    n, dim = pos.shape
    p = rho0 * g * np.maximum(surface_y - pos[:, 1], 0.0)
    rho = density_from_pressure(p, eos, rho0, c0, gamma)
    return Particles(pos=pos, vel=np.zeros((n, dim)), rho=rho, pressure=p, mass=rho * dx**dim,
                     kind=np.full(n, FLUID, dtype=np.int32))


def wall_block(lo, hi, dx: float, rho0: float, kind: int = WALL) -> Particles:
    """Lattice of boundary particles (kind WALL, MOVING or BODY) filling the box lo..hi (m) with spacing dx (m).

    Give the box a thickness of ``SPHParams.wall_layers`` spacings (the kernel support) so that a fluid
    particle next to the wall sees a full kernel. Density rho0 (kg/m^3), zero pressure, mass rho0 dx^dim.
    """
    if kind not in KIND_NAMES or kind == FLUID:
        raise ValueError(f"kind: must be WALL, MOVING or BODY, got {kind!r}")
    pos = _lattice(lo, hi, dx, "wall")
    n, dim = pos.shape
    return Particles(pos=pos, vel=np.zeros((n, dim)), rho=np.full(n, float(rho0)), pressure=np.zeros(n),
                     mass=np.full(n, rho0 * dx**dim), kind=np.full(n, kind, dtype=np.int32))
