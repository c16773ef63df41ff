"""From a hull file (or its TOML metadata) to a floating :class:`RigidBody` ready for the solver.

``body_from_config`` does everything a scene needs: load and validate the mesh,
take the mass (or the draft) and centre of gravity, solve the free-floating
equilibrium, sample the boundary particles at the fluid spacing, place the body
in the tank at its equilibrium pose, and build the rigid body with its DOF mask,
springs and optional prescribed motion.  Every bad input raises ``ValueError``
naming the argument.
"""

from __future__ import annotations

import math
import pathlib
import tomllib
import warnings
from dataclasses import dataclass

import numpy as np
import trimesh

from fsiwave.constants import GRAVITY, WATER_DENSITY
from ..sph.params import SPHParams, kernel_support, wall_layers
from .frames import DOF_NAMES, DOFS_2D
from .hydrostatics import Equilibrium, equilibrium_2d, equilibrium_3d, hydrostatics_2d, hydrostatics_3d
from .mesh import load_mesh
from .particles import lattice_mesh, sample_mesh, sample_polygon
from .rigid import LinearSpring, RigidBody
from .section import hull_section, validate_polygon

UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
"""Length units accepted in hull metadata, with their factor to metres."""
SAMPLERS = {"lattice": lattice_mesh, "surface": sample_mesh}
"""3D hull particle layouts by ``body.sampling`` name."""


@dataclass(frozen=True)
class HullSpec:
    """Contents of a hull metadata TOML file (lengths already converted to metres).

    mesh: path of the mesh file; scale: factor applied to its coordinates; mass (kg) or
    draft (m), one of them or neither; cog (3,) m in mesh axes or None; radii_of_gyration:
    dict roll/pitch/yaw -> m, or None; name: a label.
    """

    mesh: pathlib.Path
    scale: float
    mass: float | None
    draft: float | None
    cog: tuple | None
    radii_of_gyration: dict | None
    name: str


def load_hull_spec(path) -> HullSpec:
    """Read a hull metadata TOML file (keys: mesh, units, mass or draft, cog, [radii_of_gyration]).

    The mesh path is relative to the TOML file.  Raises ``ValueError`` naming the key.
    """
    path = pathlib.Path(path)
    if not path.is_file():
        raise ValueError(f"mesh: hull metadata file not found: {path}")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"mesh: cannot parse {path}: {exc}") from exc
    known = {"name", "mesh", "units", "mass", "draft", "cog", "radii_of_gyration", "dimensions"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"{unknown[0]}: unknown key in hull metadata {path} (known: {', '.join(sorted(known))})")
    if "mesh" not in data:
        raise ValueError(f"mesh: hull metadata {path} has no 'mesh' key")
    units = data.get("units", "m")
    if units not in UNITS:
        raise ValueError(f"units: must be one of {', '.join(UNITS)}, got {units!r}")
    scale = UNITS[units]
    cog = data.get("cog")
    if cog is not None:
        if len(cog) != 3:
            raise ValueError(f"cog: expected three coordinates, got {cog!r}")
        cog = tuple(float(c) * scale for c in cog)
    radii = data.get("radii_of_gyration")
    if radii is not None:
        bad = sorted(set(radii) - {"roll", "pitch", "yaw"})
        if bad:
            raise ValueError(f"radii_of_gyration.{bad[0]}: unknown axis (use roll, pitch, yaw)")
        radii = {k: float(v) * scale for k, v in radii.items()}
    draft = data.get("draft")
    return HullSpec(mesh=path.parent / data["mesh"], scale=scale, mass=data.get("mass"),
                    draft=None if draft is None else float(draft) * scale, cog=cog, radii_of_gyration=radii,
                    name=str(data.get("name", path.stem)))


