"""Particle shifting (compiled with numba, parallel over particles): keeps the fluid particles evenly spread.

The shifting of the delta+-SPH scheme (Sun, Colagrossi, Marrone & Zhang 2017), applied after the drift
of every step:

    dr_i = -A CFL Ma (2h)^2 sum_j [1 + R (W_ij / W(dx))^4] grad_i W_ij V_j,   R = 0.2,   V_j = dx^dim,

with CFL Ma = U_max dt / h (U_max the largest fluid speed, so still water is not shifted at all) and the
coefficient A = ``SPHParams.shifting`` (1 reproduces Sun et al.; 0 switches shifting off). The sum runs
over all neighbours (walls and bodies included, so fluid is also kept off the wall lattice), each
counted with the nominal volume dx^dim: shifting is about the arrangement of the particles, and a wall
particle's volume m/rho from its extrapolated pressure differs from the fluid's by the hydrostatic
compression (1 % at 0.4 m depth), which would otherwise push the fluid towards the bed. Particles
moved from crowded to sparse places cannot cluster, which at h = 2 dx is what otherwise lets near-wall
particles pair up and pass through a slowly moving bed (docs/sph.md). At the free surface the kernel
support is cut, so the concentration gradient there is no sign of disorder: free-surface particles
(Shepard sum sum_j V_j W_ij below ``SURFACE_SUM``) and their neighbours shift only along the surface (the
component along the surface normal, the W-weighted mean of the surface particles' -grad C directions, is
removed); isolated particles (sum below ``SPLASH_SUM``) do not shift. A shift never points towards a
wall: its component along the W-weighted mean direction from the wall neighbours is removed when it is
negative (a gap in a moving bed's lattice is a low-concentration spot that would draw fluid into the
bed). A shift is capped at ``MAX_SHIFT`` dx. Positions move; velocities, densities and masses are left
as they are.
"""

import math

import numba

from .jit import jit
from .kernels import kernel_f, kernel_sigma, kernel_w
from .neighbours import min_image
from .state import FLUID

SURFACE_SUM = 0.85
"""Shepard sum below which a fluid particle counts as a free-surface particle (at h = 2 dx: 0.69 in the
top row of a flat surface, 0.93 one spacing below it, 1 in the bulk)."""
SPLASH_SUM = 0.3
"""Shepard sum below which a particle is treated as isolated spray and not shifted."""
TENSILE_R = 0.2
MAX_SHIFT = 0.1
"""Largest shift in one step, in particle spacings."""


@jit(inline=True)
def _separation(x, i, j, period):
    """r_ij = r_i - r_j (m), minimum image on the periodic axes x and z."""
    return (min_image(x[i, 0] - x[j, 0], period[0]), x[i, 1] - x[j, 1], min_image(x[i, 2] - x[j, 2], period[2]))


@jit(parallel=True)
def surface_pass(x, kind, nb_start, nb_list, period, h, kern, dim, dx, shepard, normal):
    """Shepard sum (dimensionless) and the unit outward normal -grad C/|grad C| of every fluid particle
    (neighbours of all kinds; boundary particles get sum 1 and a zero normal)."""
    n = x.shape[0]
    inv_h = 1.0 / h
    vol = dx ** dim
    sig = vol * kernel_sigma(kern, dim, h)
    sig_f = sig / (h * h)
    w0 = sig * kernel_w(0.0, kern)
    for i in numba.prange(n):
        if kind[i] != FLUID:
            shepard[i] = 1.0
            normal[i, 0] = 0.0
            normal[i, 1] = 0.0
            normal[i, 2] = 0.0
            continue
        c = w0
        g0 = 0.0
        g1 = 0.0
        g2 = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            r0, r1, r2 = _separation(x, i, j, period)
            q = math.sqrt(r0 * r0 + r1 * r1 + r2 * r2) * inv_h
            c += sig * kernel_w(q, kern)
            f = sig_f * kernel_f(q, kern)
            g0 += f * r0
            g1 += f * r1
            g2 += f * r2
        shepard[i] = c
        norm = math.sqrt(g0 * g0 + g1 * g1 + g2 * g2)
        inv = 1.0 / norm if norm > 0.0 else 0.0
        normal[i, 0] = -g0 * inv
        normal[i, 1] = -g1 * inv
        normal[i, 2] = -g2 * inv


