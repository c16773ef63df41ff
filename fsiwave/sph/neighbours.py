"""Cell-linked lists, cell sort and Verlet neighbour lists (compiled with numba).

Positions are stored internally as (N, 3) arrays (z = 0 in 2D) so that one
code path serves both dimensions; the grid has one cell along z in 2D.
Cells are numbered key = (ix * nz + iz) * ny + iy (y fastest), particles are
sorted by key (stable counting sort: O(N)) so that neighbours are close in memory.

Verlet lists hold, for each particle, the indices of the particles within the
cutoff radius (kernel support plus skin). A fluid particle lists every kind, a
boundary particle lists fluid particles only (the wall treatment only needs
those). The list is rebuilt when some particle has moved more than half the skin
since the last build, which bounds the cost per step linearly in N. Periodic axes
use the minimum-image separation (the period is at least three cells long).
"""

import math

import numba
import numpy as np

from .jit import jit
from .state import FLUID


@jit(inline=True)
def wrap_cell(j, n, periodic):
    """Cell index ``j`` on an axis of ``n`` cells, wrapped round a periodic axis (of at least 3 cells, so that
    no cell is visited twice); -1 for a cell outside a bounded axis."""
    if 0 <= j < n:
        return j
    if periodic and n >= 3:
        return (j + n) % n
    return -1


class Grid:
    """Uniform cell grid over the simulation domain (cell edge >= neighbour cutoff, m).

    lo, length: (3,) float arrays (m); ncell: (3,) int64 counts; period: (3,) float,
    the period length on periodic axes and 0 elsewhere; nonperiodic_dims flags axes
    checked for escapes; dim: 2 or 3.
    """

    def __init__(self, domain_min, domain_max, periodic, cutoff, dim):
        self.dim = dim
        self.lo = np.zeros(3)
        self.length = np.ones(3)
        self.ncell = np.ones(3, dtype=np.int64)
        self.period = np.zeros(3)
        self.check = np.zeros(3, dtype=np.int64)
        for a in range(dim):
            self.lo[a] = domain_min[a]
            self.length[a] = domain_max[a] - domain_min[a]
            self.ncell[a] = max(1, int(math.floor(self.length[a] / cutoff)))
            if periodic[a]:
                self.period[a] = self.length[a]
            else:
                self.check[a] = 1
        self.inv_cell = self.ncell / self.length
        self.n_cells = int(np.prod(self.ncell))
        self.cutoff = cutoff


@jit(parallel=True)
def cell_keys(x, keys, lo, length, ncell, period, check, dim):
    """Wrap periodic coordinates into the domain, compute cell keys; return the index of an escaped particle or -1.

    x (N, 3) m is modified in place (periodic wrap); keys (N,) int64 receives the cell numbers.
    """
    n = x.shape[0]
    bad = -1
    nx, ny, nz = ncell[0], ncell[1], ncell[2]
    for i in numba.prange(n):
        c0 = 0
        c1 = 0
        c2 = 0
        for a in range(dim):
            xa = x[i, a]
            if period[a] > 0.0:
                if xa < lo[a]:
                    xa += period[a]
                elif xa >= lo[a] + period[a]:
                    xa -= period[a]
                x[i, a] = xa
            elif check[a] == 1:
                if not (xa >= lo[a] and xa <= lo[a] + length[a]):
                    bad = max(bad, i)
            k = int((xa - lo[a]) * ncell[a] / length[a])
            if k < 0:
                k = 0
            elif k >= ncell[a]:
                k = ncell[a] - 1
            if a == 0:
                c0 = k
            elif a == 1:
                c1 = k
            else:
                c2 = k
        keys[i] = (c0 * nz + c2) * ny + c1
    return bad


@jit()
def counting_sort(keys, n_cells, order, cell_start):
    """Stable counting sort: order[k] = index of the k-th particle by cell; cell_start (n_cells+1,) offsets."""
    n = keys.shape[0]
    cell_start[:] = 0
    for i in range(n):
        cell_start[keys[i] + 1] += 1
    for c in range(n_cells):
        cell_start[c + 1] += cell_start[c]
    fill = cell_start[:-1].copy()
    for i in range(n):
        k = keys[i]
        order[fill[k]] = i
        fill[k] += 1


@jit(inline=True)
def min_image(r, period):
    """Minimum-image separation component r (m) for an axis of period ``period`` (0 = not periodic)."""
    if period > 0.0:
        if r > 0.5 * period:
            r -= period
        elif r < -0.5 * period:
            r += period
    return r


