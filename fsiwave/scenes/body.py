"""Attaching a floating body (and, in a pedal tank, relaxation zones) to any tank scene.

``attach_body(scene)`` takes a built tank :class:`~fsiwave.scenes.base.Scene` whose config has
``body.mesh`` set and returns a new scene with

- the rigid body of ``fsiwave.bodies.body_from_config`` at ``body.x``, floating at its hydrostatic
  equilibrium, its boundary particles appended (group code = its index in ``driven``) and a
  :class:`~fsiwave.bodies.BodyRecorder` attached (one row every ``record_every`` steps);
- the fluid lattice carved around the hull (cells outside it by at least dx/4 are kept); the
  indices of the tank's own driven groups are renumbered accordingly (only fluid is removed);
- with ``body.settle`` > 0, a :class:`fsiwave.sph.damping.SettlingDamping` before the body that damps
  every fluid velocity at that rate while the body is held (``body.release``);
- the solver box raised to hold the hull's freeboard.

``add_pedal_relaxation(scene, half_width, sigma_max)`` adds, in a periodic pedal tank, a
:class:`fsiwave.sph.relaxation.RelaxationZone` centred half a tank away from the body, that relaxes
the fluid velocity toward the pedal theory's own field (the linear viscous solution of the scene's
design, with the wavemaker's ramp): the incident wave passes it unchanged while the waves the body
radiates and scatters decay across it instead of circulating round the periodic tank.

All lengths in m, SI units.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.scenes.base import Scene
from fsiwave.scenes.config import ConfigError
from fsiwave.sph.params import kernel_support
from fsiwave.sph.state import FLUID, Particles

__all__ = ["attach_body", "add_pedal_relaxation", "start_with_pedal_wave", "scene_body", "hull_half_length",
           "body_reference_inputs"]

MIN_KEEL_GAP_H = 1.25
"""Least water under a hull's keel, in smoothing lengths h (and at least one spacing dx)."""


def _take(particles: Particles, keep: np.ndarray) -> Particles:
    """The particles selected by the boolean mask ``keep`` (ids renumbered by the caller's concatenate)."""
    fields = {name: getattr(particles, name)[keep] for name in
              ("pos", "vel", "rho", "pressure", "mass", "kind", "acc", "normal", "group")}
    return Particles(**fields)


def scene_body(scene: Scene):
    """The :class:`fsiwave.bodies.RigidBody` among a scene's driven groups, or None."""
    from fsiwave.bodies import RigidBody

    return next((g for g in scene.driven if isinstance(g, RigidBody)), None)


def hull_half_length(body) -> float:
    """Half the hull's extent along the tank (m, body axes): of the section polygon in 2D, of the mesh in 3D."""
    outline = body.outline
    points = np.asarray(outline.vertices if hasattr(outline, "vertices") else outline, dtype=float)
    return 0.5 * float(np.ptp(points[:, 0]))


