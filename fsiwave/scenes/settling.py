"""The settled start of a tank scene, computed once per geometry and spacing and kept in a cache.

:func:`settled_start` hands a scene builder its fluid relaxed into the SPH scheme's own hydrostatic
equilibrium (:func:`fsiwave.sph.settle.settle_fluid`). The relaxation depends only on the particles and
the solver parameters, so its result is stored under a hash of both (and of the package version) in
``$FSIWAVE_CACHE_DIR`` (default ``~/.cache/fsiwave``), ``settled/<hash>.npz``, written atomically; a later
scene with the same tank loads it instead of settling again. A cache that cannot be read or written is
skipped (the state is then computed), never trusted half-written.

A tank that is periodic along x (and z) over a flat bed at rest is the same in every lattice column: such
a tank is settled as a strip and the strip's settled state is tiled along the tank. The cost then no
longer grows with the tank's length (or width), and every tank of the same depth and spacing shares the
strip's cache entry. The strip is the fewest whole columns that divide the tank and hold three neighbour
cells (the solver's least periodic extent); a tank periodic with the strip's period is then exactly the
strip's equilibrium repeated. Where no such divisor saves half the tank, the strip is just three cells
long and each tank column takes the settled state of the strip column at the same place modulo the strip:
right only where the strip settles alike in every column, as it does in 2D (to rounding), so that is
checked and the tank settles whole where it does not (the 3D lattice rearranges as it settles).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import pathlib

import numpy as np

from fsiwave import __version__
from fsiwave.constants import GRAVITY
from fsiwave.sph.settle import SETTLE_DELTA, SETTLE_RATE, SETTLE_TOLERANCE, settle_fluid
from fsiwave.sph.state import FLUID

__all__ = ["settled_start", "settled_whole", "cache_dir", "SETTLE_CHECKS", "SETTLE_MAX_CHECKS"]

SETTLE_CHECKS = 2.0
"""Check interval of the settling, in units of √(depth/g) (the time a disturbance needs to cross the depth)."""
SETTLE_MAX_CHECKS = 40
"""The longest settling, in check intervals."""


def cache_dir() -> pathlib.Path:
    """Folder of the settled-start cache: ``$FSIWAVE_CACHE_DIR``, else ``~/.cache/fsiwave``."""
    root = os.environ.get("FSIWAVE_CACHE_DIR") or os.path.join(os.path.expanduser("~"), ".cache", "fsiwave")
    return pathlib.Path(root) / "settled"


def _key(particles, params, interval, max_time) -> str:
    digest = hashlib.sha256()
    for array in (particles.pos, particles.kind, particles.mass, particles.rho, particles.pressure):
        digest.update(np.ascontiguousarray(array).tobytes())
    # the thread count changes no bit of the result (tests/test_determinism.py): tanks share it across counts
    solver = {k: v for k, v in params.to_dict().items() if k != "threads"}
    settings = {"params": solver, "interval": interval, "max_time": max_time, "version": __version__,
                "delta": SETTLE_DELTA, "rate": SETTLE_RATE, "tolerance": SETTLE_TOLERANCE}
    digest.update(json.dumps(settings, sort_keys=True, default=str).encode())
    return digest.hexdigest()[:32]


def _load(path, particles):
    try:
        with np.load(path) as data:
            pos, rho, pressure = data["pos"], data["rho"], data["pressure"]
            report = json.loads(str(data["report"]))
    except (OSError, KeyError, ValueError):
        return None
    if pos.shape != particles.pos.shape or rho.shape != particles.rho.shape:
        return None
    return dataclasses.replace(particles, pos=pos, rho=rho, pressure=pressure,
                               vel=np.zeros_like(particles.vel)), report


def _store(path, particles, report):
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.npz")
        np.savez(tmp, pos=particles.pos, rho=particles.rho, pressure=particles.pressure, report=json.dumps(report))
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only or full disk costs the next scene a settling, nothing else


def _strip(particles, params):
    """(strip particles, strip params, tiling) of a tank periodic along x (and z) whose every lattice column
    repeats the strip's column at the same place modulo the strip's length, or None. ``tiling``: for every
    particle, the index of its twin in the strip and its shift (m) from that twin's place, and the extent
    (m) over which a displacement wraps; ``by_column``: the axes along which the strip's length does not
    divide the tank (tiled column for column)."""
    dx, dim = params.dx, params.dim
    axes = [a for a in (0, 2)[:dim - 1] if params.periodic[a]]
    if 0 not in axes:
        return None
    lo, hi = np.asarray(params.domain_min, float), np.asarray(params.domain_max, float)
    least = int(np.ceil(3.0 * params.cutoff / dx - 1e-9))
    period, columns, by_column = np.zeros(dim), {}, []
    for a in axes:
        n = int(round((hi[a] - lo[a]) / dx))
        if abs(n * dx - (hi[a] - lo[a])) > 1e-9 * dx:
            return None
        divisor = next((m for m in range(least, n // 2 + 1) if n % m == 0), None)
        if divisor is not None:
            period[a], columns[a] = divisor * dx, n
        elif n >= 2 * least:  # column for column: right only if the strip settles alike in every column
            period[a], columns[a] = least * dx, n
            by_column.append(a)
    if 0 not in columns:
        return None
    strip_axes = [a for a in range(dim) if period[a] > 0]
    column = np.zeros_like(particles.pos, dtype=np.int64)
    for a in strip_axes:
        column[:, a] = np.floor((particles.pos[:, a] - lo[a]) / dx + 1e-9).astype(np.int64)
    shift = np.zeros_like(particles.pos)
    strip_cells = {a: int(round(period[a] / dx)) for a in strip_axes}
    for a in strip_axes:
        shift[:, a] = (column[:, a] - column[:, a] % strip_cells[a]) * dx
    local = particles.pos - shift
    # every particle's twin: the strip particle at the same local place and of the same kind
    key = np.round(local / (0.5 * dx)).astype(np.int64)
    in_strip = np.all(shift == 0.0, axis=1)
    lookup = {(*k, int(kind)): i for i, (k, kind) in enumerate(zip(map(tuple, key[in_strip]),
                                                                   particles.kind[in_strip]))}
    strip_index = np.flatnonzero(in_strip)
    try:
        twin = np.array([lookup[(*k, int(kind))] for k, kind in zip(map(tuple, key), particles.kind)])
    except KeyError:
        return None  # some column differs from the strip (a body, a zone of other particles): no tiling
    # each strip particle stands for as many tank particles as there are tank columns over its column
    strip_column = column[strip_index]
    expected = np.ones(strip_index.size, dtype=np.int64)
    for a in strip_axes:
        n = columns[a]
        expected *= n // strip_cells[a] + (strip_column[:, a] < n % strip_cells[a])
    if not np.array_equal(np.bincount(twin, minlength=strip_index.size), expected):
        return None
    arrays = {f.name: getattr(particles, f.name) for f in dataclasses.fields(particles)}
    strip = dataclasses.replace(particles, **{name: a[strip_index] for name, a in arrays.items()
                                              if isinstance(a, np.ndarray) and a.shape[:1] == (particles.n,)})
    strip_hi = hi.copy()
    for a in strip_axes:
        strip_hi[a] = lo[a] + period[a]
    strip_params = dataclasses.replace(params, domain_max=tuple(strip_hi))
    # the extent over which a settled displacement wraps: the strip's along stripped axes, the tank's along
    # the other periodic ones
    wrap = period.copy()
    for a in axes:
        if wrap[a] == 0:
            wrap[a] = hi[a] - lo[a]
    return strip, strip_params, (twin, shift, wrap), by_column


def _tile(particles, strip, tiling, params):
    """The full tank from its settled ``strip``: each fluid particle takes its twin's displacement from the
    lattice (the periodic image nearest its place), density and pressure."""
    twin, shift, wrap = tiling
    fluid = particles.kind == FLUID
    lattice = particles.pos - shift
    moved = strip.pos[twin] - lattice
    for a in np.flatnonzero(wrap > 0):
        moved[:, a] -= wrap[a] * np.round(moved[:, a] / wrap[a])
    pos = particles.pos.copy()
    pos[fluid] = particles.pos[fluid] + moved[fluid]
    lo, hi = np.asarray(params.domain_min, float), np.asarray(params.domain_max, float)
    for a in np.flatnonzero(wrap > 0):
        pos[:, a] = lo[a] + np.mod(pos[:, a] - lo[a], hi[a] - lo[a])
    rho, pressure = particles.rho.copy(), particles.pressure.copy()
    rho[fluid], pressure[fluid] = strip.rho[twin[fluid]], strip.pressure[twin[fluid]]
    return dataclasses.replace(particles, pos=pos, rho=rho, pressure=pressure, vel=np.zeros_like(particles.vel))


def settled_start(particles, params, depth: float) -> tuple:
    """The tank's ``particles`` with their fluid settled under ``params`` (a still tank of ``depth`` m), and
    a dict of what was done for the scene's info: ``settle_time`` (s), ``settle_steps``,
    ``settle_level_change`` (m, the mean fluid height's change), ``settle_converged`` and
    ``settle_cached`` (loaded from the cache)."""
    strip = _strip(particles, params)
    if strip is not None:
        strip_particles, strip_params, tiling, by_column = strip
        settled, info = settled_whole(strip_particles, strip_params, depth)
        if not by_column or _alike_in_every_column(strip_particles, settled, tiling[2], by_column, params.dx):
            return _tile(particles, settled, tiling, params), {**info, "settle_strip_particles": int(settled.n)}
    return settled_whole(particles, params, depth)


def _alike_in_every_column(lattice, settled, wrap, axes, dx: float, tolerance: float = 1e-6) -> bool:
    """True when every particle of the settled strip moved from its ``lattice`` place as its twins in the
    other columns along ``axes`` did (the same place across those axes, the same kind), within
    ``tolerance`` dx; ``wrap``: the extents (m) over which a displacement wraps."""
    moved = settled.pos - lattice.pos
    for a in np.flatnonzero(wrap > 0):
        moved[:, a] -= wrap[a] * np.round(moved[:, a] / wrap[a])
    place = np.round(lattice.pos / (0.5 * dx)).astype(np.int64)
    place[:, axes] = 0
    groups = np.unique(np.column_stack([place, lattice.kind]), axis=0, return_inverse=True)[1].ravel()
    for a in range(moved.shape[1]):
        low = np.full(groups.max() + 1, np.inf)
        high = np.full(groups.max() + 1, -np.inf)
        np.minimum.at(low, groups, moved[:, a])
        np.maximum.at(high, groups, moved[:, a])
        if np.max(high - low) > tolerance * dx:
            return False
    return True


def settled_whole(particles, params, depth: float) -> tuple:
    """The ``particles`` settled as given, without a strip (what :func:`settled_start` does where none applies),
    through the cache; returns the same pair as :func:`settled_start`."""
    interval = SETTLE_CHECKS * math.sqrt(depth / GRAVITY)
    max_time = SETTLE_MAX_CHECKS * interval
    path = cache_dir() / f"{_key(particles, params, interval, max_time)}.npz"
    if path.exists():
        loaded = _load(path, particles)
        if loaded is not None:
            settled, report = loaded
            return settled, {**report, "settle_cached": True}
    settled, r = settle_fluid(particles, params, interval, max_time)
    report = {"settle_time": r.time, "settle_steps": r.steps, "settle_level_change": r.level_change,
              "settle_converged": r.converged}
    _store(path, settled, report)
    return settled, {**report, "settle_cached": False}
