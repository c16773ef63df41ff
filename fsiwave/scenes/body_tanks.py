"""Still-water 2D tanks with one body, built in code for the studies a TOML scene does not describe.

A periodic channel 0 <= x < length, depth h, fixed bottom wall layers, hydrostatic fluid on the lattice
of cell centres carved around the body (clearance dx/4), the body from
:func:`fsiwave.bodies.body_from_config`. Besides what ``[body]`` offers, these tanks take a release offset
in heave and pitch, a prescribed motion (forced oscillation) and a fixed submerged polygon. Their numerical
settings are the library's (:class:`fsiwave.sph.SPHParams`) unless a keyword overrides one; the fluid starts
on the lattice (no settling stage). Advance one with :func:`fsiwave.simulation.run_body`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from fsiwave.bodies import body_from_config, outside_body
from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.scenes.config import BodyConfig
from fsiwave.sph import WALL, Particles, SPHParams, fluid_block, sound_speed, wall_block

__all__ = ["box_polygon", "still_tank", "submerged_tank"]


def box_polygon(breadth: float, height: float) -> np.ndarray:
    """Counter-clockwise rectangle breadth (x) by height (y) with its keel at y = 0, centred on x = 0 (m)."""
    return np.array([[-breadth / 2, 0.0], [breadth / 2, 0.0], [breadth / 2, height], [-breadth / 2, height]])


def _numerics(**overrides) -> dict:
    """The SPHParams keywords a caller set (None = the library's default)."""
    return {k: v for k, v in overrides.items() if v is not None}


def still_tank(mesh, dx: float, length: float, depth: float, x_body: float | None = None, alpha=None,
               delta=None, dofs=("heave", "pitch"), headroom: float = 0.3, threads=None,
               heave_offset: float = 0.0, pitch_offset: float = 0.0, slip: str = "no-slip", body_slip=None,
               h_factor=None, shifting=None, **body_kwargs):
    """Particles, solver parameters and the body of a periodic still-water tank (SI units).

    ``mesh`` and ``body_kwargs`` go to ``body_from_config`` (dim = 2); the body is placed at
    ``x_body`` (default mid-tank) at its equilibrium; fluid particles inside the hull (clearance
    dx/4 from its surface) are removed. ``heave_offset`` (m) releases the body that far above
    (negative: below) its equilibrium and ``pitch_offset`` (rad) turns it about G. ``slip`` is the bed's
    wall condition, ``body_slip`` the hull's (None: ``body.slip``'s default, free slip);
    ``alpha``, ``delta``, ``h_factor``, ``shifting`` and ``threads`` are :class:`SPHParams` fields, None
    keeping the library's default. Returns (particles, params, body).
    """
    numerics = _numerics(alpha=alpha, delta=delta, h_factor=h_factor, shifting=shifting, threads=threads)
    x_body = length / 2 if x_body is None else x_body
    c0 = sound_speed(depth, 0.0, GRAVITY)
    params = SPHParams(dim=2, dx=dx, c0=c0, gravity=(0.0, -GRAVITY), domain_min=(0.0, -depth - 1.0),
                       domain_max=(length, headroom), periodic=(True, False), slip=slip,
                       body_slip=body_slip or BodyConfig.slip, **numerics)
    layers = params.wall_layers
    body = body_from_config(mesh, x=x_body, dofs=dofs, dim=2, dx=dx, rho0=WATER_DENSITY, g=GRAVITY,
                            n_layers=layers, h_factor=params.h_factor,
                            tank=((0.0, -depth + dx), (length, headroom)), **body_kwargs)
    body.x = body.x + np.array([0.0, heave_offset, 0.0])
    if pitch_offset:
        from fsiwave.bodies.frames import quaternion_from_rotation_vector, quaternion_multiply

        body.q = quaternion_multiply(quaternion_from_rotation_vector([0.0, 0.0, pitch_offset]), body.q)
    particles = _tank_around(body, dx, length, depth, layers, c0)
    params = _with_bed(params, depth, layers, dx)
    return particles, params, body


def submerged_tank(polygon, centre, dx: float, length: float, depth: float, alpha=None, delta=None,
                   headroom: float = 0.3, threads=None, h_factor=None):
    """A periodic still-water tank with a fixed (all DOFs held) body whose polygon centroid-frame
    origin is put at ``centre`` (x, y) (m); the numerical keywords as for :func:`still_tank`.
    Returns (particles, params, body)."""
    from fsiwave.bodies import RigidBody, sample_polygon

    numerics = _numerics(alpha=alpha, delta=delta, h_factor=h_factor, threads=threads)
    c0 = sound_speed(depth, 0.0, GRAVITY)
    params = SPHParams(dim=2, dx=dx, c0=c0, gravity=(0.0, -GRAVITY), domain_min=(0.0, -depth - 1.0),
                       domain_max=(length, headroom), periodic=(True, False), **numerics)
    layers = params.wall_layers
    poly = np.asarray(polygon, dtype=float)
    layout = sample_polygon(poly, dx, layers)
    body = RigidBody(layout, cog=np.zeros(2), mass=1.0, inertia=np.eye(3), position=centre, dim=2, dofs=(),
                     gravity=GRAVITY, rho0=WATER_DENSITY, name="fixed")
    body.outline = poly
    return _tank_around(body, dx, length, depth, layers, c0), _with_bed(params, depth, layers, dx), body


def _with_bed(params: SPHParams, depth: float, layers: int, dx: float) -> SPHParams:
    """``params`` with the solver box's floor one spacing below the ``layers`` rows of bed wall."""
    return dataclasses.replace(params, domain_min=(0.0, -depth - (layers + 1) * dx))


def _tank_around(body, dx, length, depth, layers, c0):
    """Hydrostatic fluid on the lattice 0 <= x < length, -depth < y < 0, less the particles inside the body
    (clearance dx/4), over ``layers`` rows of fixed bottom wall, then the body's particles (whose indices
    are set here)."""
    fluid = fluid_block((0.0, -depth), (length, 0.0), dx, WATER_DENSITY, GRAVITY, 0.0, c0)
    keep = outside_body(body, fluid.pos, clearance=0.25 * dx)
    fluid = Particles(pos=fluid.pos[keep], vel=fluid.vel[keep], rho=fluid.rho[keep], pressure=fluid.pressure[keep],
                      mass=fluid.mass[keep], kind=fluid.kind[keep])
    bottom = wall_block((0.0, -depth - layers * dx), (length, -depth), dx, WATER_DENSITY, kind=WALL)
    bottom.normal[:, 1] = 1.0
    particles = Particles.concatenate([fluid, bottom, body.particles()])
    body.place_indices(fluid.n + bottom.n)
    return particles