@jit(parallel=True)
def shift_pass(x, kind, nb_start, nb_list, period, h, kern, dim, dx, beta, shepard, normal, shift):
    """Shift (m) of every fluid particle (see the module docstring), ``beta`` = A CFL Ma (dimensionless);
    ``shepard`` and ``normal`` from :func:`surface_pass`. Boundary particles get zero."""
    n = x.shape[0]
    inv_h = 1.0 / h
    sig = dx ** dim * kernel_sigma(kern, dim, h)
    sig_f = sig / (h * h)
    inv_wdx = 1.0 / (sig * kernel_w(dx * inv_h, kern))
    w_zero = sig * kernel_w(0.0, kern)
    scale = beta * 4.0 * h * h
    cap = MAX_SHIFT * dx
    for i in numba.prange(n):
        shift[i, 0] = 0.0
        shift[i, 1] = 0.0
        shift[i, 2] = 0.0
        if kind[i] != FLUID or shepard[i] < SPLASH_SUM:
            continue
        near = shepard[i] < SURFACE_SUM
        w_self = w_zero if near else 0.0
        n0 = w_self * normal[i, 0]
        n1 = w_self * normal[i, 1]
        n2 = w_self * normal[i, 2]
        d0 = 0.0
        d1 = 0.0
        d2 = 0.0
        w0 = 0.0
        w1 = 0.0
        w2 = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            r0, r1, r2 = _separation(x, i, j, period)
            q = math.sqrt(r0 * r0 + r1 * r1 + r2 * r2) * inv_h
            w = sig * kernel_w(q, kern)
            ratio = w * inv_wdx
            ratio2 = ratio * ratio
            f = sig_f * kernel_f(q, kern) * (1.0 + TENSILE_R * ratio2 * ratio2)
            d0 += f * r0
            d1 += f * r1
            d2 += f * r2
            if kind[j] != FLUID:
                w0 += w * r0
                w1 += w * r1
                w2 += w * r2
            elif shepard[j] < SURFACE_SUM and w > 0.0:
                near = True
                n0 += w * normal[j, 0]
                n1 += w * normal[j, 1]
                n2 += w * normal[j, 2]
        d0 *= -scale
        d1 *= -scale
        d2 *= -scale
        if near:
            nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
            if nn > 0.0:
                n0 /= nn
                n1 /= nn
                n2 /= nn
                dn = d0 * n0 + d1 * n1 + d2 * n2
                d0 -= dn * n0
                d1 -= dn * n1
                d2 -= dn * n2
        # never towards a wall: a gap in a moving wall's lattice is no place for fluid
        ww = math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
        if ww > 0.0:
            w0 /= ww
            w1 /= ww
            w2 /= ww
            dw = d0 * w0 + d1 * w1 + d2 * w2
            if dw < 0.0:
                d0 -= dw * w0
                d1 -= dw * w1
                d2 -= dw * w2
        size = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        if size > cap:
            d0 *= cap / size
            d1 *= cap / size
            d2 *= cap / size
        shift[i, 0] = d0
        shift[i, 1] = d1
        shift[i, 2] = d2


@jit(parallel=True)
def apply_shift(x, shift, kind):
    """x += shift for fluid particles."""
    n = x.shape[0]
    for i in numba.prange(n):
        if kind[i] == FLUID:
            x[i, 0] += shift[i, 0]
            x[i, 1] += shift[i, 1]
            x[i, 2] += shift[i, 2]