def _springs(spring):
    if spring is None:
        return ()
    if isinstance(spring, dict):
        out = []
        for dof, value in spring.items():
            if isinstance(value, (tuple, list)):
                if len(value) != 2:
                    raise ValueError(f"spring: {dof} expects stiffness or (stiffness, damping), got {value!r}")
                out.append(LinearSpring(dof, float(value[0]), float(value[1])))
            else:
                out.append(LinearSpring(dof, float(value)))
        return tuple(out)
    if all(isinstance(s, LinearSpring) for s in spring):
        return tuple(spring)
    raise ValueError(f"spring: expected a dict DOF -> stiffness or (stiffness, damping), got {spring!r}")


def _inertia(mass, radii, default_tensor):
    """Body-axes inertia about G from radii of gyration (roll about x, yaw about y, pitch about z)."""
    if radii is None:
        return default_tensor
    inertia = default_tensor.copy()
    for name, axis in (("roll", 0), ("yaw", 1), ("pitch", 2)):
        if name in radii:
            k = radii[name]
            if not (math.isfinite(k) and k > 0):
                raise ValueError(f"radii_of_gyration: {name} must be positive, got {k!r}")
            inertia[axis, :] = 0.0
            inertia[:, axis] = 0.0
    for name, axis in (("roll", 0), ("yaw", 1), ("pitch", 2)):
        if name in radii:
            inertia[axis, axis] = mass * radii[name] ** 2
    return inertia


def _warn_if_thin(outline, dx: float, h_factor: float):
    """Warn when the hull's smallest bounding-box extent is under two kernel supports (2 x 2h): its inner
    boundary particles then see the fluid on both sides, and the wall pressure they take from it (so the
    force on the body) is wrong — measured +8 % on a fixed submerged box five spacings thick at h = 2 dx,
    +0.4 % once it is ten spacings thick (docs/bodies.md)."""
    extents = np.ptp(np.asarray(outline, dtype=float), axis=0) if isinstance(outline, np.ndarray) else outline.extents
    thickness = float(np.min(extents))
    support = kernel_support(h_factor, dx)
    if thickness < 2.0 * support * (1.0 - 1e-6):
        warnings.warn(f"body: the hull is {thickness / dx:.1f} particle spacings thick, less than two kernel "
                      f"supports ({2 * support / dx:.1f} spacings at h = {h_factor:g} dx): the fluid force on it "
                      f"will be wrong; refine sph.dx to at most {thickness / (4 * h_factor):.4g} m", stacklevel=3)


