"""Parametric hull forms as closed triangle meshes in tank axes.

Axis mapping used by every hull of the package (and expected of user meshes):
x along the ship (bow towards +x), y up, z across (port towards +z), metres.
The generated hulls have their keel at y = 0 and midship at x = 0 on the
centreplane z = 0, so a draft d puts the still-water line at y_mesh = d.

The Wigley hull is usually written in its own frame (x along, z down from the
waterline, y across) as y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2).  Mapped to tank
axes with the keel at y = 0, the half-breadth (along z) is

    w(x, y) = (B/2) (1 - (2x/L)^2) (1 - ((T - y)/T)^2),   0 <= y <= T,

and the sides are continued vertically (w independent of y) from the design
waterline up to the deck at y = depth, so the hull is wall-sided where it
meets the water for moderate heave.
"""

from __future__ import annotations

import numpy as np
import trimesh


def box_mesh(length: float, breadth: float, height: float) -> trimesh.Trimesh:
    """Rectangular box barge of ``length`` (x) by ``height`` (y) by ``breadth`` (z), metres.

    The keel (bottom face) lies at y = 0, the box is centred on x = 0, z = 0.
    Twelve triangles; returned watertight with outward normals.
    """
    for name, value in (("length", length), ("breadth", breadth), ("height", height)):
        if not value > 0:
            raise ValueError(f"{name}: must be positive, got {value!r}")
    mesh = trimesh.creation.box(extents=(length, height, breadth))
    mesh.apply_translation((0.0, height / 2.0, 0.0))
    return mesh


def prism_mesh(outline, breadth: float) -> trimesh.Trimesh:
    """Prism of a convex 2D section ``outline`` ((n, 2) points (x, y), metres, in order around it)
    extruded over ``breadth`` (m) across z, centred on z = 0: a long body whose section in the plane z = 0
    is ``outline`` (what a 2D scene sees of a mesh). Watertight with outward normals."""
    pts = np.asarray(outline, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 3:
        raise ValueError(f"outline: expected an (n >= 3, 2) array of points, got shape {pts.shape}")
    if not breadth > 0:
        raise ValueError(f"breadth: must be positive, got {breadth!r}")
    n = len(pts)
    centre = pts.mean(axis=0)
    vertices = np.vstack([np.c_[pts, np.full(n, -0.5 * breadth)], np.c_[pts, np.full(n, 0.5 * breadth)],
                          [[centre[0], centre[1], -0.5 * breadth], [centre[0], centre[1], 0.5 * breadth]]])
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, j, n + j), (i, n + j, n + i), (2 * n, j, i), (2 * n + 1, n + i, n + j)]
    mesh = trimesh.Trimesh(vertices=vertices, faces=np.asarray(faces), process=True)
    mesh.fix_normals()
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def rounded_box_outline(length: float, height: float, bilge_radius: float, arc_points: int = 12) -> np.ndarray:
    """Section (x, y) of a box barge ``length`` x ``height`` (m), keel at y = 0, centred on x = 0, whose
    two bilge corners are quarter circles of ``bilge_radius`` (m), each drawn with ``arc_points`` points;
    counter-clockwise, starting at the starboard (+x) bilge."""
    if not 0 < bilge_radius <= 0.5 * min(length, height):
        raise ValueError(f"bilge_radius: must be in (0, {0.5 * min(length, height):.4g}] m, got {bilge_radius!r}")
    a = np.linspace(-0.5 * np.pi, 0.0, arc_points)
    right = np.c_[0.5 * length - bilge_radius + bilge_radius * np.cos(a), bilge_radius + bilge_radius * np.sin(a)]
    left = np.c_[-right[::-1, 0], right[::-1, 1]]
    return np.vstack([right, [[0.5 * length, height], [-0.5 * length, height]], left])


