"""The settled start of a tank scene, computed once per geometry and spacing and kept in a cache.

:func:`settled_start` hands a scene builder its fluid relaxed into the SPH scheme's own hydrostatic
equilibrium (:func:`fsiwave.sph.settle.settle_fluid`). The relaxation depends only on the particles and
the solver parameters, so its result is stored under a hash of both (and of the package version) in
``$FSIWAVE_CACHE_DIR`` (default ``~/.cache/fsiwave``), ``settled/<hash>.npz``, written atomically; a later
scene with the same tank loads it instead of settling again. A cache that cannot be read or written is
skipped (the state is then computed), never trusted half-written.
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

__all__ = ["settled_start", "cache_dir", "SETTLE_CHECKS", "SETTLE_MAX_CHECKS"]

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
    settings = {"params": params.to_dict(), "interval": interval, "max_time": max_time, "version": __version__,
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


def settled_start(particles, params, depth: float) -> tuple:
    """The tank's ``particles`` with their fluid settled under ``params`` (a still tank of ``depth`` m), and
    a dict of what was done for the scene's info: ``settle_time`` (s), ``settle_steps``,
    ``settle_level_change`` (m, the mean fluid height's change), ``settle_converged`` and
    ``settle_cached`` (loaded from the cache)."""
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
