"""Hydrostatics of a hull mesh (3D) or a section polygon (2D, per metre of breadth).

Method.  The body is placed in tank axes and its surface is clipped at the
still-water plane y = 0 (``trimesh.intersections.slice_faces_plane`` in 3D,
segment clipping in 2D), keeping the wetted part S_w.  The waterplane cap is
never built: with N the outward normal, the divergence theorem applied to the
closed surface S_w + waterplane, on which y = 0, gives

    V = ∫_Sw y N_y dS,   ∫ x dV = ∫_Sw x y N_y dS,   ∫ y dV = ∫_Sw y²/2 N_y dS,
    ∫_wp g(x, z) dA = -∫_Sw g N_y dS     (waterplane area and moments),

and every integrand is a polynomial of degree <= 2 on a flat face, integrated
exactly (edge-midpoint rule on triangles, Simpson's rule on segments).

Placement.  ``draft`` is measured from the lowest point of the mesh (the
keel for the supplied hulls); the body is rotated by heel (roll, about x) and
trim (pitch, about z, bow up positive) about the body point W = (0, y_min +
draft, 0), which is put at the tank origin on the still-water line.

Stiffness.  For small displacements of the centre of gravity G (heave η) and
rotations about G (roll φ, pitch θ), the hydrostatic-plus-gravity restoring
force is F = -C [η, φ, θ] with, using waterplane moments about (x_G, z_G),

    C33 = ρgA,  C34 = -ρg S_z,  C35 = ρg S_x,
    C44 = ρg (I_zz + V (y_B - y_G)),  C45 = -ρg I_xz,  C55 = ρg (I_xx + V (y_B - y_G)),

where S_x = ∫(x - x_G) dA, I_xx = ∫(x - x_G)² dA, I_zz = ∫(z - z_G)² dA and
I_xz = ∫(x - x_G)(z - z_G) dA.  Metacentric heights use the waterplane inertia
about the centre of flotation: GM = BM + (y_B - y_G), BM = I_F / V.  The 2D
version has heave and pitch only, with the waterline length in place of the
waterplane area.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy import optimize

from fsiwave.constants import GRAVITY, WATER_DENSITY
from .frames import attitude_matrix, rotation_z



@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic properties of a floating body at one pose (tank axes, SI units).

    In 2D every extensive quantity is per metre of breadth and z-components are zero.

    volume: displaced volume V (m^3, or m^2 in 2D);
    centre_of_buoyancy: B (3,) m;
    waterplane_area: A (m^2; in 2D the waterline length, m);
    centre_of_flotation: centroid of the waterplane (3,) m, y = 0;
    waterplane_inertia_longitudinal: ∫(x - x_F)² dA about the centre of flotation (m^4; m^3 in 2D);
    waterplane_inertia_transverse: ∫(z - z_F)² dA (m^4; zero in 2D);
    cog: G used for the metacentric heights and stiffness (3,) m;
    gm_transverse, gm_longitudinal: metacentric heights (m; gm_transverse is NaN in 2D);
    stiffness: C (3, 3) over (heave, roll, pitch) in N/m, N, N m/rad (per metre in 2D; roll row/column zero);
    buoyancy: ρ g V (N, or N/m in 2D);
    moment_about_cog: buoyancy moment about G (3,) N m — zero at equilibrium;
    dim: 2 or 3.
    """

    volume: float
    centre_of_buoyancy: np.ndarray
    waterplane_area: float
    centre_of_flotation: np.ndarray
    waterplane_inertia_longitudinal: float
    waterplane_inertia_transverse: float
    cog: np.ndarray
    gm_transverse: float
    gm_longitudinal: float
    stiffness: np.ndarray
    buoyancy: float
    moment_about_cog: np.ndarray
    dim: int


def _placement(vertices_lowest_y, draft, heel, trim):
    """Rotation R and body point W such that tank = R (body - W)."""
    rotation = attitude_matrix(roll=heel, pitch=trim)
    anchor = np.array([0.0, vertices_lowest_y + draft, 0.0])
    return rotation, anchor


