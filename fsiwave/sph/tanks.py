"""Small reference scenes assembled from the builders: a still-water tank and a dam break.

These serve tests, benchmarks and experiments; production scenes live in fsiwave.scenes.
"""

from __future__ import annotations

import numpy as np

from fsiwave.constants import GRAVITY

from .builders import fluid_block, wall_block
from .params import SPHParams, sound_speed
from .state import WALL, Particles


def still_water_tank(dim: int = 2, length: float = 1.0, depth: float = 0.3, width: float = 0.3, dx: float = 0.01,
                     periodic: bool = False, freeboard: float = 0.1, **param_overrides):
    """Hydrostatic tank: water of ``depth`` (m) over a bottom wall, side walls in x unless ``periodic``;
    3D tanks are periodic across (z, ``width`` m). Still level y = 0. Returns (Particles, SPHParams).

    ``param_overrides`` are passed to :class:`SPHParams` (c0 defaults to :func:`sound_speed` of the depth).
    """
    kw = dict(dim=dim, dx=dx)
    kw.update(param_overrides)
    kw.setdefault("c0", sound_speed(depth, g=GRAVITY))
    kw.setdefault("gravity", (0.0, -GRAVITY) if dim == 2 else (0.0, -GRAVITY, 0.0))
    probe = SPHParams(**{**kw, "domain_min": (0.0,) * dim, "domain_max": (1.0,) * dim,
                         "periodic": (False,) * dim})
    nl = probe.wall_layers
    t = nl * dx
    pad = 0.5 * dx
    rho0 = probe.rho0
    g = -probe.gravity[1]
    if periodic:
        xlo, xhi = 0.0, length
    else:
        xlo, xhi = -t, length + t
    lo = [xlo - (0 if periodic else pad), -depth - t - pad]
    hi = [xhi + (0 if periodic else pad), freeboard]
    if dim == 3:
        lo.append(0.0)
        hi.append(width)
    kw.setdefault("domain_min", tuple(lo))
    kw.setdefault("domain_max", tuple(hi))
    kw.setdefault("periodic", (periodic, False) if dim == 2 else (periodic, False, True))
    params = SPHParams(**kw)
    z = [(0.0, width)] if dim == 3 else []

    def box(x0, x1, y0, y1):
        return [x0, y0] + ([z[0][0]] if z else []), [x1, y1] + ([z[0][1]] if z else [])

    blocks = [fluid_block(*box(0.0, length, -depth, 0.0), dx, rho0, g, 0.0, params.c0, params.eos, params.gamma)]
    blocks.append(wall_block(*box(xlo, xhi, -depth - t, -depth), dx, rho0, WALL))
    if not periodic:
        top = freeboard - freeboard % dx if freeboard > dx else 0.0
        blocks.append(wall_block(*box(-t, 0.0, -depth, top), dx, rho0, WALL))
        blocks.append(wall_block(*box(length, length + t, -depth, top), dx, rho0, WALL))
    return Particles.concatenate(blocks), params


MARTIN_MOYCE_1952 = np.array([
    [0.832, 1.217], [1.219, 1.474], [1.997, 2.292], [2.547, 2.995], [3.345, 4.134], [4.034, 4.944],
    [4.418, 5.881], [5.091, 6.980], [5.685, 7.945], [6.306, 8.966], [6.822, 9.986], [7.439, 10.963],
    [8.031, 11.977], [8.633, 13.005], [9.237, 13.970]])
"""Surge-front position of a collapsing water column (Martin & Moyce 1952, Phil. Trans. R. Soc. A 244,
312-324, figure 3, n^2 = 2, a = 2.25 in), columns T = t sqrt(2 g / a), Z = x / a, where x is the front
distance from the back wall and a the initial column width (height 2a). Values as digitised and distributed
with PySPH (pysph/examples/db_exp_data.py)."""


def dam_break(a: float = 0.1, dx: float = 0.005, tank_length: float | None = None, **param_overrides):
    """Collapse of a water column of width ``a`` and height 2a (m) against the back wall x = 0 of a tank of
    ``tank_length`` (default 5a, open top), for comparison with :data:`MARTIN_MOYCE_1952`.
    c0 = sound_speed(2a, u_max = 2 sqrt(2 g a)) (the shallow-water front speed). Returns (Particles, SPHParams)."""
    g = GRAVITY
    L = 5.0 * a if tank_length is None else tank_length
    kw = dict(dim=2, dx=dx)
    kw.update(param_overrides)
    kw.setdefault("c0", sound_speed(2 * a, u_max=2.0 * np.sqrt(2 * g * a), g=g))
    probe = SPHParams(**{**kw, "domain_min": (0.0, 0.0), "domain_max": (1.0, 1.0), "periodic": (False, False)})
    t = probe.wall_layers * dx
    top = 2.5 * a
    top = round(top / dx) * dx
    kw.setdefault("domain_min", (-t - dx, -t - dx))
    kw.setdefault("domain_max", (L + t + dx, top + 2 * a))
    kw.setdefault("periodic", (False, False))
    params = SPHParams(**kw)
    rho0 = params.rho0
    blocks = [fluid_block((0.0, 0.0), (a, 2 * a), dx, rho0, g, 2 * a, params.c0, params.eos, params.gamma),
              wall_block((-t, -t), (L + t, 0.0), dx, rho0, WALL),
              wall_block((-t, 0.0), (0.0, top), dx, rho0, WALL),
              wall_block((L, 0.0), (L + t, top), dx, rho0, WALL)]
    return Particles.concatenate(blocks), params


def surge_front(particles: Particles, dx: float, floor: float = 0.0) -> float:
    """Front position (m): the largest x reached by a fluid particle within 2 dx of the floor, plus dx/2
    (the particle's own extent)."""
    f = (particles.kind == 0) & (particles.pos[:, 1] < floor + 2.0 * dx)
    return float(particles.pos[f, 0].max() + 0.5 * dx)
