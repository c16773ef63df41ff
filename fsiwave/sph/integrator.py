"""Particle updates of the kick-drift-kick integrator (compiled with numba, parallel over particles).

Only fluid particles are integrated here; boundary particles get their state from
their driven group (or stay fixed).
"""

import math

import numba

from .eos import eos_internal_energy, hydrostatic_density
from .jit import jit
from .state import FLUID


@jit(parallel=True)
def kick_drift(x, v, a, rho, rho_t, kind, dt, dim, gravity, g_mag, h_ref, eos, rho0, c0, gamma):
    """Half kick v += dt/2 a, drift x += dt v (fluid), and the dynamic density rho_t = rho - rho_H at the
    mid-step height (used by the hydrostatic-consistent density diffusion)."""
    n = x.shape[0]
    half = 0.5 * dt
    for i in numba.prange(n):
        if kind[i] != FLUID:
            continue
        height = 0.0
        for d in range(dim):
            vd = v[i, d] + half * a[i, d]
            v[i, d] = vd
            x[i, d] += dt * vd
            if g_mag > 0.0:
                height -= (x[i, d] - half * vd) * gravity[d] / g_mag
        if g_mag > 0.0:
            rho_h = hydrostatic_density(rho0 * g_mag * (h_ref - height), eos, rho0, c0, gamma)
        else:
            rho_h = rho0
        rho_t[i] = rho[i] - rho_h


@jit(parallel=True)
def kick(v, a, kind, dt, dim):
    """Half kick v += dt/2 a of fluid particles; returns (max |v|^2, max |a|^2, index of a non-finite
    acceleration or -1) over the fluid."""
    n = v.shape[0]
    half = 0.5 * dt
    vmax = 0.0
    amax = 0.0
    bad = -1
    for i in numba.prange(n):
        if kind[i] != FLUID:
            continue
        v2 = 0.0
        a2 = 0.0
        for d in range(dim):
            vd = v[i, d] + half * a[i, d]
            v[i, d] = vd
            v2 += vd * vd
            a2 += a[i, d] * a[i, d]
        if not math.isfinite(a2) or not math.isfinite(v2):
            bad = max(bad, i)
        else:
            vmax = max(vmax, v2)
            amax = max(amax, a2)
    return vmax, amax, bad


@jit(parallel=True)
def fluid_energies(x, v, rho, m, kind, dim, gravity, eos, rho0, c0, gamma):
    """Kinetic, potential (m g height, zero at y = 0) and elastic energies (J, per metre in 2D) of the fluid."""
    n = x.shape[0]
    ek = 0.0
    ep = 0.0
    ei = 0.0
    for i in numba.prange(n):
        if kind[i] != FLUID:
            continue
        v2 = 0.0
        gx = 0.0
        for d in range(dim):
            v2 += v[i, d] * v[i, d]
            gx += gravity[d] * x[i, d]
        ek += 0.5 * m[i] * v2
        ep -= m[i] * gx
        ei += m[i] * eos_internal_energy(rho[i], eos, rho0, c0, gamma)
    return ek, ep, ei
