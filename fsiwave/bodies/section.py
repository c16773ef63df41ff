"""2D bodies: the section of a hull mesh in a plane, as a simple polygon.

A 2D scene is the x-y plane of the tank; its body is the section of the hull
in the centreplane z = 0 (head seas: the profile of the hull, per metre of
breadth).  ``hull_section(mesh, axis="x")`` gives instead the transverse
section at x = ``at`` mapped so that the hull's z becomes the 2D x (beam seas).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .hydrostatics import polygon_area


def hull_section(mesh: trimesh.Trimesh, axis: str = "z", at: float = 0.0) -> np.ndarray:
    """Counter-clockwise polygon (n, 2) of the section of a closed mesh by the plane {axis} = ``at``, metres.

    ``axis="z"``: centreplane profile, 2D (x, y) = mesh (x, y).  ``axis="x"``:
    transverse section, 2D (x, y) = mesh (z, y).  Meshes built with vertices on
    the plane (a knife-edge stem or keel on the centreplane) are cut a hair
    (1e-9 of the size) off the plane so that every cut crosses faces.  Raises
    ``ValueError`` naming ``axis``/``at`` when the plane misses the body or cuts
    it into several pieces.
    """
    if axis not in ("x", "z"):
        raise ValueError(f"axis: must be 'x' (transverse section) or 'z' (centreplane profile), got {axis!r}")
    k = {"x": 0, "z": 2}[axis]
    normal = np.zeros(3)
    normal[k] = 1.0
    size = float(np.max(mesh.extents))
    offset = float(at)
    if np.any(np.abs(mesh.vertices[:, k] - offset) < 1e-10 * size):
        offset += 1e-9 * size
    origin = np.zeros(3)
    origin[k] = offset
    segments = trimesh.intersections.mesh_plane(mesh, normal, origin)
    if len(segments) == 0:
        raise ValueError(f"at: the plane {axis} = {at} does not cut the hull (extent {mesh.bounds[:, k].tolist()})")
    columns = [0, 1] if axis == "z" else [2, 1]
    loops = _chain(segments[:, :, columns], tol=1e-11 * size)
    if len(loops) != 1:
        raise ValueError(f"at: the plane {axis} = {at} cuts the hull into {len(loops)} separate pieces; "
                         "a 2D body must be one simple polygon")
    polygon = _simplify(loops[0], tol=2e-8 * size)
    if polygon_area(polygon) < 0:
        polygon = polygon[::-1]
    return polygon


def _chain(segments: np.ndarray, tol: float) -> list[np.ndarray]:
    """Join unordered 2D segments (m, 2, 2) into closed loops by matching end points within ``tol``."""
    points = segments.reshape(-1, 2)
    keys = np.round(points / max(tol, 1e-300) / 10.0).astype(np.int64)
    _, flat_node = np.unique(keys, axis=0, return_inverse=True)
    flat_node = flat_node.ravel()
    coords = np.zeros((flat_node.max() + 1, 2))
    coords[flat_node] = points
    node = flat_node.reshape(-1, 2)
    node = node[node[:, 0] != node[:, 1]]
    neighbours: dict[int, list[int]] = {}
    for a, b in node:
        neighbours.setdefault(int(a), []).append(int(b))
        neighbours.setdefault(int(b), []).append(int(a))
    if any(len(v) != 2 for v in neighbours.values()):
        raise ValueError("mesh: the section is not a set of closed curves (the mesh is not watertight there)")
    loops = []
    unvisited = set(neighbours)
    while unvisited:
        start = unvisited.pop()
        loop = [start]
        previous, current = start, neighbours[start][0]
        while current != start:
            loop.append(current)
            unvisited.discard(current)
            a, b = neighbours[current]
            previous, current = current, (b if a == previous else a)
        loops.append(coords[loop])
    return loops


def _simplify(polygon: np.ndarray, tol: float) -> np.ndarray:
    """Drop repeated and collinear vertices of a closed polygon."""
    keep = polygon
    changed = True
    while changed and len(keep) > 3:
        prev = np.roll(keep, 1, axis=0)
        nxt = np.roll(keep, -1, axis=0)
        cross = (keep[:, 0] - prev[:, 0]) * (nxt[:, 1] - prev[:, 1]) - (keep[:, 1] - prev[:, 1]) * (nxt[:, 0] - prev[:, 0])
        span = np.linalg.norm(nxt - prev, axis=1)
        redundant = np.abs(cross) <= tol * np.maximum(span, tol)
        if not np.any(redundant):
            break
        # remove every other redundant vertex per pass so neighbours stay meaningful
        idx = np.flatnonzero(redundant)
        drop = idx[::2]
        keep = np.delete(keep, drop, axis=0)
    return keep


def validate_polygon(polygon, argument: str = "polygon") -> np.ndarray:
    """Check that ``polygon`` is a simple (non-self-intersecting) polygon (n >= 3, 2) and return it counter-clockwise.

    Raises ``ValueError`` naming ``argument`` with the defect (shape, non-finite
    values, zero area, crossing edges).
    """
    poly = np.asarray(polygon, dtype=float)
    if poly.ndim != 2 or poly.shape[1] != 2 or poly.shape[0] < 3:
        raise ValueError(f"{argument}: expected an (n >= 3, 2) array of vertices, got shape {poly.shape}")
    if not np.all(np.isfinite(poly)):
        raise ValueError(f"{argument}: polygon has non-finite coordinates")
    if np.allclose(poly[0], poly[-1]):
        poly = poly[:-1]
    area = polygon_area(poly)
    size = float(np.max(poly.max(axis=0) - poly.min(axis=0)))
    if abs(area) <= 1e-12 * size * size:
        raise ValueError(f"{argument}: polygon has zero area")
    n = len(poly)
    a = poly
    b = np.roll(poly, -1, axis=0)
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            if _segments_cross(a[i], b[i], a[j], b[j]):
                raise ValueError(f"{argument}: polygon is self-intersecting (edges {i} and {j} cross)")
    return poly if area > 0 else poly[::-1]


def _segments_cross(p1, p2, q1, q2) -> bool:
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    return (d1 * d2 < 0) and (d3 * d4 < 0)