def _wetted_integrals_3d(vertices, faces):
    """Surface integrals over the part of a closed tank-frame surface below y = 0."""
    v, f = trimesh.intersections.slice_faces_plane(vertices, faces, plane_normal=[0.0, -1.0, 0.0],
                                                   plane_origin=[0.0, 0.0, 0.0])[:2]
    if len(f) == 0:
        return None
    tri = v[f]
    ny = 0.5 * np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])[:, 1]  # area-weighted N_y
    mids = 0.5 * (tri + np.roll(tri, -1, axis=1))  # edge midpoints, exact for quadratics

    def integral(func):
        return float(np.sum(ny * np.mean(func(mids[..., 0], mids[..., 1], mids[..., 2]), axis=1)))

    return {
        "V": integral(lambda x, y, z: y),
        "Vx": integral(lambda x, y, z: x * y),
        "Vy": integral(lambda x, y, z: 0.5 * y * y),
        "Vz": integral(lambda x, y, z: z * y),
        "A": -integral(lambda x, y, z: np.ones_like(x)),
        "Ax": -integral(lambda x, y, z: x),
        "Az": -integral(lambda x, y, z: z),
        "Axx": -integral(lambda x, y, z: x * x),
        "Azz": -integral(lambda x, y, z: z * z),
        "Axz": -integral(lambda x, y, z: x * z),
    }


def _wetted_integrals_2d(polygon):
    """Boundary integrals over the part of a closed counter-clockwise polygon below y = 0."""
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    ya, yb = a[:, 1], b[:, 1]
    keep = (ya <= 0) | (yb <= 0)
    a, b, ya, yb = a[keep], b[keep], ya[keep], yb[keep]
    crossing = (ya > 0) != (yb > 0)
    s = np.where(crossing, ya / np.where(crossing, ya - yb, 1.0), 0.0)
    cut = a + s[:, None] * (b - a)
    a = np.where(((ya > 0) & crossing)[:, None], cut, a)
    b = np.where(((yb > 0) & crossing)[:, None], cut, b)
    if len(a) == 0:
        return None
    ny = -(b[:, 0] - a[:, 0])  # length-weighted outward N_y of a counter-clockwise boundary
    m = 0.5 * (a + b)

    def integral(func):
        fa, fm, fb = func(a[:, 0], a[:, 1]), func(m[:, 0], m[:, 1]), func(b[:, 0], b[:, 1])
        return float(np.sum(ny * (fa + 4.0 * fm + fb) / 6.0))

    return {
        "V": integral(lambda x, y: y),
        "Vx": integral(lambda x, y: x * y),
        "Vy": integral(lambda x, y: 0.5 * y * y),
        "Vz": 0.0,
        "A": -integral(lambda x, y: np.ones_like(x)),
        "Ax": -integral(lambda x, y: x),
        "Az": 0.0,
        "Axx": -integral(lambda x, y: x * x),
        "Azz": 0.0,
        "Axz": 0.0,
    }