def body_from_config(mesh, mass=None, draft=None, cog=None, x: float = 0.0, dofs=("heave", "pitch"), spring=None,
                     dim: int = 2, dx: float = 0.01, rho0: float = WATER_DENSITY, *, z: float = 0.0,
                     radii_of_gyration=None, tank=None, n_layers=None, h_factor: float = SPHParams.h_factor, g: float = GRAVITY,
                     prescribed=None, section_axis: str = "z", group: int = 0, name: str | None = None,
                     release_time: float = 0.0, sampling: str = "lattice") -> RigidBody:
    """Build a floating rigid body at its hydrostatic equilibrium, ready to be a solver driven group.

    ``mesh``: a mesh file (STL/OBJ/PLY, tank axes, metres), a hull metadata ``.toml`` file
    (whose mass/draft/cog/radii are defaults for the arguments), a ``trimesh.Trimesh``, or in
    2D an (n, 2) polygon array.  Give ``mass`` (kg in 3D; kg per metre of breadth in 2D —
    a 3D mass from metadata is converted through the 3D equilibrium draft) or ``draft`` (m,
    from the lowest point; the mass is the level-keel displacement), not both.  ``cog``: centre
    of gravity in mesh axes (m; default: centroid of the hull volume/area).  ``x``, ``z``: tank
    position (m) of G horizontally; vertically the body sits at equilibrium in water at rest
    (surface y = 0).  ``dofs``: free DOFs (names in ``frames.DOF_NAMES``; 2D: surge, heave,
    pitch).  ``spring``: dict DOF -> stiffness or (stiffness, damping).  ``dim``: 2 (centreplane
    section z = 0, or ``section_axis="x"`` for the midship transverse section) or 3.  ``dx``:
    fluid particle spacing (m); ``rho0``: water density (kg/m^3); ``n_layers``: particle
    layers (default covers 2h at h = ``h_factor`` dx); ``radii_of_gyration``: dict roll/pitch/
    yaw (m) about G (default: uniform solid); ``tank``: (lo, hi) corners of the fluid domain
    (m) that the body must lie in; ``prescribed``: callable t -> (disp6, vel6, acc6), e.g.
    :class:`ForcedOscillation`; ``release_time``: s the body is held at its initial pose (see
    :class:`RigidBody`); ``sampling``: the 3D particle layout, ``"lattice"`` (``lattice_mesh``)
    or ``"surface"`` (``sample_mesh``).  The returned body has ``hydrostatics`` (the
    :class:`Equilibrium`) and ``outline`` (polygon in 2D, mesh in 3D) attributes; after
    concatenating its ``particles()`` into the scene call ``place_indices(start)``.
    """
    if dim not in (2, 3):
        raise ValueError(f"dim: must be 2 or 3, got {dim!r}")
    if not (isinstance(dx, (int, float)) and math.isfinite(dx) and dx > 0):
        raise ValueError(f"dx: must be a positive spacing, got {dx!r}")
    if not (isinstance(rho0, (int, float)) and rho0 > 0):
        raise ValueError(f"rho0: must be positive, got {rho0!r}")
    for label, value in (("x", x), ("z", z)):
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            raise ValueError(f"{label}: must be a finite number, got {value!r}")
    dofs = tuple(dofs)
    allowed = DOFS_2D if dim == 2 else DOF_NAMES
    for d in dofs:
        if d not in allowed:
            raise ValueError(f"dofs: {d!r} is not a DOF of a {dim}D body (use {', '.join(allowed)})")
    if len(set(dofs)) != len(dofs):
        raise ValueError(f"dofs: repeated DOF names in {dofs!r}")

    spec_mass3d = None
    label = name
    trimesh_obj = None
    polygon = None
    if isinstance(mesh, (str, pathlib.Path)) and str(mesh).lower().endswith(".toml"):
        spec = load_hull_spec(mesh)
        label = label or spec.name
        trimesh_obj = load_mesh(spec.mesh, scale=spec.scale, argument="mesh")
        if mass is None and draft is None:
            draft = spec.draft
            spec_mass3d = spec.mass
        if cog is None:
            cog = spec.cog
        if radii_of_gyration is None:
            radii_of_gyration = spec.radii_of_gyration
    elif isinstance(mesh, np.ndarray) or (isinstance(mesh, (list, tuple)) and len(mesh) and
                                          np.ndim(mesh) == 2):
        if dim != 2:
            raise ValueError("mesh: a polygon outline only describes a 2D body; give a mesh for dim=3")
        polygon = validate_polygon(mesh, "mesh")
    else:
        trimesh_obj = load_mesh(mesh, argument="mesh")
    label = label or "body"

    if mass is not None and draft is not None:
        raise ValueError("mass: give either mass or draft, not both")
    if mass is None and draft is None and spec_mass3d is None:
        raise ValueError("mass: neither mass nor draft given (and none in the hull metadata)")
    for key, value in (("mass", mass), ("draft", draft)):
        if value is not None and not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{key}: must be a positive number, got {value!r}")

    # centre of gravity default: centroid of the uniform solid
    if trimesh_obj is not None:
        default_cog = np.asarray(trimesh_obj.center_mass, dtype=float)
    else:
        default_cog = np.append(_polygon_centroid(polygon), 0.0)
    cog3 = default_cog if cog is None else np.asarray(cog, dtype=float)
    if cog3.shape == (2,):
        cog3 = np.append(cog3, 0.0)
    if cog3.shape != (3,) or not np.all(np.isfinite(cog3)):
        raise ValueError(f"cog: expected 3 (or in 2D 2) finite coordinates, got {cog!r}")

    if dim == 3:
        if draft is not None:
            if draft >= trimesh_obj.extents[1]:
                raise ValueError(f"draft: {draft} m is not below the top of the hull (height {trimesh_obj.extents[1]:.4g} m)")
            mass = rho0 * hydrostatics_3d(trimesh_obj, draft, rho=rho0, g=g).volume
        elif mass is None:
            mass = float(spec_mass3d)
        eq = equilibrium_3d(trimesh_obj, mass, cog3, rho=rho0, g=g, free_heel="roll" in dofs,
                            free_trim="pitch" in dofs)
        _check_stability(eq, dofs, dim)
        if sampling not in SAMPLERS:
            raise ValueError(f"sampling: unknown hull sampling {sampling!r} (known: {', '.join(SAMPLERS)})")
        layout = SAMPLERS[sampling](trimesh_obj, dx, n_layers or wall_layers(h_factor))
        default_inertia = _solid_inertia(trimesh_obj, mass, cog3)
        outline = trimesh_obj
    else:
        if polygon is None:
            polygon = hull_section(trimesh_obj, axis=section_axis, at=0.0)
            if section_axis == "x":
                cog3 = np.array([cog3[2], cog3[1], 0.0])
        if spec_mass3d is not None and draft is None and mass is None:
            draft = equilibrium_3d(trimesh_obj, float(spec_mass3d), np.asarray(cog, dtype=float) if cog is not None
                                   else default_cog, rho=rho0, g=g).draft
        height = float(polygon[:, 1].max() - polygon[:, 1].min())
        if draft is not None:
            if draft >= height:
                raise ValueError(f"draft: {draft} m is not below the top of the section (height {height:.4g} m)")
            mass = rho0 * hydrostatics_2d(polygon, draft, rho=rho0, g=g).volume
        eq = equilibrium_2d(polygon, mass, cog3[:2], rho=rho0, g=g, free_trim="pitch" in dofs)
        _check_stability(eq, dofs, dim)
        layout = sample_polygon(polygon, dx, n_layers or wall_layers(h_factor))
        default_inertia = np.diag([0.0, 0.0, 1.0]) * _polygon_polar_inertia(polygon, mass, cog3[:2])
        outline = polygon
    _warn_if_thin(outline, dx, h_factor)

    inertia = _inertia(mass, radii_of_gyration, default_inertia)
    position = eq.cog_position + np.array([x, 0.0, z if dim == 3 else 0.0])
    body = RigidBody(layout, cog=cog3, mass=mass, inertia=inertia, position=position, rotation=eq.rotation,
                     dim=dim, dofs=dofs, springs=_springs(spring), prescribed=prescribed, gravity=g, rho0=rho0,
                     group=group, name=label, release_time=release_time)
    body.hydrostatics = eq
    body.outline = outline
    if tank is not None:
        check_inside_tank(body, tank)
    return body