@jit(parallel=True)
def verlet_pass(x, kind, cell_start, keys, ncell, period, cutoff, dim, counts, nb_start, nb_list, fill, cap):
    """Count (fill=False) or write (fill=True) the Verlet lists of sorted particles.

    counts (N,) int64 receives the list lengths; nb_start (N+1,) the offsets where each list is written
    (input when filling), at most ``cap`` entries per particle; nb_list the neighbour indices (int32).
    Fluid particles list all kinds, boundary particles fluid only.
    """
    n = x.shape[0]
    nx, ny, nz = ncell[0], ncell[1], ncell[2]
    c2 = cutoff * cutoff
    zr = 1 if dim == 3 else 0
    for i in numba.prange(n):
        key = keys[i]
        iy = key % ny
        rest = key // ny
        iz = rest % nz
        ix = rest // nz
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        fluid_i = kind[i] == FLUID
        cnt = 0
        pos = nb_start[i] if fill else 0
        y0 = max(iy - 1, 0)
        y1 = min(iy + 1, ny - 1)
        for ddx in range(-1, 2):
            jx = wrap_cell(ix + ddx, nx, period[0] > 0.0)
            if jx < 0:
                continue
            for ddz in range(-zr, zr + 1):
                jz = wrap_cell(iz + ddz, nz, period[2] > 0.0)
                if jz < 0:
                    continue
                base = (jx * nz + jz) * ny
                s = cell_start[base + y0]
                e = cell_start[base + y1 + 1]
                for j in range(s, e):
                    if j == i:
                        continue
                    if not fluid_i and kind[j] != FLUID:
                        continue
                    rx = min_image(xi0 - x[j, 0], period[0])
                    ry = xi1 - x[j, 1]
                    rz = min_image(xi2 - x[j, 2], period[2])
                    if rx * rx + ry * ry + rz * rz < c2:
                        if fill and cnt < cap:
                            nb_list[pos] = j
                            pos += 1
                        cnt += 1
        counts[i] = cnt


@jit(parallel=True)
def compact_lists(padded, stride, counts, nb_start, nb_list):
    """Copy fixed-stride lists (``stride`` slots per particle) into the CSR arrays nb_start/nb_list."""
    n = counts.shape[0]
    for i in numba.prange(n):
        s = nb_start[i]
        b = i * stride
        for k in range(counts[i]):
            nb_list[s + k] = padded[b + k]


@jit()
def prefix_sum(counts, nb_start):
    """CSR offsets nb_start[0] = 0, nb_start[i+1] = nb_start[i] + counts[i]; returns the total."""
    nb_start[0] = 0
    for i in range(counts.shape[0]):
        nb_start[i + 1] = nb_start[i] + counts[i]
    return nb_start[counts.shape[0]]


@jit(parallel=True)
def max_displacement2(x, x_build, lo, length, check, dim):
    """Largest squared displacement (m^2) since the last list build, the index of a particle outside
    the domain on a non-periodic axis (-1 if none) and the index of a non-finite position (-1 if none)."""
    n = x.shape[0]
    dmax = 0.0
    bad = -1
    nan = -1
    for i in numba.prange(n):
        d = 0.0
        for a in range(dim):
            r = x[i, a] - x_build[i, a]
            d += r * r
            if check[a] == 1:
                if not (x[i, a] >= lo[a] and x[i, a] <= lo[a] + length[a]):
                    bad = max(bad, i)
        if math.isfinite(d):
            dmax = max(dmax, d)
        else:
            nan = max(nan, i)
    return dmax, bad, nan


class NeighbourLists:
    """Owner of the cell grid, the sort permutation and the Verlet lists of a particle set."""

    def __init__(self, grid: Grid, n: int):
        self.grid = grid
        self.keys = np.zeros(n, dtype=np.int64)
        self.order = np.zeros(n, dtype=np.int64)
        self.cell_start = np.zeros(grid.n_cells + 1, dtype=np.int64)
        self.counts = np.zeros(n, dtype=np.int64)
        self.nb_start = np.zeros(n + 1, dtype=np.int64)
        self.nb_list = np.zeros(max(16 * n, 1), dtype=np.int32)
        self.pad_start = np.arange(n + 1, dtype=np.int64)
        # slots per particle of the one-pass build (h = 1.3 dx lists hold about 28 in 2D, 130 in 3D);
        # adapted to the longest list after every build
        self.stride = 48 if grid.dim == 2 else 192
        self.padded = np.zeros(0, dtype=np.int32)
        self.n_builds = 0

    def sort_keys(self, x):
        """Wrap and key the positions x (N, 3); return (order, escaped index or -1)."""
        g = self.grid
        bad = cell_keys(x, self.keys, g.lo, g.length, g.ncell, g.period, g.check, g.dim)
        if bad >= 0:
            return None, bad
        counting_sort(self.keys, g.n_cells, self.order, self.cell_start)
        return self.order, -1

    def build_lists(self, x, kind):
        """Build the Verlet lists of particles already sorted by cell (keys recomputed for the sorted order).

        One pass over the cell stencil writes fixed-stride lists (the stride is the longest list of the
        previous build plus a margin; an overflow, detected by the counts, triggers a second pass with a
        larger stride), which are then compacted into CSR arrays."""
        g = self.grid
        n = x.shape[0]
        self.keys[:] = self.keys[self.order]
        while True:
            stride = self.stride
            if self.padded.shape[0] < n * stride:
                self.padded = np.zeros(n * stride, dtype=np.int32)
            verlet_pass(x, kind, self.cell_start, self.keys, g.ncell, g.period, g.cutoff, g.dim,
                        self.counts, self.pad_start[: n + 1] * stride, self.padded, True, stride)
            longest = int(self.counts.max()) if n else 0
            if longest <= stride:
                break
            self.stride = int(longest * 1.25) + 4
        self.stride = max(self.stride, int(longest * 1.1) + 4)
        total = prefix_sum(self.counts, self.nb_start)
        if total > self.nb_list.shape[0]:
            self.nb_list = np.zeros(int(total * 1.2) + 16, dtype=np.int32)
        compact_lists(self.padded, stride, self.counts, self.nb_start, self.nb_list)
        self.n_builds += 1