def _assemble(q, cog_tank, rho, g, dim):
    """Hydrostatics record from the raw integrals ``q`` and the tank-frame centre of gravity."""
    if q is None or q["V"] <= 0:
        raise ValueError("draft: the body does not reach the water at this pose (no displaced volume)")
    volume = q["V"]
    centre_b = np.array([q["Vx"], q["Vy"], q["Vz"]]) / volume
    area = q["A"]
    if area > 0:
        xf, zf = q["Ax"] / area, q["Az"] / area
        inertia_long = q["Axx"] - area * xf * xf
        inertia_trans = q["Azz"] - area * zf * zf
    else:  # fully submerged: no waterplane
        xf = zf = 0.0
        inertia_long = inertia_trans = 0.0
    xg, yg, zg = cog_tank
    lever = centre_b[1] - yg
    sx = q["Ax"] - area * xg
    sz = q["Az"] - area * zg
    ixx = q["Axx"] - 2 * xg * q["Ax"] + area * xg * xg
    izz = q["Azz"] - 2 * zg * q["Az"] + area * zg * zg
    ixz = q["Axz"] - xg * q["Az"] - zg * q["Ax"] + area * xg * zg
    rg = rho * g
    stiffness = np.zeros((3, 3))
    stiffness[0, 0] = rg * area
    stiffness[0, 2] = stiffness[2, 0] = rg * sx
    stiffness[2, 2] = rg * (ixx + volume * lever)
    if dim == 3:
        stiffness[0, 1] = stiffness[1, 0] = -rg * sz
        stiffness[1, 1] = rg * (izz + volume * lever)
        stiffness[1, 2] = stiffness[2, 1] = -rg * ixz
    arm = centre_b - np.asarray(cog_tank, dtype=float)
    buoyancy = rg * volume
    moment = np.cross(arm, np.array([0.0, buoyancy, 0.0]))
    return Hydrostatics(
        volume=volume, centre_of_buoyancy=centre_b, waterplane_area=area,
        centre_of_flotation=np.array([xf, 0.0, zf]),
        waterplane_inertia_longitudinal=inertia_long, waterplane_inertia_transverse=inertia_trans,
        cog=np.asarray(cog_tank, dtype=float),
        gm_transverse=(inertia_trans / volume + lever) if dim == 3 else float("nan"),
        gm_longitudinal=inertia_long / volume + lever,
        stiffness=stiffness, buoyancy=buoyancy, moment_about_cog=moment, dim=dim)


def hydrostatics_3d(mesh: trimesh.Trimesh, draft: float, heel: float = 0.0, trim: float = 0.0,
                    cog=(0.0, 0.0, 0.0), rho: float = WATER_DENSITY, g: float = GRAVITY) -> Hydrostatics:
    """Hydrostatics of a closed hull mesh at ``draft`` (m), ``heel`` and ``trim`` (rad).

    ``mesh`` is in body axes (tank orientation, metres); ``cog`` is the centre of
    gravity in the same body coordinates.  The draft is measured from the lowest
    mesh point; heel and trim rotate about the body point (0, y_min + draft, 0)
    (see the module docstring).  Results are in tank axes with the still water at
    y = 0; ρ in kg/m^3, g in m/s^2.
    """
    if not np.isfinite(draft):
        raise ValueError(f"draft: must be finite, got {draft!r}")
    vertices = np.asarray(mesh.vertices, dtype=float)
    rotation, anchor = _placement(vertices[:, 1].min(), draft, heel, trim)
    placed = (vertices - anchor) @ rotation.T
    cog_tank = rotation @ (np.asarray(cog, dtype=float) - anchor)
    return _assemble(_wetted_integrals_3d(placed, np.asarray(mesh.faces)), cog_tank, rho, g, 3)


def hydrostatics_at_pose(mesh_or_polygon, cog, position, rotation, rho: float = WATER_DENSITY,
                         g: float = GRAVITY) -> Hydrostatics:
    """Hydrostatics of a body at a general pose: tank = position + rotation (body - cog).

    ``mesh_or_polygon``: a trimesh mesh (3D) or an (n, 2) polygon (2D, counter-clockwise or
    not); ``cog`` body coordinates of G (m); ``position`` tank coordinates of G (m); ``rotation``
    body-to-tank matrix ((3, 3); in 2D the upper-left (2, 2) block is used).  Use it for
    the exact (nonlinear) restoring force at any displacement.
    """
    rotation = np.asarray(rotation, dtype=float)
    if isinstance(mesh_or_polygon, trimesh.Trimesh):
        vertices = np.asarray(mesh_or_polygon.vertices, dtype=float)
        placed = np.asarray(position, dtype=float) + (vertices - np.asarray(cog, dtype=float)) @ rotation.T
        q = _wetted_integrals_3d(placed, np.asarray(mesh_or_polygon.faces))
        return _assemble(q, np.asarray(position, dtype=float), rho, g, 3)
    poly = np.asarray(mesh_or_polygon, dtype=float)
    if polygon_area(poly) < 0:
        poly = poly[::-1]
    r2 = rotation[:2, :2]
    pos2 = np.asarray(position, dtype=float)[:2]
    placed = pos2 + (poly - np.asarray(cog, dtype=float)[:2]) @ r2.T
    return _assemble(_wetted_integrals_2d(placed), np.array([pos2[0], pos2[1], 0.0]), rho, g, 2)


