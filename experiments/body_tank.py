"""A 2D still-water tank with one floating (or fixed) body, shared by the body experiments and tests.

Periodic channel 0 <= x < length, depth h, fixed bottom wall layers, fluid on the
lattice of cell centres carved around the body, the body from
``fsiwave.bodies.body_from_config``.  Run as a script for a quick look:
``python experiments/body_tank.py``.
"""

from __future__ import annotations

import math

import numpy as np

from fsiwave.bodies import body_from_config, outside_body
from fsiwave.sph import WALL, Particles, SPHParams, Solver, fluid_block, sound_speed, wall_block

G = 9.81
RHO0 = 1000.0


def box_polygon(breadth: float, height: float) -> np.ndarray:
    """Counter-clockwise rectangle breadth (x) by height (y) with its keel at y = 0, centred on x = 0 (m)."""
    return np.array([[-breadth / 2, 0.0], [breadth / 2, 0.0], [breadth / 2, height], [-breadth / 2, height]])


def still_tank(mesh, dx: float, length: float, depth: float, x_body: float | None = None, alpha: float = 0.02,
               delta: float = 0.1, dofs=("heave", "pitch"), headroom: float = 0.3, threads=None,
               heave_offset: float = 0.0, pitch_offset: float = 0.0, slip: str = "no-slip", h_factor=None,
               shifting: float = 0.0, **body_kwargs):
    """Particles, solver parameters and the body of a periodic still-water tank (SI units).

    ``mesh`` and ``body_kwargs`` go to ``body_from_config`` (dim = 2); the body is placed at
    ``x_body`` (default mid-tank) at its equilibrium; fluid particles inside the hull (clearance
    dx/4 from its surface) are removed.  ``heave_offset`` (m) releases the body that far above
    (negative: below) its equilibrium and ``pitch_offset`` (rad) turns it about G; ``h_factor`` (h / dx) None
    keeps the library's smoothing length; ``shifting`` is ``SPHParams.shifting``.  Returns (particles, params, body).
    """
    smoothing = {} if h_factor is None else {"h_factor": float(h_factor)}
    x_body = length / 2 if x_body is None else x_body
    c0 = sound_speed(depth, 0.0, G)
    params_probe = SPHParams(dim=2, dx=dx, c0=c0, gravity=(0.0, -G), domain_min=(0.0, -depth - 1.0),
                             domain_max=(length, headroom), periodic=(True, False), **smoothing)
    layers = params_probe.wall_layers
    body = body_from_config(mesh, x=x_body, dofs=dofs, dim=2, dx=dx, rho0=RHO0, g=G, n_layers=layers,
                            h_factor=params_probe.h_factor,
                            tank=((0.0, -depth + dx), (length, headroom)), **body_kwargs)
    body.x = body.x + np.array([0.0, heave_offset, 0.0])
    if pitch_offset:
        from fsiwave.bodies.frames import quaternion_from_rotation_vector, quaternion_multiply

        body.q = quaternion_multiply(quaternion_from_rotation_vector([0.0, 0.0, pitch_offset]), body.q)
    particles = _tank_around(body, dx, length, depth, layers, c0)
    params = SPHParams(dim=2, dx=dx, c0=c0, alpha=alpha, delta=delta, gravity=(0.0, -G),
                       domain_min=(0.0, -depth - layers * dx - dx), domain_max=(length, headroom),
                       periodic=(True, False), threads=threads, slip=slip, shifting=shifting, **smoothing)
    return particles, params, body


def submerged_tank(polygon, centre, dx: float, length: float, depth: float, alpha: float = 0.02,
                   delta: float = 0.1, headroom: float = 0.3, threads=None, h_factor=None):
    """A periodic still-water tank with a fixed (all DOFs held) body whose polygon centroid-frame
    origin is put at ``centre`` (x, y) (m); ``h_factor`` as for :func:`still_tank`. Returns (particles, params, body)."""
    from fsiwave.bodies import RigidBody, sample_polygon

    c0 = sound_speed(depth, 0.0, G)
    smoothing = {} if h_factor is None else {"h_factor": float(h_factor)}
    probe = SPHParams(dim=2, dx=dx, c0=c0, domain_min=(0.0, -depth - 1.0), domain_max=(length, headroom), **smoothing)
    layers = probe.wall_layers
    params = SPHParams(dim=2, dx=dx, c0=c0, alpha=alpha, delta=delta, gravity=(0.0, -G),
                       domain_min=(0.0, -depth - (layers + 1) * dx), domain_max=(length, headroom),
                       periodic=(True, False), threads=threads, **smoothing)
    poly = np.asarray(polygon, dtype=float)
    layout = sample_polygon(poly, dx, layers)
    body = RigidBody(layout, cog=np.zeros(2), mass=1.0, inertia=np.eye(3), position=centre, dim=2, dofs=(),
                     gravity=G, rho0=RHO0, name="fixed")
    body.outline = poly
    return _tank_around(body, dx, length, depth, layers, c0), params, body


