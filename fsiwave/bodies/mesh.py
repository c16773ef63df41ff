"""Loading and validating hull meshes (STL, OBJ, PLY, ...) with trimesh.

A hull must be a closed, consistently wound, non-self-intersecting triangle
surface enclosing a positive volume; anything else makes the hydrostatics and
the particle filling meaningless, so it is rejected with the defect named.
Meshes are expected in tank axes (x along, y up, z across), metres unless a
``scale`` is given.
"""

from __future__ import annotations

import pathlib

import numpy as np
import trimesh
from scipy.spatial import cKDTree

MESH_SUFFIXES = (".stl", ".obj", ".ply", ".off", ".glb", ".gltf")


def load_mesh(source, scale: float = 1.0, argument: str = "mesh") -> trimesh.Trimesh:
    """Load a hull surface from a file path (or accept a ``trimesh.Trimesh``) and validate it.

    ``scale`` multiplies the coordinates (e.g. 0.001 for a file in millimetres).
    Raises ``ValueError`` naming ``argument`` when the file is missing, cannot be
    read, or the surface is not a valid closed hull (see ``validate_mesh``).
    Returns a new mesh whose inside-out winding, if any, has been corrected.
    """
    if isinstance(source, trimesh.Trimesh):
        mesh = source.copy()
    else:
        path = pathlib.Path(source)
        if not path.is_file():
            raise ValueError(f"{argument}: mesh file not found: {path}")
        if path.suffix.lower() not in MESH_SUFFIXES:
            raise ValueError(f"{argument}: unsupported mesh format {path.suffix!r} (use one of {', '.join(MESH_SUFFIXES)})")
        try:
            loaded = trimesh.load(str(path), force="mesh", process=True)
        except Exception as exc:  # trimesh raises many types for unreadable files
            raise ValueError(f"{argument}: cannot read mesh file {path}: {exc}") from exc
        if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
            raise ValueError(f"{argument}: mesh file {path} contains no triangles")
        mesh = loaded
    if not (isinstance(scale, (int, float)) and scale > 0 and np.isfinite(scale)):
        raise ValueError(f"scale: must be a positive number, got {scale!r}")
    if scale != 1.0:
        mesh.apply_scale(scale)
    mesh.merge_vertices()
    validate_mesh(mesh, argument)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def validate_mesh(mesh: trimesh.Trimesh, argument: str = "mesh") -> None:
    """Raise ``ValueError`` (message starting with ``argument``) if ``mesh`` is not a valid hull.

    Checks, in order: finite coordinates, no degenerate (zero-area) faces, closed
    surface (every edge shared by exactly two faces; the number of open and
    over-shared edges is reported), consistent winding, non-zero enclosed volume,
    and no self-intersection (two faces that share no vertex and cross each other).
    """
    if not np.all(np.isfinite(mesh.vertices)):
        raise ValueError(f"{argument}: mesh has non-finite vertex coordinates")
    areas = mesh.area_faces
    scale = float(np.max(mesh.extents))
    degenerate = int(np.sum(areas <= 1e-14 * scale * scale))
    if degenerate:
        raise ValueError(f"{argument}: mesh has {degenerate} degenerate (zero-area) faces")
    edges = mesh.edges_sorted
    _, counts = np.unique(edges, axis=0, return_counts=True)
    open_edges = int(np.sum(counts == 1))
    shared_edges = int(np.sum(counts > 2))
    if open_edges or shared_edges:
        raise ValueError(
            f"{argument}: mesh is not watertight: {open_edges} open (boundary) edges and {shared_edges} edges "
            f"shared by more than two faces; a hull must be a closed surface")
    if not mesh.is_winding_consistent:
        raise ValueError(f"{argument}: mesh faces are not consistently wound (mixed normal orientation)")
    if abs(mesh.volume) <= 1e-12 * scale ** 3:
        raise ValueError(f"{argument}: mesh encloses no volume")
    crossings = count_self_intersections(mesh)
    if crossings:
        raise ValueError(f"{argument}: mesh is self-intersecting: {crossings} pairs of faces cross each other")


def count_self_intersections(mesh: trimesh.Trimesh, max_pairs: int = 5_000_000) -> int:
    """Number of face pairs that share no vertex and whose interiors cross (an edge of one pierces the other).

    Broad phase: faces whose centroids are closer than the sum of their
    circumscribing radii (k-d tree); narrow phase: Möller–Trumbore
    segment/triangle tests with a small relative tolerance, so faces that merely
    touch along an edge or at a vertex are not counted.
    """
    tri = mesh.triangles
    centroids = tri.mean(axis=1)
    radii = np.max(np.linalg.norm(tri - centroids[:, None, :], axis=2), axis=1)
    tree = cKDTree(centroids)
    pairs = tree.query_pairs(r=2.0 * float(radii.max()), output_type="ndarray")
    if len(pairs) == 0:
        return 0
    if len(pairs) > max_pairs:
        raise ValueError(f"mesh: too many candidate face pairs ({len(pairs)}) for the self-intersection check; "
                         "use a mesh with fewer, more uniform triangles")
    d = np.linalg.norm(centroids[pairs[:, 0]] - centroids[pairs[:, 1]], axis=1)
    pairs = pairs[d <= radii[pairs[:, 0]] + radii[pairs[:, 1]]]
    faces = mesh.faces
    share = np.zeros(len(pairs), dtype=bool)
    for a in range(3):
        for b in range(3):
            share |= faces[pairs[:, 0], a] == faces[pairs[:, 1], b]
    pairs = pairs[~share]
    if len(pairs) == 0:
        return 0
    hit = np.zeros(len(pairs), dtype=bool)
    for first, second in ((0, 1), (1, 0)):
        t_a = tri[pairs[:, first]]
        t_b = tri[pairs[:, second]]
        for k in range(3):
            hit |= _segment_hits_triangle(t_a[:, k], t_a[:, (k + 1) % 3], t_b)
    return int(hit.sum())


def _segment_hits_triangle(p0, p1, triangles, tol=1e-9):
    """Vectorised Möller–Trumbore test: does segment p0-p1 cross the interior of each triangle."""
    direction = p1 - p0
    e1 = triangles[:, 1] - triangles[:, 0]
    e2 = triangles[:, 2] - triangles[:, 0]
    pvec = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, pvec)
    scale = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1) * np.linalg.norm(direction, axis=1)
    ok = np.abs(det) > 1e-12 * scale
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    tvec = p0 - triangles[:, 0]
    u = np.einsum("ij,ij->i", tvec, pvec) * inv
    qvec = np.cross(tvec, e1)
    v = np.einsum("ij,ij->i", direction, qvec) * inv
    t = np.einsum("ij,ij->i", e2, qvec) * inv
    return ok & (u > tol) & (v > tol) & (u + v < 1 - tol) & (t > tol) & (t < 1 - tol)