def polygon_area(polygon: np.ndarray) -> float:
    """Signed area of a closed polygon (n, 2) by the shoelace formula (positive if counter-clockwise), m^2."""
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def hydrostatics_2d(polygon: np.ndarray, draft: float, trim: float = 0.0, cog=(0.0, 0.0),
                    rho: float = WATER_DENSITY, g: float = GRAVITY) -> Hydrostatics:
    """Hydrostatics per metre of breadth of a 2D section ``polygon`` (n, 2) in the x-y plane.

    The polygon (metres, body axes, either orientation, not closed by repeating the
    first point) is placed like a 3D hull: ``draft`` from its lowest point, ``trim``
    (pitch, rad, about z) about the body point (0, y_min + draft).  Returns areas
    as ``volume`` (m^2), the waterline length as ``waterplane_area`` (m), and the
    heave/pitch stiffness per metre (N/m/m, N m/rad/m) about ``cog``.
    """
    if not np.isfinite(draft):
        raise ValueError(f"draft: must be finite, got {draft!r}")
    poly = np.asarray(polygon, dtype=float)
    if polygon_area(poly) < 0:
        poly = poly[::-1]
    anchor = np.array([0.0, poly[:, 1].min() + draft])
    rotation = rotation_z(trim)[:2, :2]
    placed = (poly - anchor) @ rotation.T
    cog2 = rotation @ (np.asarray(cog, dtype=float)[:2] - anchor)
    return _assemble(_wetted_integrals_2d(placed), np.array([cog2[0], cog2[1], 0.0]), rho, g, 2)


@dataclass(frozen=True)
class Equilibrium:
    """Free-floating equilibrium pose: draft (m), heel and trim (rad) and the hydrostatics there.

    ``rotation`` is the body-to-tank matrix and ``anchor`` the body point put at the
    tank origin (tank = rotation (body - anchor)); ``cog_position`` is G in tank axes.
    ``residual`` holds (ρV - m)/m and the horizontal offsets z_B - z_G, x_B - x_G divided by
    the body length (dimensionless); the offsets of a fixed heel or trim are carried by the
    restraint and need not vanish.
    """

    draft: float
    heel: float
    trim: float
    hydrostatics: Hydrostatics
    rotation: np.ndarray
    anchor: np.ndarray
    cog_position: np.ndarray
    residual: np.ndarray


def _solve_equilibrium(evaluate, mass, rho, total_volume, height, length, free_heel, free_trim):
    """Shared Newton-type solve: draft by bracketing at level keel, then draft, heel, trim by ``root``."""
    if not (np.isfinite(mass) and mass > 0):
        raise ValueError(f"mass: must be a positive number, got {mass!r}")
    if mass >= rho * total_volume:
        raise ValueError(
            f"mass: {mass:.6g} kg exceeds the displacement of the fully submerged body "
            f"({rho * total_volume:.6g} kg at rho = {rho:g}); it would sink")

    def level_excess(draft):
        try:
            return rho * evaluate(draft, 0.0, 0.0).volume - mass
        except ValueError:
            return -mass

    draft0 = optimize.brentq(level_excess, 1e-9 * height, height, xtol=1e-12 * height)
    unknowns = [0]
    if free_heel:
        unknowns.append(1)
    if free_trim:
        unknowns.append(2)

    def residual_of(x):
        pose = np.array([draft0, 0.0, 0.0])
        pose[unknowns] = x
        h = evaluate(*pose)
        offsets = h.centre_of_buoyancy - h.cog
        full = np.array([(rho * h.volume - mass) / mass, offsets[2] / length, offsets[0] / length])
        return full, h, pose

    def residual(x):
        try:
            full = residual_of(x)[0]
        except ValueError:
            return np.full(len(unknowns), 10.0)
        return full[unknowns]

    x0 = np.array([draft0, 0.0, 0.0])[unknowns]
    solution = optimize.root(residual, x0, method="hybr", options={"xtol": 1e-12})
    full, h, pose = residual_of(solution.x)
    if not solution.success or np.max(np.abs(full)) > 1e-7:
        raise ValueError(f"cog: no floating equilibrium found (residual {full}); check the centre of gravity "
                         f"and mass (solver: {solution.message})")
    return pose, h, full


