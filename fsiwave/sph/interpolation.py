"""Kernel interpolation at arbitrary points: probes and free-surface gauges (numba).

Both use the cell structure of the last neighbour build; particles have moved less than
half the Verlet skin since, so the 3^dim cell stencil still contains every particle within
the kernel support.
"""

import math

import numba
import numpy as np

from .jit import jit
from .kernels import kernel_sigma, kernel_w
from .neighbours import min_image, wrap_cell
from .params import SUPPORT_IN_H
from .state import FLUID


@jit(inline=True)
def _cell_of(pt, lo, length, ncell, period, dim):
    c = np.zeros(3, dtype=np.int64)
    for a in range(dim):
        xa = pt[a]
        if period[a] > 0.0:
            xa = lo[a] + ((xa - lo[a]) % period[a])
        k = int(math.floor((xa - lo[a]) * ncell[a] / length[a]))
        if k < 0:
            k = 0
        elif k >= ncell[a]:
            k = ncell[a] - 1
        c[a] = k
    return c


@jit()
def _column_candidates(px, pz, x, kind, cell_start, lo, length, ncell, period, dim, support, out):
    """Indices of fluid particles whose horizontal distance to the vertical line (px, pz) is below support."""
    pt = np.array([px, 0.0, pz])
    c = _cell_of(pt, lo, length, ncell, period, dim)
    nx, ny, nz = ncell[0], ncell[1], ncell[2]
    zr = 1 if dim == 3 else 0
    cnt = 0
    s2 = support * support
    for ddx in range(-1, 2):
        jx = wrap_cell(c[0] + ddx, nx, period[0] > 0.0)
        if jx < 0:
            continue
        for ddz in range(-zr, zr + 1):
            jz = wrap_cell(c[2] + ddz, nz, period[2] > 0.0)
            if jz < 0:
                continue
            base = (jx * nz + jz) * ny
            for j in range(cell_start[base], cell_start[base + ny]):
                if kind[j] != FLUID:
                    continue
                r0 = min_image(px - x[j, 0], period[0])
                r2 = min_image(pz - x[j, 2], period[2]) if dim == 3 else 0.0
                if r0 * r0 + r2 * r2 < s2:
                    out[cnt] = j
                    cnt += 1
    return cnt


@jit()
def _colour(y, px, pz, cand, ncand, x, rho, m, period, dim, h, kern, sig):
    s = 0.0
    for k in range(ncand):
        j = cand[k]
        r0 = min_image(px - x[j, 0], period[0])
        r1 = y - x[j, 1]
        r2 = min_image(pz - x[j, 2], period[2]) if dim == 3 else 0.0
        q = math.sqrt(r0 * r0 + r1 * r1 + r2 * r2) / h
        if q < 2.0:
            s += m[j] / rho[j] * kernel_w(q, kern)
    return s * sig


@jit(parallel=True)
def surface_heights(gx, gz, x, rho, m, kind, cell_start, lo, length, ncell, period, dim, h, kern, dx, out):
    """Highest y (m) where the kernel-summed fluid volume fraction sum_j V_j W crosses 1/2 along each
    vertical line (gx[k], gz[k]); NaN where no fluid is found."""
    sig = kernel_sigma(kern, dim, h)
    support = SUPPORT_IN_H * h
    n = x.shape[0]
    for g in numba.prange(gx.shape[0]):
        cand = np.empty(n, dtype=np.int64)
        ncand = _column_candidates(gx[g], gz[g], x, kind, cell_start, lo, length, ncell, period, dim,
                                   support, cand)
        if ncand == 0:
            out[g] = np.nan
            continue
        ytop = -1e300
        ybot = 1e300
        for k in range(ncand):
            ytop = max(ytop, x[cand[k], 1])
            ybot = min(ybot, x[cand[k], 1])
        y_hi = ytop + support
        step = 0.25 * dx
        y_lo = y_hi - step
        found = False
        while y_lo > ybot - support:
            if _colour(y_lo, gx[g], gz[g], cand, ncand, x, rho, m, period, dim, h, kern, sig) >= 0.5:
                found = True
                break
            y_hi = y_lo
            y_lo -= step
        if not found:
            out[g] = np.nan
            continue
        for _ in range(50):
            ym = 0.5 * (y_lo + y_hi)
            if _colour(ym, gx[g], gz[g], cand, ncand, x, rho, m, period, dim, h, kern, sig) >= 0.5:
                y_lo = ym
            else:
                y_hi = ym
        out[g] = 0.5 * (y_lo + y_hi)


@jit(parallel=True)
def probe_points(pts, x, v, rho, p, m, kind, cell_start, lo, length, ncell, period, dim, h, kern,
                 vel_out, p_out):
    """Shepard-normalised kernel interpolation of the fluid velocity (m/s) and pressure (Pa) at points
    pts (M, 3); NaN where no fluid particle lies within the kernel support."""
    nx, ny, nz = ncell[0], ncell[1], ncell[2]
    zr = 1 if dim == 3 else 0
    for g in numba.prange(pts.shape[0]):
        c = _cell_of(pts[g], lo, length, ncell, period, dim)
        sw = 0.0
        sp = 0.0
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        y0 = max(c[1] - 1, 0)
        y1 = min(c[1] + 1, ny - 1)
        for ddx in range(-1, 2):
            jx = wrap_cell(c[0] + ddx, nx, period[0] > 0.0)
            if jx < 0:
                continue
            for ddz in range(-zr, zr + 1):
                jz = wrap_cell(c[2] + ddz, nz, period[2] > 0.0)
                if jz < 0:
                    continue
                base = (jx * nz + jz) * ny
                for j in range(cell_start[base + y0], cell_start[base + y1 + 1]):
                    if kind[j] != FLUID:
                        continue
                    r0 = min_image(pts[g, 0] - x[j, 0], period[0])
                    r1 = pts[g, 1] - x[j, 1]
                    r2 = min_image(pts[g, 2] - x[j, 2], period[2])
                    q = math.sqrt(r0 * r0 + r1 * r1 + r2 * r2) / h
                    if q < 2.0:
                        w = m[j] / rho[j] * kernel_w(q, kern)
                        sw += w
                        sp += w * p[j]
                        s0 += w * v[j, 0]
                        s1 += w * v[j, 1]
                        s2 += w * v[j, 2]
        if sw > 1e-6:
            vel_out[g, 0] = s0 / sw
            vel_out[g, 1] = s1 / sw
            vel_out[g, 2] = s2 / sw
            p_out[g] = sp / sw
        else:
            vel_out[g, 0] = np.nan
            vel_out[g, 1] = np.nan
            vel_out[g, 2] = np.nan
            p_out[g] = np.nan