def attach_body(scene: Scene, record_every: int = 1, body_config=None) -> Scene:
    """A copy of ``scene`` with the floating body of ``scene.config.body`` (or of ``body_config``, a
    :class:`~fsiwave.scenes.config.BodyConfig` that then replaces the scene config's ``[body]``).

    ``record_every``: the body recorder keeps every n-th step. Raises ConfigError naming the
    ``body.*`` key for a body that cannot be built (bad mesh, unstable, outside the fluid).
    """
    from fsiwave.bodies import BodyRecorder, body_from_config, outside_body
    from fsiwave.sph.damping import SettlingDamping

    config = scene.config
    if body_config is not None:
        config = config.replace(body=body_config)
    cb, dim, dx = config.body, config.tank.dim, config.sph.dx
    if not cb.mesh:
        raise ConfigError("body.mesh: no body mesh given")
    if not (isinstance(record_every, int) and record_every >= 1):
        raise ValueError(f"record_every: must be an integer >= 1, got {record_every!r}")
    params = scene.params
    layers = params.wall_layers
    # the settling damping goes between the tank's groups and the body, whose group code is its index
    settling = [SettlingDamping(sigma=cb.settle, until=cb.release, dim=dim)] if cb.settle > 0 else []
    group = len(scene.driven) + len(settling)
    h = config.tank.depth
    x_hi = float(params.domain_max[0])
    try:
        body = body_from_config(cb.mesh, mass=cb.mass if cb.mass > 0 else None,
                                draft=None if cb.mass > 0 else cb.draft, cog=tuple(cb.cog) or None, x=cb.x,
                                dofs=tuple(cb.dofs), spring=cb.spring_stiffness or None, dim=dim, dx=dx, rho0=WATER_DENSITY,
                                z=0.5 * config.tank.width if dim == 3 else 0.0,  # 3D: on the tank's centreline
                                n_layers=layers, h_factor=config.sph.h_factor, g=GRAVITY, group=group,
                                release_time=cb.release, sampling=cb.sampling,
                                tank=((float(params.domain_min[0]), -h + dx) + ((0.0,) if dim == 3 else ()),
                                      (x_hi, math.inf) + ((config.tank.width,) if dim == 3 else ())))
    except ValueError as exc:
        text = str(exc)
        key = text.split(":", 1)[0].strip() if ":" in text else "mesh"
        known = {f.name for f in dataclasses.fields(cb)}
        raise ConfigError(f"body.{key if key in known else 'mesh'}: {text}") from None
    body.x = body.x + np.array([0.0, cb.heave_offset, 0.0])  # the equilibrium itself unless offset
    body.recorder = BodyRecorder(every=record_every)
    solid = body.particles()
    # Measured (docs/bodies.md): at h = 2 dx a box with 2 spacings of water under its keel sinks onto the bed
    # (the thin layer is squeezed out) while one with 2.5 or more holds; at h = 1.3 dx 2 spacings hold.
    gap = float(np.min(solid.pos[:, 1])) - 0.5 * dx + h  # outer hull particles lie dx/2 inside the hull
    gap_min = max(dx, MIN_KEEL_GAP_H * config.sph.h_factor * dx)
    if gap < gap_min - 1e-9 * dx:
        if cb.heave_offset and gap < 0.5 * dx:
            raise ConfigError(f"body.heave_offset: the offset hull reaches y = {gap - h:.4g} m, into the bed "
                              f"(at {-h:g} m)")
        raise ConfigError(f"{'body.heave_offset' if cb.heave_offset else 'body.draft'}: the keel is "
                          f"{gap / dx:.3g} spacings above the bed; at sph.h_factor = {config.sph.h_factor:g} the "
                          f"hull needs {gap_min / dx:.3g} spacings ({MIN_KEEL_GAP_H:g} h) of water under it, or the "
                          f"layer is squeezed out and the hull sinks onto the bed (deepen tank.depth or refine sph.dx)")

    old = scene.particles
    keep = np.ones(old.n, dtype=bool)
    fluid = old.kind == FLUID
    keep[fluid] = outside_body(body, old.pos[fluid], clearance=0.25 * dx)
    new_index = np.cumsum(keep) - 1
    carved = _take(old, keep)
    particles = Particles.concatenate([carved, solid])
    body.place_indices(carved.n)

    driven = []
    for grp in scene.driven:
        indices = getattr(grp, "indices", None)
        if indices is not None and len(indices):
            if not np.all(keep[indices]):
                raise ConfigError("body.x: the hull overlaps the wavemaker's particles")
            grp.indices = new_index[np.asarray(indices)]
        driven.append(grp)
    driven += settling + [body]

    top = float(np.max(solid.pos[:, 1])) + kernel_support(config.sph.h_factor, dx)
    if top > params.domain_max[1]:
        domain_max = list(params.domain_max)
        domain_max[1] = top
        params = dataclasses.replace(params, domain_max=tuple(domain_max))
    if config.body.slip != "tank":
        params = dataclasses.replace(params, body_slip=config.body.slip)

    # the mean-level stations skip the hull's waterline (with a kernel support's margin): the surface there is
    # the hull's, not the water's
    x_hull = solid.pos[:, 0]
    margin = kernel_support(config.sph.h_factor, dx)
    level_x = np.asarray(scene.level_x)
    level_x = level_x[(level_x < x_hull.min() - margin) | (level_x > x_hull.max() + margin)]

    info = dict(scene.info)
    info.update({"body_mass": float(body.mass), "body_x": float(body.x[0]), "body_y": float(body.x[1]),
                 "body_particles": int(solid.n), "fluid_removed": int(np.count_nonzero(~keep))})
    return dataclasses.replace(scene, config=config, particles=particles, params=params, driven=tuple(driven),
                               info=info, level_x=level_x)


def add_pedal_relaxation(scene: Scene, half_width: float, sigma_max: float, n_table: int = 64,
                         centre: float | None = None) -> Scene:
    """A copy of a pedal-tank ``scene`` with a relaxation zone toward the pedal theory's wave.

    The zone is centred at ``centre`` (m; default half a tank length from the body, or from x = 0
    without one), over ±``half_width``
    (m), with rate ``sigma_max`` (1/s) at its centre; the target is the scene's linear viscous pedal
    solution (``scene.theory.response``) tabulated at ``n_table`` depths, times the wavemaker's ramp.
    Raises ValueError for a scene that is not a pedal tank or a zone that reaches the body.
    """
    from fsiwave.sph.relaxation import RelaxationZone

    config = scene.config
    if config.tank.kind != "pedal" or scene.theory is None or not hasattr(scene.theory, "response"):
        raise ValueError("scene: relaxation toward the pedal solution needs a pedal tank scene")
    length = config.tank.length
    body = scene_body(scene)
    x_body = float(body.x[0]) if body is not None else 0.0
    if centre is None:
        centre = (x_body + 0.5 * length) % length
    if body is not None:
        half_body = hull_half_length(body)
        if half_width > 0.5 * length - half_body:
            raise ValueError(f"half_width: a zone of ±{half_width:g} m centred {0.5 * length:g} m from the body "
                             f"reaches the hull (half-length {half_body:g} m)")
    response = scene.theory.response
    h = config.tank.depth
    y = np.linspace(-h, 0.0, n_table)
    u = np.asarray(response.u(y), dtype=complex)
    w = np.asarray(response.v(y), dtype=complex)
    ramp_driver = next((g for g in scene.driven if hasattr(g, "ramp") and hasattr(g.ramp, "factor")), None)

    def ramp(t, _r=ramp_driver.ramp if ramp_driver is not None else None):
        return 1.0 if _r is None else _r.factor(t)[0]

    zone = RelaxationZone(centre=centre, half_width=float(half_width), sigma_max=float(sigma_max), y_grid=y,
                          u_profile=u, w_profile=w, k=float(scene.theory.k), omega=float(scene.omega), ramp=ramp,
                          period_length=length, dim=config.tank.dim)
    info = dict(scene.info)
    info.update({"relaxation_centre": centre, "relaxation_half_width": float(half_width),
                 "relaxation_sigma_max": float(sigma_max)})
    return dataclasses.replace(scene, driven=scene.driven + (zone,), info=info)


