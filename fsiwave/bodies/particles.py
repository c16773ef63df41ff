"""Boundary particles of a rigid body: layers sampled at the fluid spacing inside the hull surface.

Layout.  Layer k (k = 0 .. n_layers-1) lies at the inward distance
(k + 1/2) dx from the hull surface, so the geometric surface sits halfway
between the outermost body particles and fluid particles placed dx/2 outside
it (the Adami-type wall convention; the displaced volume seen by the fluid is
then the geometric one).  Three layers reach 3 dx into the body, covering the
Wendland C2 support 2h = 2.6 dx at h = 1.3 dx.  In 2D the layers are the
polygon offset inward (mitred) and sampled by arc length at spacing close to
dx between its corners (vertices that turn by more than 20°, always sampled),
which reproduces the Cartesian lattice for a rectangle whose sides are
multiples of dx and samples a finely faceted curve at dx, not at every facet.
In 3D the surface is sampled by a deterministic dart-throwing thinning of
dense random samples (spacing about dx) and each layer is that sample moved
inward along the face normal, keeping only points inside the hull and at
least (k + 1/2 - 0.3) dx from the surface.

Each particle carries: its outward unit ``normal`` (of the nearest surface
element), and, for layer 0 only, ``surface_vector`` = (area or length of the
hull surface it represents) x (outward normal) and ``surface_offset`` = the
vector from the particle to the hull surface point it represents, used by the
surface pressure integral F = -Σ p_surface S.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from scipy.spatial import cKDTree

from fsiwave.constants import WATER_DENSITY

from ..sph.jit import jit
from ..sph.state import BODY, Particles


@dataclass
class BodyParticles:
    """Body-frame particle layout of one rigid body (positions relative to nothing in particular: body axes, m).

    positions (n, dim) m; normals (n, dim) unit outward; layer (n,) int;
    surface_vector (n, dim): m^2 (m in 2D) times the outward normal, zero except layer 0;
    surface_offset (n, dim) m: particle -> represented surface point, zero except layer 0;
    dx: spacing (m).
    """

    positions: np.ndarray
    normals: np.ndarray
    layer: np.ndarray
    surface_vector: np.ndarray
    surface_offset: np.ndarray
    dx: float

    @property
    def n(self) -> int:
        """Number of particles."""
        return self.positions.shape[0]

    def to_particles(self, rho0: float = WATER_DENSITY, group: int = 0, positions=None, normals=None) -> Particles:
        """``Particles`` of kind BODY (density rho0 kg/m^3, mass rho0 dx^dim, normals set, given group index).

        ``positions``/``normals`` override the body-frame values (pass the tank-frame
        placement).
        """
        pos = self.positions if positions is None else positions
        nrm = self.normals if normals is None else normals
        n, dim = pos.shape
        return Particles(pos=np.array(pos, dtype=float), vel=np.zeros((n, dim)), rho=np.full(n, float(rho0)),
                         pressure=np.zeros(n), mass=np.full(n, float(rho0) * self.dx ** dim),
                         kind=np.full(n, BODY, dtype=np.int32), normal=np.array(nrm, dtype=float),
                         group=np.full(n, group, dtype=np.int32))



def _offset_polygon(poly: np.ndarray, distance: float) -> np.ndarray:
    """Counter-clockwise polygon moved inward by ``distance`` (mitred corners)."""
    edges = np.roll(poly, -1, axis=0) - poly
    lengths = np.linalg.norm(edges, axis=1)
    inward = np.column_stack([-edges[:, 1], edges[:, 0]]) / lengths[:, None]
    # vertex i joins edge i-1 and edge i; the mitre point solves both offset-line equations
    n_prev = np.roll(inward, 1, axis=0)
    n_next = inward
    bisector = n_prev + n_next
    cos_half = np.einsum("ij,ij->i", bisector, n_next)
    return poly + distance * bisector / np.maximum(cos_half, 1e-6)[:, None]


def _clean_polygon(poly: np.ndarray, min_edge: float) -> np.ndarray:
    """Drop vertices that make edges shorter than ``min_edge`` (slivers from mesh sections)."""
    out = [poly[0]]
    for p in poly[1:]:
        if np.linalg.norm(p - out[-1]) >= min_edge:
            out.append(p)
    if len(out) > 3 and np.linalg.norm(out[0] - out[-1]) < min_edge:
        out.pop()
    return np.asarray(out)


CORNER_DEGREES = 20.0
"""A polygon vertex where the outline turns by more than this (deg) is a corner: always sampled."""


def _sample_closed_polyline(poly: np.ndarray, dx: float):
    """Points at spacing close to dx along the outline, by arc length between corners (vertices turning by
    more than ``CORNER_DEGREES``, always included), so that a finely faceted curve is sampled at dx and not at
    every facet: (points, half-spacing before and after each point, the edge each point lies on, whether it is a
    corner, its arc length, the arc length at each vertex)."""
    n = len(poly)
    edges = np.roll(poly, -1, axis=0) - poly
    lengths = np.linalg.norm(edges, axis=1)
    direction = edges / np.maximum(lengths, 1e-300)[:, None]
    cos_turn = np.einsum("ij,ij->i", np.roll(direction, 1, axis=0), direction)
    corners = np.flatnonzero(cos_turn < np.cos(np.radians(CORNER_DEGREES)))  # vertex i: edges i-1 and i
    if len(corners) == 0:  # a smooth closed curve
        corners = np.array([0])
    arc = np.concatenate([[0.0], np.cumsum(lengths)])  # arc length at vertex i
    total = arc[-1]
    points, half, edge, corner, where = [], [], [], [], []
    for c, first in enumerate(corners):
        last = corners[(c + 1) % len(corners)]
        run_edges = np.arange(first, last if last > first else last + n) % n
        run = float(np.sum(lengths[run_edges]))  # the edges' own lengths (0 for a collapsed edge)
        m = max(1, int(round(run / dx)))
        for j in range(m):
            s = (arc[first] + run * j / m) % total
            e = min(int(np.searchsorted(arc, s, side="right")) - 1, n - 1)
            points.append(poly[e] + edges[e] * ((s - arc[e]) / max(lengths[e], 1e-300)))
            half.append(0.5 * run / m)
            edge.append(e)
            corner.append(j == 0)
            where.append(s)
    points, half_next, edge_of_next = np.asarray(points), np.asarray(half), np.asarray(edge)
    at_corner = np.asarray(corner)
    # a corner point's first half-spacing is the previous run's
    half_prev = np.where(at_corner, np.roll(half_next, 1), half_next)
    return points, half_prev, half_next, edge_of_next, at_corner, np.asarray(where), arc


def _edge_overlaps(where, half_prev, half_next, arc):
    """(n_points, n_edges) length of each point's stretch [s - half_prev, s + half_next] of the closed
    outline (arc length s, vertex arc lengths ``arc``) that lies on each edge; the stretches tile the outline."""
    total = arc[-1]
    lo, hi = (where - half_prev)[:, None], (where + half_next)[:, None]
    overlap = np.zeros((len(where), len(arc) - 1))
    for shift in (-total, 0.0, total):  # stretches that wrap past the start
        a, b = arc[None, :-1] + shift, arc[None, 1:] + shift
        overlap += np.clip(np.minimum(hi, b) - np.maximum(lo, a), 0.0, None)
    return overlap


def _point_in_polygon(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule test for many points."""
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    ax, ay = poly[:, 0][None, :], poly[:, 1][None, :]
    bx, by = np.roll(poly[:, 0], -1)[None, :], np.roll(poly[:, 1], -1)[None, :]
    crosses = ((ay > y) != (by > y)) & (x < (bx - ax) * (y - ay) / np.where(by != ay, by - ay, 1.0) + ax)
    return np.sum(crosses, axis=1) % 2 == 1


