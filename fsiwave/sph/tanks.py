"""Small reference scenes assembled from the builders: a still-water tank and a dam break.

These serve tests, benchmarks and experiments; production scenes live in fsiwave.scenes.
"""

from __future__ import annotations

import numpy as np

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
    kw.setdefault("c0", sound_speed(depth, g=9.81))
    kw.setdefault("gravity", (0.0, -9.81) if dim == 2 else (0.0, -9.81, 0.0))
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