def body_reference_inputs(scene: Scene) -> dict:
    """The inputs of the linear reference for a scene's body, in tank axes at rest.

    2D (``fsiwave.theory.bem2d.section_rao``): {"polygon": (n, 2) hull outline (m), "mass" (kg/m),
    "cog" (x, y) (m), "inertia_pitch" (kg·m²/m about G), "dofs"}. 3D (``fsiwave.theory.bem3d.hull_rao``):
    {"mesh": the hull (trimesh) at its floating pose (m), "mass" (kg), "cog" (3,) (m), "inertia" (3, 3)
    (kg·m² about G), "dofs", "springs" ({dof: stiffness})}. Raises ValueError without a body.
    """
    from fsiwave.bodies import placed_outline

    body = scene_body(scene)
    if body is None:
        raise ValueError("scene: needs a scene with a body")
    if scene.config.tank.dim == 3:
        mesh = body.outline.copy()
        mesh.vertices = placed_outline(body)
        return {"mesh": mesh, "mass": float(body.mass), "cog": np.asarray(body.x, dtype=float).copy(),
                "inertia": np.asarray(body.inertia_tank, dtype=float).copy(), "dofs": tuple(body.dofs),
                "springs": dict(scene.config.body.spring_stiffness)}
    return {"polygon": placed_outline(body), "mass": float(body.mass),
            "cog": np.asarray(body.x[:2], dtype=float).copy(), "inertia_pitch": float(body.inertia_tank[2, 2]),
            "dofs": tuple(body.dofs)}


def start_with_pedal_wave(scene: Scene) -> Scene:
    """A copy of a body-free pedal-tank ``scene`` that starts inside its own steady wave instead of at rest.

    A pedal tank driven at ω = √(gk) in finite depth is detuned from the free wave by
    1 − √tanh(kh): started from rest it beats with the free mode at that small frequency difference and
    needs tens of periods to settle. Here every fluid particle is moved by the linear viscous pedal
    solution's displacement at t = 0 and given its velocity and pressure (``scene.theory.response``, see
    :func:`fsiwave.scenes.pedal.steady_wave_particles`), and the bottom starts on its orbit without a ramp,
    so the transient is only the discretisation's adjustment. Raises ValueError for a scene that is not a
    pedal tank, already has a body or already starts inside its wave.
    """
    config = scene.config
    if config.tank.kind != "pedal" or scene.theory is None or not hasattr(scene.theory, "response"):
        raise ValueError("scene: a pedal-tank scene is needed to start inside the pedal wave")
    if scene_body(scene) is not None:
        raise ValueError("scene: start the wave before attaching the body (the hull carving follows the surface)")
    if scene.info.get("start") == "steady":
        raise ValueError("wave.start: the scene already starts inside its wave; build it with wave.start = \"rest\"")
    from fsiwave.scenes.pedal import steady_wave_particles
    from fsiwave.sph import sound_speed

    response, k = scene.theory.response, float(scene.theory.k)
    h, length = config.tank.depth, config.tank.length
    particles = steady_wave_particles(scene.particles, response, k, length, float(scene.params.c0))
    fluid = particles.kind == FLUID
    # The crests raise the fluid column the solver's Mach check measures; c0 follows (≈ 1 % here) and the
    # Tait densities are set again at that c0.
    speed = float(np.max(np.hypot(particles.vel[fluid, 0], particles.vel[fluid, 1])))
    c0 = max(float(scene.params.c0), sound_speed(h + 2.0 * float(abs(response.eta)), speed, GRAVITY))
    if c0 != scene.params.c0:
        particles = steady_wave_particles(scene.particles, response, k, length, c0)
    from fsiwave.motions import Ramp

    driven = []
    for grp in scene.driven:
        if hasattr(grp, "ramp") and isinstance(grp.ramp, Ramp):
            grp = dataclasses.replace(grp, ramp=Ramp(0.0))
        driven.append(grp)
    params = dataclasses.replace(scene.params, c0=c0)
    info = dict(scene.info)
    info.update({"warm_start": True, "c0": c0})
    return dataclasses.replace(scene, particles=particles, params=params, driven=tuple(driven), info=info)