def check_inside_tank(body: RigidBody, tank) -> None:
    """Raise ``ValueError`` naming ``x`` (or ``tank``) if any body particle lies outside the box ``tank``.

    ``tank`` = (lo, hi): corners (dim coordinates each, m) of the region the fluid and
    bodies must stay in, e.g. the solver's domain_min/domain_max.
    """
    try:
        lo, hi = (np.asarray(c, dtype=float) for c in tank)
    except (TypeError, ValueError):
        raise ValueError(f"tank: expected (lo, hi) corner coordinates, got {tank!r}") from None
    if lo.shape != (body.dim,) or hi.shape != (body.dim,):
        raise ValueError(f"tank: corners must have {body.dim} coordinates, got {lo.tolist()} and {hi.tolist()}")
    pos = body.positions()
    low, high = pos.min(axis=0), pos.max(axis=0)
    names = "xyz"
    for a in range(body.dim):
        if low[a] < lo[a] or high[a] > hi[a]:
            key = "x" if a == 0 else ("z" if a == 2 else "draft")
            raise ValueError(f"{key}: the body spans {names[a]} = {low[a]:.4g} .. {high[a]:.4g} m, outside the tank "
                             f"{names[a]} = {lo[a]:.4g} .. {hi[a]:.4g} m")


def _check_stability(eq: Equilibrium, dofs, dim):
    h = eq.hydrostatics
    if "pitch" in dofs and not h.gm_longitudinal > 0:
        raise ValueError(f"cog: the body is unstable in pitch at its equilibrium (GM_L = {h.gm_longitudinal:.4g} m); "
                         "lower the centre of gravity")
    if dim == 3 and "roll" in dofs and not h.gm_transverse > 0:
        raise ValueError(f"cog: the body is unstable in roll at its equilibrium (GM_T = {h.gm_transverse:.4g} m); "
                         "lower the centre of gravity")