def equilibrium_3d(mesh: trimesh.Trimesh, mass: float, cog, rho: float = WATER_DENSITY, g: float = GRAVITY,
                   free_heel: bool = True, free_trim: bool = True) -> Equilibrium:
    """Solve for the draft, heel and trim at which a hull of ``mass`` (kg) with ``cog`` floats freely.

    Conditions: ρV = m and the centre of buoyancy vertically in line with G
    (zero buoyancy moment about G).  Heel and/or trim are held at zero when not
    free (e.g. a body restrained in roll).  Raises ``ValueError`` naming ``mass``
    when the body is heavier than its fully submerged displacement and ``cog``
    when no equilibrium is found.  The solution may be unstable (negative GM);
    check ``hydrostatics.gm_transverse``.
    """
    cog = np.asarray(cog, dtype=float)
    if cog.shape != (3,) or not np.all(np.isfinite(cog)):
        raise ValueError(f"cog: expected three finite coordinates, got {cog!r}")
    extents = np.asarray(mesh.extents)

    def evaluate(draft, heel, trim):
        return hydrostatics_3d(mesh, draft, heel, trim, cog=cog, rho=rho, g=g)

    pose, h, full = _solve_equilibrium(evaluate, mass, rho, float(mesh.volume), float(extents[1]),
                                       float(max(extents[0], extents[2])), free_heel, free_trim)
    rotation, anchor = _placement(float(mesh.vertices[:, 1].min()), pose[0], pose[1], pose[2])
    return Equilibrium(draft=float(pose[0]), heel=float(pose[1]), trim=float(pose[2]), hydrostatics=h,
                       rotation=rotation, anchor=anchor, cog_position=h.cog, residual=full)


def equilibrium_2d(polygon: np.ndarray, mass: float, cog, rho: float = WATER_DENSITY, g: float = GRAVITY,
                   free_trim: bool = True) -> Equilibrium:
    """Solve for the draft and trim at which a 2D section of ``mass`` per metre (kg/m) floats freely.

    Same conditions and errors as ``equilibrium_3d`` with heel fixed at zero;
    ``cog`` is (x, y) in the polygon's coordinates (m).
    """
    cog = np.asarray(cog, dtype=float)
    if cog.shape not in ((2,), (3,)) or not np.all(np.isfinite(cog)):
        raise ValueError(f"cog: expected two finite coordinates, got {cog!r}")
    poly = np.asarray(polygon, dtype=float)
    extents = poly.max(axis=0) - poly.min(axis=0)

    def evaluate(draft, heel, trim):
        return hydrostatics_2d(poly, draft, trim, cog=cog[:2], rho=rho, g=g)

    pose, h, full = _solve_equilibrium(evaluate, mass, rho, abs(polygon_area(poly)), float(extents[1]),
                                       float(extents[0]), False, free_trim)
    rotation, anchor = _placement(float(poly[:, 1].min()), pose[0], 0.0, pose[2])
    return Equilibrium(draft=float(pose[0]), heel=0.0, trim=float(pose[2]), hydrostatics=h,
                       rotation=rotation, anchor=anchor, cog_position=h.cog, residual=full)