def _tank_around(body, dx, length, depth, layers, c0):
    """Hydrostatic fluid on the lattice 0 <= x < length, -depth < y < 0, less the particles inside the body
    (clearance dx/4), over ``layers`` rows of fixed bottom wall, then the body's particles (whose indices
    are set here)."""
    fluid = fluid_block((0.0, -depth), (length, 0.0), dx, RHO0, G, 0.0, c0)
    keep = outside_body(body, fluid.pos, clearance=0.25 * dx)
    fluid = Particles(pos=fluid.pos[keep], vel=fluid.vel[keep], rho=fluid.rho[keep], pressure=fluid.pressure[keep],
                      mass=fluid.mass[keep], kind=fluid.kind[keep])
    bottom = wall_block((0.0, -depth - layers * dx), (length, -depth), dx, RHO0, kind=WALL)
    bottom.normal[:, 1] = 1.0
    particles = Particles.concatenate([fluid, bottom, body.particles()])
    body.place_indices(fluid.n + bottom.n)
    return particles


def options(argv):
    """Split ``--dx DX`` and ``--h-factor H`` off a script's arguments: ((dx m, h_factor or None, file-name
    suffix), remaining arguments); dx defaults to 0.02 m and the suffix is empty when neither is given."""
    argv = list(argv)
    values = {"--dx": None, "--h-factor": None}
    for flag in values:
        if flag in argv:
            k = argv.index(flag)
            values[flag] = float(argv[k + 1])
            del argv[k:k + 2]
    dx, h_factor = values["--dx"] or 0.02, values["--h-factor"]
    suffix = "" if values["--dx"] is None and h_factor is None else f"_dx{dx:g}_h{h_factor or SPHParams.h_factor:g}"
    return (dx, h_factor, suffix), argv


def float_option(argv, flag: str, tag: str, default: float = 0.0):
    """Split ``flag VALUE`` (a number) off a script's arguments: (value, file-name suffix ``_<tag><value>``
    or empty when the flag is absent, remaining arguments)."""
    argv = list(argv)
    if flag not in argv:
        return default, "", argv
    k = argv.index(flag)
    value = float(argv[k + 1])
    del argv[k:k + 2]
    return value, f"_{tag}{value:g}", argv


def slip_option(argv):
    """Split ``--slip no-slip|free-slip`` off a script's arguments: (slip, file-name suffix, remaining
    arguments); the default is no-slip with an empty suffix."""
    argv = list(argv)
    if "--slip" not in argv:
        return "no-slip", "", argv
    k = argv.index("--slip")
    slip = argv[k + 1]
    del argv[k:k + 2]
    return slip, f"_{slip}", argv


def run(particles, params, body, t_end: float, every: int = 10, callback=None):
    """Advance a solver with ``body`` as its driven group to ``t_end`` (s), calling ``callback(solver)`` after
    every step if given; returns (time, motion, fluid_force, solver)."""
    from fsiwave.bodies import BodyRecorder

    body.recorder = BodyRecorder(every=every)
    solver = Solver(particles, params, driven=[body])
    solver.advance(t_end, callback=callback)
    data = body.recorder.arrays()
    return data["time"], data["motion"], data["fluid_force"], solver


if __name__ == "__main__":
    import time

    particles, params, body = still_tank(box_polygon(0.32, 0.2), dx=0.02, length=2.0, depth=0.4, draft=0.1,
                                         cog=(0.0, 0.1))
    print(f"particles {particles.n}, body {body.layout.n}, draft {body.hydrostatics.draft}")
    start = time.time()
    t, m, f, solver = run(particles, params, body, 1.0)
    wall = time.time() - start
    print(f"{solver.n_steps} steps in {wall:.1f} s ({particles.n * solver.n_steps / wall:.3g} particle-steps/s)")
    y0 = body.hydrostatics.cog_position[1]
    for k in range(0, len(t), max(1, len(t) // 20)):
        print(f"t={t[k]:.3f}  heave={m[k, 1] - y0:+.5f}  pitch={math.degrees(m[k, 4]):+.4f} deg  Fy={f[k, 1]:.2f}")