def _distance_to_polyline(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distance from each point to the closed polygon outline."""
    a = poly[None, :, :]
    b = np.roll(poly, -1, axis=0)[None, :, :]
    p = points[:, None, :]
    ab = b - a
    t = np.clip(np.einsum("ijk,ijk->ij", p - a, ab) / np.einsum("ijk,ijk->ij", ab, ab), 0.0, 1.0)
    closest = a + t[..., None] * ab
    return np.min(np.linalg.norm(p - closest, axis=2), axis=1)


def sample_polygon(polygon: np.ndarray, dx: float, n_layers: int = 3) -> BodyParticles:
    """Body particles of a 2D section (counter-clockwise polygon (n, 2), m) at spacing ``dx`` (m).

    Layers at inward distances (k + 1/2) dx, k < ``n_layers``; layer-0 particles
    carry the outline length they represent (per metre of breadth: m) as
    ``surface_vector``.  Points of deeper layers that fall outside the polygon or
    closer to the outline than (k + 0.2) dx (thin parts of the section) are dropped.
    """
    if not (dx > 0 and np.isfinite(dx)):
        raise ValueError(f"dx: must be a positive spacing, got {dx!r}")
    if n_layers < 1:
        raise ValueError(f"n_layers: must be at least 1, got {n_layers!r}")
    poly = _clean_polygon(np.asarray(polygon, dtype=float), 1e-3 * dx)
    edges = np.roll(poly, -1, axis=0) - poly
    lengths = np.linalg.norm(edges, axis=1)
    outward = np.column_stack([edges[:, 1], -edges[:, 0]]) / lengths[:, None]
    all_pos, all_nrm, all_layer, all_vec, all_off = [], [], [], [], []
    for k in range(n_layers):
        depth = (k + 0.5) * dx
        layer_poly = _offset_polygon(poly, depth)
        pts, h_prev, h_next, e_next, at_vertex, where, arc = _sample_closed_polyline(layer_poly, dx)
        layer_lengths = np.linalg.norm(np.roll(layer_poly, -1, axis=0) - layer_poly, axis=1)
        # half-segments scaled to the hull-surface length of the edge they came from
        scale = lengths / np.maximum(layer_lengths, 1e-300)
        reversed_edges = np.einsum("ij,ij->i", np.roll(layer_poly, -1, axis=0) - layer_poly, edges) <= 0
        scale[reversed_edges] = 0.0  # an edge that collapsed under the offset represents no surface
        vec = (_edge_overlaps(where, h_prev, h_next, arc) * scale[None, :]) @ outward
        normal = vec / np.maximum(np.linalg.norm(vec, axis=1), 1e-300)[:, None]
        fallback = np.linalg.norm(vec, axis=1) == 0
        normal[fallback] = outward[e_next[fallback]]
        keep = _point_in_polygon(pts, poly)
        if k > 0:
            keep &= _distance_to_polyline(pts, poly) >= (k + 0.2) * dx
        all_pos.append(pts[keep])
        all_nrm.append(normal[keep])
        all_layer.append(np.full(int(keep.sum()), k))
        if k == 0:
            # a particle on a straight edge represents the surface point straight out along the edge normal;
            # a particle at a mitred corner represents the hull vertex itself
            offset = depth * outward[e_next]
            offset[at_vertex] = poly[e_next[at_vertex]] - pts[at_vertex]
            all_vec.append(vec[keep])
            all_off.append(offset[keep])
        else:
            all_vec.append(np.zeros((int(keep.sum()), 2)))
            all_off.append(np.zeros((int(keep.sum()), 2)))
    positions = np.concatenate(all_pos)
    if len(positions) == 0:
        raise ValueError(f"dx: spacing {dx} is too coarse for the body (no particle fits inside it)")
    return BodyParticles(positions=positions, normals=np.concatenate(all_nrm), layer=np.concatenate(all_layer),
                         surface_vector=np.concatenate(all_vec), surface_offset=np.concatenate(all_off), dx=float(dx))


def winding_number(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Generalised winding number of a closed triangle surface (m, 3, 3) at points (n, 3): 1 inside, 0 outside.

    Sum of the signed solid angles of the triangles (Van Oosterom & Strackee 1983) over 4π.
    """
    return _winding_number(np.ascontiguousarray(points, dtype=np.float64),
                           np.ascontiguousarray(triangles, dtype=np.float64))


@jit(parallel=True)
def _winding_number(points, triangles):
    n = points.shape[0]
    out = np.zeros(n)
    for i in numba.prange(n):
        total = 0.0
        for t in range(triangles.shape[0]):
            ax = triangles[t, 0, 0] - points[i, 0]
            ay = triangles[t, 0, 1] - points[i, 1]
            az = triangles[t, 0, 2] - points[i, 2]
            bx = triangles[t, 1, 0] - points[i, 0]
            by = triangles[t, 1, 1] - points[i, 1]
            bz = triangles[t, 1, 2] - points[i, 2]
            cx = triangles[t, 2, 0] - points[i, 0]
            cy = triangles[t, 2, 1] - points[i, 1]
            cz = triangles[t, 2, 2] - points[i, 2]
            la = np.sqrt(ax * ax + ay * ay + az * az)
            lb = np.sqrt(bx * bx + by * by + bz * bz)
            lc = np.sqrt(cx * cx + cy * cy + cz * cz)
            det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
            den = (la * lb * lc + (ax * bx + ay * by + az * bz) * lc
                   + (bx * cx + by * cy + bz * cz) * la + (cx * ax + cy * ay + cz * az) * lb)
            total += 2.0 * np.arctan2(det, den)
        out[i] = total / (4.0 * np.pi)
    return out


def _thin(points: np.ndarray, radius: float) -> np.ndarray:
    """Indices of a subset of points no two of which are closer than ``radius`` (greedy, in input order)."""
    tree = cKDTree(points)
    taken = np.zeros(len(points), dtype=bool)
    blocked = np.zeros(len(points), dtype=bool)
    for i in range(len(points)):
        if blocked[i]:
            continue
        taken[i] = True
        blocked[tree.query_ball_point(points[i], radius)] = True
    return np.flatnonzero(taken)


def _dense_surface(mesh, dx: float, rng, oversampling: int):
    """Dense area-uniform points on a hull surface: (points (n, 3) m, area each stands for (n,) m^2, face normal (n, 3)).

    ``oversampling`` random points per dx^2 plus every face centroid, so that each face passes its
    exact area vector on (the weights of one face sum to its area; Σ S = 0 exactly).
    """
    triangles = np.asarray(mesh.triangles)
    areas = np.asarray(mesh.area_faces)
    total_area = float(areas.sum())
    n_random = int(np.ceil(oversampling * total_area / dx ** 2))
    face = np.concatenate([np.arange(len(areas)), rng.choice(len(areas), size=n_random, p=areas / total_area)])
    r1 = np.concatenate([np.full(len(areas), 1.0 / 3.0), rng.random(n_random)])
    r2 = np.concatenate([np.full(len(areas), 1.0 / 3.0), rng.random(n_random)])
    flip = r1 + r2 > 1
    r1[flip], r2[flip] = 1 - r1[flip], 1 - r2[flip]
    t = triangles[face]
    points = t[:, 0] + r1[:, None] * (t[:, 1] - t[:, 0]) + r2[:, None] * (t[:, 2] - t[:, 0])
    weight = (areas / np.bincount(face, minlength=len(areas)))[face]
    return points, weight, np.asarray(mesh.face_normals)[face]


def lattice_mesh(mesh, dx: float, n_layers: int = 3, seed: int = 0, oversampling: int = 12) -> BodyParticles:
    """Body particles of a closed hull mesh (trimesh, m) on a Cartesian lattice of spacing ``dx`` (m).

    The nodes (i + 1/2) dx from the corner of a lattice centred on the hull's bounding box that lie
    inside the hull and less than ``n_layers`` dx from its surface; layer k holds the nodes k dx to
    (k + 1) dx deep.  The particles have exactly the volume dx^3 their mass assumes (a surface
    sampling does not: its particle density differs from 1/dx^3 by the packing), and a box whose
    sides are multiples of dx is filled like the fluid lattice, its surface halfway between body and
    fluid particles.  Layer 0 carries the hull surface: every dense surface point (``_dense_surface``)
    gives its area vector to the nearest layer-0 particle (``surface_vector``, m^2; ``surface_offset``
    the area-weighted mean vector to those points); normals are those of the nearest surface point.
    Depths come from the nearest dense surface point (within about 0.1 dx of the exact distance at
    the layer boundaries).
    """
    if not (dx > 0 and np.isfinite(dx)):
        raise ValueError(f"dx: must be a positive spacing, got {dx!r}")
    if n_layers < 1:
        raise ValueError(f"n_layers: must be at least 1, got {n_layers!r}")
    lo, hi = np.asarray(mesh.bounds, dtype=float)
    cells = np.maximum(np.round((hi - lo) / dx).astype(int), 1)
    start = lo + 0.5 * ((hi - lo) - cells * dx) + 0.5 * dx
    axes = [start[d] + dx * np.arange(cells[d]) for d in range(3)]
    nodes = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    dense, dense_weight, dense_normal = _dense_surface(mesh, dx, np.random.default_rng(seed), oversampling)
    depth, nearest = cKDTree(dense).query(nodes)
    near = depth < n_layers * dx
    nodes, depth, nearest = nodes[near], depth[near], nearest[near]
    inside = winding_number(nodes, np.asarray(mesh.triangles)) > 0.5
    nodes, depth, nearest = nodes[inside], depth[inside], nearest[inside]
    if len(nodes) == 0:
        raise ValueError(f"dx: spacing {dx} is too coarse for the body (no lattice node lies inside it)")
    layer = np.minimum((depth / dx).astype(int), n_layers - 1)
    normals = dense_normal[nearest].copy()
    surface_vector = np.zeros_like(nodes)
    surface_offset = np.zeros_like(nodes)
    outer = np.flatnonzero(layer == 0)
    if len(outer) == 0:
        raise ValueError(f"dx: spacing {dx} is too coarse for the body (no lattice node near its surface)")
    owner = outer[cKDTree(nodes[outer]).query(dense)[1]]
    np.add.at(surface_vector, owner, dense_weight[:, None] * dense_normal)
    np.add.at(surface_offset, owner, dense_weight[:, None] * (dense - nodes[owner]))
    area = np.bincount(owner, weights=dense_weight, minlength=len(nodes))
    has_area = area > 0
    surface_offset[has_area] /= area[has_area, None]
    length = np.linalg.norm(surface_vector, axis=1)
    normals[length > 0] = surface_vector[length > 0] / length[length > 0, None]
    return BodyParticles(positions=nodes, normals=normals, layer=layer, surface_vector=surface_vector,
                         surface_offset=surface_offset, dx=float(dx))


def sample_mesh(mesh, dx: float, n_layers: int = 3, seed: int = 0, oversampling: int = 12) -> BodyParticles:
    """Body particles of a closed hull mesh (trimesh, m) at spacing about ``dx`` (m), deterministic for a ``seed``.

    Surface: dense area-uniform random points (``oversampling`` per dx^2) thinned
    to a minimum spacing 0.85 dx; each dense point is assigned to its nearest kept
    point, which gives the kept point's surface area and area-weighted normal
    (``surface_vector``, m^2).  Layers: the surface points moved inward by
    (k + 1/2) dx along their normal, kept if inside the hull, at least
    (k + 0.2) dx from the surface samples, and 0.6 dx from points already kept;
    layer 0 keeps every surface sample (moved in less where the hull is thin).
    """
    if not (dx > 0 and np.isfinite(dx)):
        raise ValueError(f"dx: must be a positive spacing, got {dx!r}")
    rng = np.random.default_rng(seed)
    triangles = np.asarray(mesh.triangles)
    dense, dense_weight, dense_normal = _dense_surface(mesh, dx, rng, oversampling)
    order = rng.permutation(len(dense))  # thinning in random order avoids face-by-face artefacts
    kept = order[_thin(dense[order], 0.85 * dx)]
    surface = dense[kept]
    surface_tree = cKDTree(surface)
    owner = surface_tree.query(dense)[1]
    vector = np.zeros_like(surface)
    np.add.at(vector, owner, dense_weight[:, None] * dense_normal)
    normals = vector / np.maximum(np.linalg.norm(vector, axis=1), 1e-300)[:, None]
    all_pos, all_nrm, all_layer, all_vec, all_off = [], [], [], [], []
    for k in range(n_layers):
        depth = (k + 0.5) * dx
        candidates = surface - depth * normals
        inside = winding_number(candidates, triangles) > 0.5
        if k == 0:
            # every surface sample keeps a layer-0 particle; where the hull is thinner than dx
            # (stem, keel edge) it moves in only as far as stays inside
            depths = np.where(inside, depth, 0.0)
            for fraction in (0.5, 0.25):
                retry = ~inside
                if not np.any(retry):
                    break
                trial = surface[retry] - fraction * depth * normals[retry]
                ok = winding_number(trial, triangles) > 0.5
                where = np.flatnonzero(retry)[ok]
                depths[where] = fraction * depth
                inside[where] = True
            positions0 = surface - depths[:, None] * normals
            all_pos.append(positions0)
            all_nrm.append(normals)
            all_layer.append(np.zeros(len(surface), dtype=int))
            all_vec.append(vector)
            all_off.append(depths[:, None] * normals)
            accepted = positions0
            continue
        keep = inside & (surface_tree.query(candidates)[0] >= (k + 0.2) * dx)
        idx = np.flatnonzero(keep)
        if len(idx):
            far = cKDTree(accepted).query(candidates[idx])[0] >= 0.6 * dx
            idx = idx[far]
        if len(idx):
            idx = idx[_thin(candidates[idx], 0.6 * dx)]
        accepted = np.vstack([accepted, candidates[idx]])
        all_pos.append(candidates[idx])
        all_nrm.append(normals[idx])
        all_layer.append(np.full(len(idx), k))
        all_vec.append(np.zeros((len(idx), 3)))
        all_off.append(np.zeros((len(idx), 3)))
    positions = np.concatenate(all_pos)
    return BodyParticles(positions=positions, normals=np.concatenate(all_nrm), layer=np.concatenate(all_layer),
                         surface_vector=np.concatenate(all_vec), surface_offset=np.concatenate(all_off), dx=float(dx))
