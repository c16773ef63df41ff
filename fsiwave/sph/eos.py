"""Equations of state of the weakly-compressible fluid (scalar laws compiled with numba).

* Tait / Cole (Monaghan 1994; Batchelor 1967): p = B [(rho/rho0)^gamma - 1], B = rho0 c0^2 / gamma.
* Linear: p = c0^2 (rho - rho0).

Pressures in Pa, densities in kg/m^3, c0 in m/s.
"""

import math

from fsiwave.constants import TAIT_GAMMA

from .jit import jit


TAIT = 0
LINEAR = 1


@jit(inline=True)
def eos_pressure(rho, eos, rho0, c0, gamma):
    """Pressure (Pa) of density ``rho`` (kg/m^3) for EOS code ``eos``."""
    if eos == TAIT:
        r = rho / rho0
        if gamma == 7.0:
            # the usual exponent by multiplication: pow() dominates this loop otherwise
            r2 = r * r
            rg = r2 * r2 * r2 * r
        else:
            rg = r ** gamma
        return rho0 * c0 * c0 / gamma * (rg - 1.0)
    return c0 * c0 * (rho - rho0)


@jit(inline=True)
def hydrostatic_density(p, eos, rho0, c0, gamma):
    """Density (kg/m^3) at pressure p (Pa) like :func:`eos_density`, by a five-term binomial series when
    |p gamma/(rho0 c0^2)| < 0.05 (relative error < 1e-9), which avoids pow() in per-particle loops."""
    if eos == TAIT:
        x = p * gamma / (rho0 * c0 * c0)
        if abs(x) < 0.05:
            e = 1.0 / gamma
            t = 1.0
            s = 1.0
            for k in range(5):
                t *= (e - k) / (k + 1.0) * x
                s += t
            return rho0 * s
        return eos_density(p, eos, rho0, c0, gamma)
    return eos_density(p, eos, rho0, c0, gamma)


@jit(inline=True)
def eos_density(p, eos, rho0, c0, gamma):
    """Density (kg/m^3) at pressure ``p`` (Pa): the inverse of :func:`eos_pressure` (clamped at 1e-3 rho0)."""
    if eos == TAIT:
        base = 1.0 + p * gamma / (rho0 * c0 * c0)
        if base < 1e-3:
            base = 1e-3
        return rho0 * base ** (1.0 / gamma)
    rho = rho0 + p / (c0 * c0)
    if rho < 1e-3 * rho0:
        rho = 1e-3 * rho0
    return rho


@jit(inline=True)
def eos_internal_energy(rho, eos, rho0, c0, gamma):
    """Specific elastic energy e(rho) = integral of p/rho^2 drho from rho0 (J/kg), so that d(m e) = -p dV."""
    if eos == TAIT:
        b = rho0 * c0 * c0 / gamma
        if gamma == 1.0:
            return b / rho0 * math.log(rho / rho0) + b * (1.0 / rho - 1.0 / rho0)
        return b / (rho0 * (gamma - 1.0)) * ((rho / rho0) ** (gamma - 1.0) - 1.0) + b * (1.0 / rho - 1.0 / rho0)
    return c0 * c0 * (math.log(rho / rho0) + rho0 / rho - 1.0)


def density_from_pressure(p, eos: str, rho0: float, c0: float, gamma: float = TAIT_GAMMA):
    """Vectorised inverse EOS for setup code: density (kg/m^3) at pressure p (Pa) for eos "tait" or "linear"."""
    import numpy as np

    p = np.asarray(p, dtype=float)
    if eos == "tait":
        return rho0 * np.maximum(1.0 + p * gamma / (rho0 * c0 * c0), 1e-3) ** (1.0 / gamma)
    if eos == "linear":
        return np.maximum(rho0 + p / (c0 * c0), 1e-3 * rho0)
    raise ValueError(f"eos: must be 'tait' or 'linear', got {eos!r}")


def pressure_from_density(rho, eos: str, rho0: float, c0: float, gamma: float = TAIT_GAMMA):
    """Vectorised EOS for setup and analysis code: pressure (Pa) of density rho (kg/m^3)."""
    import numpy as np

    rho = np.asarray(rho, dtype=float)
    if eos == "tait":
        return rho0 * c0 * c0 / gamma * ((rho / rho0) ** gamma - 1.0)
    if eos == "linear":
        return c0 * c0 * (rho - rho0)
    raise ValueError(f"eos: must be 'tait' or 'linear', got {eos!r}")