def _two_sided_hull(x, y, w, closing_rows=("deck",), transom=False) -> trimesh.Trimesh:
    """Close a symmetric hull given its port-side grid ``x, y, w`` of shape (nu+1, nv+1).

    Index i runs from stern (i = 0) to bow (i = nu), j from keel (j = 0) to
    deck (j = nv).  Grid points with w = 0 are shared by the port and the
    starboard side, which makes the mesh watertight without a cap on the
    centreplane.  The deck (j = nv) and, if ``transom``, the stern column
    (i = 0) are closed by strips between the two sides.
    """
    nu1, nv1 = x.shape
    shared = np.isclose(w, 0.0, atol=1e-12 * max(1.0, np.abs(w).max()))
    index = -np.ones((2, nu1, nv1), dtype=np.int64)
    vertices = []
    for side, sign in ((0, 1.0), (1, -1.0)):
        for i in range(nu1):
            for j in range(nv1):
                if side == 1 and shared[i, j]:
                    index[1, i, j] = index[0, i, j]
                    continue
                index[side, i, j] = len(vertices)
                vertices.append((x[i, j], y[i, j], sign * w[i, j]))
    vertices = np.asarray(vertices)

    faces = []

    def add_quad(a, b, c, d, is_shared, flip=False, aft=True):
        # diagonals mirror about midship (aft half a-c, fore half b-d) so a symmetric hull gives a
        # symmetric mesh; a diagonal that would make a triangle lying flat on the centreplane (it
        # would appear on both sides and break the two-faces-per-edge topology) is swapped
        sa, sb, sc, sd = is_shared
        ac_ok = not ((sa and sb and sc) or (sa and sc and sd))
        bd_ok = not ((sa and sb and sd) or (sb and sc and sd))
        use_ac = (aft and ac_ok) or not bd_ok
        if use_ac:
            tris = ((a, b, c), (a, c, d))
        else:
            tris = ((a, b, d), (b, c, d))
        for tri in tris:
            if len(set(tri)) == 3:
                faces.append(tri[::-1] if flip else tri)

    for side in (0, 1):
        for i in range(nu1 - 1):
            for j in range(nv1 - 1):
                corners = ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1))
                ids = [index[side, a, b] for a, b in corners]
                flags = [shared[a, b] for a, b in corners]
                # the starboard side mirrors the port triangulation (same diagonals, reversed winding)
                add_quad(*ids, flags, flip=side == 1, aft=2 * i + 1 < nu1 - 1)
    # deck strip between port and starboard top rows
    j = nv1 - 1
    for i in range(nu1 - 1):
        ids = [index[0, i, j], index[0, i + 1, j], index[1, i + 1, j], index[1, i, j]]
        flags = [shared[i, j], shared[i + 1, j], shared[i + 1, j], shared[i, j]]
        add_quad(*ids, flags, aft=2 * i + 1 < nu1 - 1)
    if transom:
        i = 0
        for j in range(nv1 - 1):
            ids = [index[0, i, j], index[1, i, j], index[1, i, j + 1], index[0, i, j + 1]]
            flags = [shared[i, j], shared[i, j], shared[i, j + 1], shared[i, j + 1]]
            add_quad(*ids, flags)
    mesh = trimesh.Trimesh(vertices=vertices, faces=np.asarray(faces), process=True)
    mesh.fix_normals()
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def wigley_mesh(length: float = 1.0, breadth: float = 0.1, draft: float = 0.0625, depth: float = 0.1,
                n_length: int = 48, n_draft: int = 24, n_freeboard: int = 2) -> trimesh.Trimesh:
    """Wigley hull (parabolic waterlines and sections) as a closed mesh in tank axes, metres.

    Half-breadth w = (B/2)(1 - (2x/L)^2)(1 - ((T - y)/T)^2) for 0 <= y <= T (keel at
    y = 0), wall-sided from the waterline y = T to the deck y = ``depth``.  The
    standard form has L/B = 10 and B/T = 1.6; its displaced volume at the design
    draft is 4LBT/9.  ``n_length`` x ``n_draft`` panels per side below the
    waterline (the panel count sets the volume error, about 1/n_length^2 + 1/(4 n_draft^2)).
    """
    for name, value in (("length", length), ("breadth", breadth), ("draft", draft), ("depth", depth)):
        if not value > 0:
            raise ValueError(f"{name}: must be positive, got {value!r}")
    if depth <= draft:
        raise ValueError(f"depth: must exceed the draft {draft}, got {depth}")
    xs = np.linspace(-length / 2, length / 2, n_length + 1)
    ys = np.concatenate([np.linspace(0.0, draft, n_draft + 1),
                         np.linspace(draft, depth, n_freeboard + 1)[1:]])
    x, y = np.meshgrid(xs, ys, indexing="ij")
    section = np.where(y <= draft, 1.0 - ((draft - y) / draft) ** 2, 1.0)
    w = 0.5 * breadth * (1.0 - (2.0 * x / length) ** 2) * section
    w[0, :] = w[-1, :] = 0.0
    w[:, 0] = 0.0
    return _two_sided_hull(x, y, w)


def ship_mesh(length: float = 1.0, breadth: float = 0.16, draft: float = 0.05, depth: float = 0.1,
              stem_rake_deg: float = 25.0, transom_fraction: float = 0.45, stern_rise: float = 0.02,
              n_length: int = 40, n_height: int = 16) -> trimesh.Trimesh:
    """Simple ship-like hull with a raked stem, a flat transom and a rising run aft, metres.

    The waterline length is ``length`` (stern at x = -L/2, stem foot at the
    waterline at x = +L/2); the stem leans forward above the waterline by
    ``stem_rake_deg``.  Waterlines are parabolic forward of midship and end aft
    in a transom of half-breadth ``transom_fraction`` B/2; sections are U-shaped,
    w ∝ 1 - (1 - s)^4 with s the height above the local keel over the draft.  The
    keel is flat to x = -0.3 L and rises linearly by ``stern_rise`` to the transom.
    """
    for name, value in (("length", length), ("breadth", breadth), ("draft", draft), ("depth", depth)):
        if not value > 0:
            raise ValueError(f"{name}: must be positive, got {value!r}")
    if not 0.0 < transom_fraction < 1.0:
        raise ValueError(f"transom_fraction: must lie in (0, 1), got {transom_fraction}")
    if not 0.0 <= stern_rise < draft:
        raise ValueError(f"stern_rise: must lie in [0, draft), got {stern_rise}")
    u = np.linspace(0.0, 1.0, n_length + 1)
    v = np.linspace(0.0, 1.0, n_height + 1)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    x_stern = -length / 2
    nominal_height = vv * depth
    x_bow = length / 2 + (nominal_height - draft) * np.tan(np.radians(stem_rake_deg))
    x = x_stern + uu * (x_bow - x_stern)
    keel = np.where(x < -0.3 * length, stern_rise * (-0.3 * length - x) / (0.2 * length), 0.0)
    y = keel + vv * (depth - keel)
    fore = np.clip(1.0 - (np.clip(x, 0.0, None) / x_bow) ** 2, 0.0, 1.0)
    aft = 1.0 - (1.0 - transom_fraction) * (np.clip(x, None, 0.0) / (length / 2)) ** 2
    waterline = np.where(x >= 0.0, fore, aft)
    s = np.clip((y - keel) / draft, 0.0, 1.0)
    section = 1.0 - (1.0 - s) ** 4
    w = 0.5 * breadth * waterline * section
    w[-1, :] = 0.0
    w[:, 0] = 0.0
    return _two_sided_hull(x, y, w, transom=True)