def _polygon_centroid(poly):
    x, y = poly[:, 0], poly[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * cross.sum()
    return np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6.0 * area)


def _polygon_polar_inertia(poly, mass, about):
    """Polar moment of inertia (kg m^2 per metre) of a uniform lamina of ``mass`` about the point ``about``."""
    p = poly - np.asarray(about)
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * cross.sum()
    jz = (cross * (x * x + x * xn + xn * xn + y * y + y * yn + yn * yn)).sum() / 12.0
    return mass * jz / area


def _solid_inertia(mesh: trimesh.Trimesh, mass, cog):
    """Inertia tensor (kg m^2) about ``cog`` of the uniform solid hull of total ``mass``."""
    centroid = np.asarray(mesh.center_mass)
    density_scale = mass / float(mesh.volume)
    about_centroid = np.asarray(mesh.moment_inertia) * density_scale / float(mesh.density)
    d = np.asarray(cog) - centroid
    return about_centroid + mass * (np.dot(d, d) * np.eye(3) - np.outer(d, d))


def placed_outline(body: RigidBody) -> np.ndarray:
    """The body's outline points (``body.outline``: the section polygon in 2D, the mesh's vertices in 3D)
    at its current pose, in tank axes (m): (n, 2) in 2D, (n, 3) in 3D. Raises ValueError without one."""
    outline = getattr(body, "outline", None)
    if outline is None:
        raise ValueError("body: has no outline (build it with body_from_config)")
    cog, rotation = body._cog_body, body.rotation
    if body.dim == 2:
        return body.x[:2] + (np.asarray(outline, dtype=float)[:, :2] - cog[:2]) @ rotation[:2, :2].T
    return body.x + (np.asarray(outline.vertices, dtype=float) - cog) @ rotation.T


def outside_body(body: RigidBody, points, clearance: float = 0.0) -> np.ndarray:
    """Boolean mask of the ``points`` (m, dim) that lie outside the body's hull by at least ``clearance`` (m).

    Uses the body's outline at its current pose (``body.outline``: polygon in 2D, mesh in 3D,
    as set by :func:`body_from_config`); scenes use it to carve the fluid lattice around a
    body.  With fluid on the lattice of cell centres and the hull surface on cell faces,
    ``clearance`` = 0.25 dx keeps exactly the cells outside the hull.
    """
    from .particles import _distance_to_polyline, _point_in_polygon, winding_number

    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != body.dim:
        raise ValueError(f"points: expected shape (m, {body.dim}), got {points.shape}")
    placed = placed_outline(body)
    if body.dim == 2:
        inside = _point_in_polygon(points, placed)
        near = _distance_to_polyline(points, placed) < clearance if clearance > 0 else np.zeros(len(points), bool)
        return ~inside & ~near
    triangles = placed[np.asarray(body.outline.faces)]
    inside = winding_number(points, triangles) > 0.5
    if clearance > 0:
        from scipy.spatial import cKDTree

        near = cKDTree(body.positions()).query(points)[0] < clearance + 0.5 * body.layout.dx
        return ~inside & ~near
    return ~inside
