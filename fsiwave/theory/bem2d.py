"""Two-dimensional linear potential-flow reference for a floating section in finite depth (Rankine panels).

Problem (SI units, x along the channel, y up, still water y = 0, flat bottom y = -h, time factor e^{-iωt}):
the velocity potential Φ = Re(φ e^{-iωt}) of the fluid around a section oscillating with small amplitude,
or held in an incident wave, satisfies Laplace's equation with

* free surface y = 0:   ∂φ/∂y = K φ,  K = ω²/g;
* bottom y = -h:        ∂φ/∂n = 0;
* body surface:         ∂φ/∂n = n_j (radiation, unit velocity in mode j) or -∂φ_I/∂n (diffraction);
* truncation walls x = x_L, x_R (several depths from the body): ∂φ/∂n = ik φ (outgoing propagating mode;
  the evanescent modes have decayed there, which :func:`section_rao` lets you check via ``truncation``).

Green's second identity with the Rankine source G = ln(r)/(2π) on the closed boundary of the truncated
fluid domain, discretised with straight constant-potential panels and midpoint collocation (integrals of
G and ∂G/∂n over each panel in closed form), gives a dense complex linear system for φ on all panels:

    ½ φ_i - Σ_j φ_j ∫_j ∂G/∂n ds + Σ_j (∂φ/∂n)_j ∫_j G ds = 0.

Modes and signs: j = 0 surge (x), 1 heave (y), 2 pitch = rotation θ about the z axis through the centre of
gravity, positive counter-clockwise in the (x, y) plane (the +x end rises).  Normals n point out of the
fluid (into the body); the generalised normal of pitch is n_2 = -(y - y_G) n_x + (x - x_G) n_y.
Hydrodynamic force in mode i from the pressure p = iωρφ: F_i = iωρ ∫_body φ n_i ds.  Radiation force
F_i = (ω² A_ij + iω B_ij) ξ_j for body displacement Re(ξ_j e^{-iωt}), hence per unit length (2D)
A_ij = ρ Re ∫ φ_j n_i ds and B_ij = ωρ Im ∫ φ_j n_i ds.

Incident wave: η_I = Re(a e^{i(k(x - x_G) - ωt)}), travelling towards +x, crest at the body's centre of
gravity at t = 0; φ_I = -(i g a / ω) cosh k(y + h) / cosh kh e^{ik(x - x_G)}.  Exciting forces, RAOs and
far-field amplitudes are per unit wave amplitude a and their phases are relative to this crest, so
heave RAO → 1 and pitch RAO → ik (wave slope) in the long-wave limit.

Motions of the freely floating section: [-ω²(M + A) - iωB + C] ξ = F_exc with M = diag(m, m, I_G) and the
hydrostatic stiffness C from the section (per unit length): C_11 = ρ g B_wl, C_12 = ρ g ∫_wl (x - x_G) dx,
C_22 = ρ g ∫_wl (x - x_G)² dx + ρ g V (y_B - y_G) (using m = ρ V).

Checks available on the result: damping from the far-field radiated waves (energy flux) against the
pressure integral, the exciting force from the Haskind relation (body integral and far field) against
direct diffraction, and the energy balance |R|² + |T|² = 1 of the fixed-body diffraction problem.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY

__all__ = ["SectionRAO", "PanelMesh", "section_rao", "section_mesh", "hydrostatics", "rectangle", "semicircle",
           "influence_matrices", "solve_boundary_problem"]

MODES = ("surge", "heave", "pitch")


# ---------------------------------------------------------------------------------------------- dispersion

def _wavenumber(omega, depth, g):
    """Propagating wavenumber k (rad/m) of ω² = g k tanh(kh), Newton from the Fenton & McKee guess."""
    omega = np.asarray(omega, dtype=float)
    k_deep = omega ** 2 / g
    y = k_deep * depth
    x = y / np.tanh(y ** 0.75) ** (2.0 / 3.0)
    for _ in range(30):
        t = np.tanh(x)
        step = (x * t - y) / (t + x * (1.0 - t * t))
        x = x - step
        if np.all(np.abs(step) <= 1e-15 * x):
            break
    return x / depth


# -------------------------------------------------------------------------------------------- geometry

def semicircle(radius, n_vertices=181, center_x=0.0):
    """Closed polygon (n, 2) (m) of a half-immersed circular section of ``radius`` (m) centred on the still
    water line at x = ``center_x``, with a flat deck at y = 0.5·radius above water."""
    if not radius > 0:
        raise ValueError(f"radius must be positive (m), got {radius}")
    theta = np.linspace(np.pi, 2 * np.pi, n_vertices)
    arc = np.stack([center_x + radius * np.cos(theta), radius * np.sin(theta)], axis=1)
    deck = np.array([[center_x + radius, 0.5 * radius], [center_x - radius, 0.5 * radius]])
    return np.vstack([arc, deck])


def rectangle(beam, draft, freeboard=None, center_x=0.0):
    """Closed polygon (4, 2) (m) of a rectangular section of ``beam`` (m) and ``draft`` (m) centred on
    x = ``center_x``, extending ``freeboard`` (m, default = draft) above the still water line."""
    if not beam > 0 or not draft > 0:
        raise ValueError(f"beam and draft must be positive (m), got beam={beam}, draft={draft}")
    fb = draft if freeboard is None else freeboard
    hb = 0.5 * beam
    return np.array([[center_x - hb, fb], [center_x - hb, -draft], [center_x + hb, -draft], [center_x + hb, fb]])


def _closed_ccw(polygon):
    poly = np.asarray(polygon, dtype=float)
    if poly.ndim != 2 or poly.shape[1] != 2 or poly.shape[0] < 3:
        raise ValueError(f"polygon must be an (n >= 3, 2) array of (x, y) vertices in m, got shape {poly.shape}")
    if not np.all(np.isfinite(poly)):
        raise ValueError("polygon contains NaN or infinite coordinates")
    if np.allclose(poly[0], poly[-1]):
        poly = poly[:-1]
    x, y = poly[:, 0], poly[:, 1]
    area2 = np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    if abs(area2) == 0:
        raise ValueError("polygon has zero area")
    return poly if area2 > 0 else poly[::-1]


def _wetted_path(polygon):
    """Wetted part of a counter-clockwise section polygon: a polyline from the left waterline point, under
    the body, to the right waterline point (so that reversed it runs along the fluid-domain boundary)."""
    poly = _closed_ccw(polygon)
    n = len(poly)
    y = poly[:, 1]
    if np.all(y < 0):
        raise ValueError("polygon is fully submerged; only surface-piercing sections are supported")
    if np.all(y >= 0):
        raise ValueError("polygon lies entirely above the still water line y = 0")
    # start the walk at a vertex above water so that the wetted run is contiguous
    start = int(np.argmax(y))
    pts = np.roll(poly, -start, axis=0)
    path = []
    entered = exited = False
    for i in range(n):
        p, q = pts[i], pts[(i + 1) % n]
        if p[1] >= 0 > q[1]:
            if entered:
                raise ValueError("polygon crosses the still water line more than twice (one hull only)")
            entered = True
            s = p[1] / (p[1] - q[1])
            path.append(p + s * (q - p))
            path.append(q)
        elif p[1] < 0 and q[1] < 0:
            path.append(q)
        elif p[1] < 0 <= q[1]:
            s = p[1] / (p[1] - q[1])
            path.append(p + s * (q - p))
            exited = True
            break
    if not (entered and exited):
        raise ValueError("could not find two still-water-line crossings of the polygon")
    path = np.array(path)
    path[0, 1] = path[-1, 1] = 0.0
    if path[0, 0] >= path[-1, 0]:
        raise ValueError("the section's waterline points are not ordered left to right; is the polygon valid?")
    return path


def _resample_polyline(path, size, corner_angle_deg=15.0):
    """Nodes along a polyline at spacing <= size (m), keeping vertices where the direction turns by more
    than ``corner_angle_deg`` (corners of rectangles, chines) as nodes."""
    seg = np.diff(path, axis=0)
    keep = np.linalg.norm(seg, axis=1) > 1e-12
    path = np.vstack([path[:1], path[1:][keep]])
    seg = np.diff(path, axis=0)
    ang = np.arctan2(seg[:, 1], seg[:, 0])
    turn = np.abs(np.angle(np.exp(1j * np.diff(ang))))
    corner_idx = [0] + [i + 1 for i in np.nonzero(turn > np.radians(corner_angle_deg))[0]] + [len(path) - 1]
    nodes = [path[:1]]
    for a, b in zip(corner_idx[:-1], corner_idx[1:]):
        piece = path[a:b + 1]
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(piece, axis=0), axis=1))])
        # cluster nodes towards the corners and waterline points, where the flow is singular: panel
        # sizes run from size/3 at the ends of a piece to size in its middle
        n_pan = max(1, int(np.ceil(1.5 * s[-1] / size - 1e-9)))
        t = np.linspace(0.0, 1.0, n_pan + 1)[1:]
        s_new = s[-1] * (t - 0.5 * np.sin(2 * np.pi * t) / (2 * np.pi))
        nodes.append(np.stack([np.interp(s_new, s, piece[:, 0]), np.interp(s_new, s, piece[:, 1])], axis=1))
    return np.vstack(nodes)


def _graded_nodes(a, b, size_a, size_b, size_max, growth):
    """Nodes on the straight segment a→b (m) whose panel size grows geometrically (factor ``growth``)
    from size_a at a and size_b at b up to size_max; returns the nodes excluding a, including b."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    length = float(np.linalg.norm(b - a))
    s = np.linspace(0.0, length, 4001)
    rate = growth - 1.0
    local = np.minimum.reduce([np.full_like(s, size_max), size_a + rate * s, size_b + rate * (length - s)])
    density = 1.0 / local
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(s))])
    n_pan = max(1, int(np.ceil(cum[-1])))
    s_nodes = np.interp(np.linspace(0.0, cum[-1], n_pan + 1), cum, s)[1:]
    s_nodes[-1] = length
    return a[None, :] + s_nodes[:, None] / length * (b - a)[None, :]


@dataclass(frozen=True)
class PanelMesh:
    """Straight panels on the closed boundary of the truncated fluid domain (traversed counter-clockwise).

    ``start``, ``end``, ``mid`` (m, (N, 2)); ``normal`` (unit, out of the fluid); ``length`` (m);
    ``kind`` (N,) with 0 body, 1 free surface, 2 bottom, 3 left truncation, 4 right truncation;
    ``x_left``, ``x_right`` (m) truncation positions; ``depth`` (m).
    """

    start: np.ndarray
    end: np.ndarray
    mid: np.ndarray
    normal: np.ndarray
    length: np.ndarray
    kind: np.ndarray
    x_left: float
    x_right: float
    depth: float

    BODY, FREE_SURFACE, BOTTOM, LEFT, RIGHT = 0, 1, 2, 3, 4

    def count(self, kind):
        """Number of panels of ``kind`` (0 body ... 4 right truncation)."""
        return int(np.sum(self.kind == kind))


def section_mesh(polygon, depth, body_panel_size, far_panel_size, truncation, growth=1.1, x_limits=None):
    """Panel mesh of the fluid domain around a section: body wetted surface at ``body_panel_size`` (m),
    free surface graded from the body size up to ``far_panel_size`` (m), truncation walls ``truncation``
    (m) beyond the waterline points, or at ``x_limits`` = (x_left, x_right) (m) when given, bottom at
    y = -``depth`` (m). The two walls carry mirror-image panels (same heights), so that they can be
    paired for periodic conditions. Raises ValueError on bad geometry."""
    path = _wetted_path(polygon)
    if np.min(path[:, 1]) <= -depth:
        raise ValueError(f"the section's draft ({-np.min(path[:, 1]):.4g} m) reaches the bottom (depth {depth} m)")
    body_nodes = _resample_polyline(path, body_panel_size)[::-1]  # right waterline → left waterline
    x_a, x_b = path[0, 0], path[-1, 0]
    if x_limits is None:
        x_left, x_right = x_a - truncation, x_b + truncation
    else:
        x_left, x_right = float(x_limits[0]), float(x_limits[1])
        if not (x_left < x_a and x_b < x_right):
            raise ValueError(f"the tank [{x_left:.4g}, {x_right:.4g}] m does not contain the section's waterline "
                             f"[{x_a:.4g}, {x_b:.4g}] m")
    gap = depth + np.min(path[:, 1])
    bottom_max = min(far_panel_size * 2.0, max(0.5 * gap, body_panel_size), 0.25 * depth)
    wall_max = min(far_panel_size, 0.25 * depth)
    # small panels where the free surface meets a truncation wall: the constant-panel error there is what
    # reflects outgoing waves (0.6 % at 30 panels per wavelength, 0.2 % with these)
    corner = 0.25 * min(far_panel_size, wall_max)
    bottom_corner = min(wall_max, bottom_max)

    loops = []  # (nodes including the start point, kind)
    p0 = np.array([x_left, -depth])
    p1 = np.array([x_right, -depth])
    p2 = np.array([x_right, 0.0])
    p3 = np.array([x_left, 0.0])
    bottom = np.vstack([p0, _graded_nodes(p0, p1, bottom_corner, bottom_corner, bottom_max, growth)])
    right = np.vstack([p1, _graded_nodes(p1, p2, bottom_corner, corner, wall_max, growth)])
    fs_right = np.vstack([p2, _graded_nodes(p2, body_nodes[0], corner, body_panel_size, far_panel_size, growth)])
    body = body_nodes
    fs_left = np.vstack([body_nodes[-1], _graded_nodes(body_nodes[-1], p3, body_panel_size, corner,
                                                       far_panel_size, growth)])
    left = np.column_stack([np.full(len(right), x_left), right[::-1, 1]])
    for nodes, kind in ((bottom, PanelMesh.BOTTOM), (right, PanelMesh.RIGHT), (fs_right, PanelMesh.FREE_SURFACE),
                        (body, PanelMesh.BODY), (fs_left, PanelMesh.FREE_SURFACE), (left, PanelMesh.LEFT)):
        loops.append((nodes[:-1], nodes[1:], np.full(len(nodes) - 1, kind)))
    start = np.vstack([lp[0] for lp in loops])
    end = np.vstack([lp[1] for lp in loops])
    kind = np.concatenate([lp[2] for lp in loops])
    tangent = end - start
    length = np.linalg.norm(tangent, axis=1)
    tangent = tangent / length[:, None]
    normal = np.stack([tangent[:, 1], -tangent[:, 0]], axis=1)  # right of a counter-clockwise walk: outward
    return PanelMesh(start=start, end=end, mid=0.5 * (start + end), normal=normal, length=length, kind=kind,
                     x_left=float(x_left), x_right=float(x_right), depth=float(depth))


# ------------------------------------------------------------------------------------ influence matrices

def influence_matrices(points, mesh):
    """Closed-form panel integrals for field points ``points`` (m, (P, 2)) over all panels of ``mesh``:
    S_ij = ∫_j ln(r)/(2π) ds (m) and D_ij = ∫_j ∂/∂n_q [ln(r)/(2π)] ds (-), both (P, N).

    In panel coordinates (u along the panel from the field point's foot, η its signed distance along the
    normal) ∫ ln r du = ½u ln(u² + η²) - u + η atan(u/η), and the double layer is minus the angle θ the
    panel subtends, θ = atan2(η L, u₁u₂ + η²); a point on the panel itself gets the principal value 0.
    """
    tx = (mesh.end[:, 0] - mesh.start[:, 0]) / mesh.length
    ty = (mesh.end[:, 1] - mesh.start[:, 1]) / mesh.length
    dx = points[:, 0:1] - mesh.start[None, :, 0]
    dy = points[:, 1:2] - mesh.start[None, :, 1]
    eta = dx * mesh.normal[None, :, 0] + dy * mesh.normal[None, :, 1]
    u1 = -(dx * tx[None, :] + dy * ty[None, :])
    u2 = u1 + mesh.length[None, :]
    eta2 = eta * eta
    theta = np.arctan2(eta * mesh.length[None, :], u1 * u2 + eta2)
    on_panel = (np.abs(eta) <= 1e-12 * mesh.length[None, :]) & (u1 * u2 <= 0)
    theta[on_panel] = 0.0
    tiny = 1e-300
    single = (0.5 * (u2 * np.log(np.maximum(u2 * u2 + eta2, tiny)) - u1 * np.log(np.maximum(u1 * u1 + eta2, tiny)))
              - mesh.length[None, :] + eta * theta) / (2 * np.pi)
    return single, -theta / (2 * np.pi)


# --------------------------------------------------------------------------------------------- results

@dataclass(frozen=True)
class SectionRAO:
    """Frequency-domain results per unit length of a 2D section (modes surge, heave, pitch about G).

    Shapes: (3, 3) / (3,) for a scalar ``omega``, with a leading frequency axis for an array.
    ``added_mass`` per metre of length (kg/m between translations, kg between a translation and pitch,
    kg·m between pitch and pitch), ``damping`` (the same units per second) from the
    pressure integral; ``damping_farfield`` from the energy flux of the radiated waves;
    ``exciting_force`` (N/m per m of wave amplitude; moment N·m/m per m) by direct diffraction;
    ``exciting_force_haskind`` from the Haskind relation on the body; ``exciting_force_farfield`` from the
    radiated wave amplitudes; ``rao`` (m/m, m/m, rad/m) complex motion per unit incident amplitude, phases
    relative to the incident crest at x_G; ``pitch_per_ka`` = rao[2]/k (-); ``reflection``, ``transmission``
    complex far-field coefficients of the fixed section; ``radiated_left``/``radiated_right`` complex
    far-field wave amplitudes (m per m/s of body velocity, referred to x_G); ``k`` (rad/m) and
    ``wavelength`` (m) of the incident wave; ``k_radiated`` (rad/m) of the body's own waves (finite
    depth); ``stiffness`` (3, 3) and ``mass_matrix`` (3, 3); ``meshes`` (the panel mesh used, one per
    frequency for an array ``omega``).
    """

    omega: np.ndarray | float
    k: np.ndarray | float
    k_radiated: np.ndarray | float
    wavelength: np.ndarray | float
    added_mass: np.ndarray
    damping: np.ndarray
    damping_farfield: np.ndarray
    exciting_force: np.ndarray
    exciting_force_haskind: np.ndarray
    exciting_force_farfield: np.ndarray
    rao: np.ndarray
    pitch_per_ka: np.ndarray | complex
    reflection: np.ndarray | complex
    transmission: np.ndarray | complex
    radiated_left: np.ndarray
    radiated_right: np.ndarray
    stiffness: np.ndarray
    mass_matrix: np.ndarray
    meshes: PanelMesh | tuple

    @property
    def panel_count(self):
        """Number of panels of the mesh used at each frequency."""
        if isinstance(self.meshes, PanelMesh):
            return len(self.meshes.length)
        return np.array([len(m.length) for m in self.meshes])

    @property
    def heave_rao(self):
        """|heave| / a (-)."""
        return np.abs(self.rao[..., 1])

    @property
    def pitch_rao_per_ka(self):
        """|pitch| / (k a) (-)."""
        return np.abs(self.pitch_per_ka)


def hydrostatics(polygon, cog, rho=WATER_DENSITY, g=GRAVITY):
    """Hydrostatic data of a section at rest (per unit length): dict with ``area`` (m², displaced),
    ``centre_of_buoyancy`` (m, (2,)), ``waterline`` (x_left, x_right) (m) and ``stiffness`` (3, 3) in modes
    (surge, heave, pitch about ``cog``): N/m², N/m, N·m/m per rad as appropriate."""
    path = _wetted_path(polygon)
    cx, cy = float(cog[0]), float(cog[1])
    closed = np.vstack([path, path[:1]])  # close along the waterline
    x, y = closed[:, 0], closed[:, 1]
    cross = x[:-1] * y[1:] - x[1:] * y[:-1]
    area_signed = 0.5 * np.sum(cross)
    xb = np.sum((x[:-1] + x[1:]) * cross) / (6 * area_signed)
    yb = np.sum((y[:-1] + y[1:]) * cross) / (6 * area_signed)
    area = abs(area_signed)
    x_a, x_b = path[0, 0], path[-1, 0]
    beam = x_b - x_a
    first = 0.5 * ((x_b - cx) ** 2 - (x_a - cx) ** 2)
    second = ((x_b - cx) ** 3 - (x_a - cx) ** 3) / 3.0
    c = np.zeros((3, 3))
    c[1, 1] = rho * g * beam
    c[1, 2] = c[2, 1] = rho * g * first
    c[2, 2] = rho * g * second + rho * g * area * (yb - cy)
    return {"area": area, "centre_of_buoyancy": np.array([xb, yb]), "waterline": (x_a, x_b), "stiffness": c}


def _check_positive(name, value):
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be positive and finite, got {value}")


def section_rao(polygon, omega, depth, mass, cog, inertia_pitch, rho=WATER_DENSITY, g=GRAVITY, panel_size=None,
                panels_per_wavelength=60, truncation=None, growth=1.1, mesh_band=1.5, dofs=MODES,
                springs=None, incident="airy", tank_length=None) -> SectionRAO:
    """Linear frequency-domain hydrodynamics and RAOs of a freely floating 2D section in finite depth.

    ``polygon`` (m, (n, 2), closed, tank axes, still water y = 0), ``omega`` (rad/s, scalar or array),
    ``depth`` (m), ``mass`` (kg per m of length, should equal ρ × displaced area), ``cog`` (x_G, y_G) (m),
    ``inertia_pitch`` (kg·m²/m about G), ``rho`` (kg/m³), ``g`` (m/s²); ``panel_size`` (m, body panels;
    default the smaller of wetted length / 48 and shortest wavelength / panels_per_wavelength);
    ``panels_per_wavelength`` on the free surface far from the body;
    ``truncation`` (m, distance of the radiation boundaries from the waterline points, default
    max(4·depth, shortest wavelength)); frequencies whose wavenumbers lie within a factor ``mesh_band``
    share one mesh sized for the shortest of them. ``dofs``: the free modes (subset of "surge", "heave",
    "pitch"; the others are held, RAO 0); ``springs``: {mode: stiffness} of linear moorings about the rest
    position (N/m per m for translations, N·m/rad per m for pitch), added to the hydrostatic
    stiffness. ``incident``: "airy" (the finite-depth wave over a rigid bottom) or "deep" (the pedal
    wavemaker design: the deep-water wave φ_I ∝ e^{ky}, k = ω²/g, sustained by the prescribed bottom
    motion, while the body's radiated and scattered waves see a rigid bottom at ``depth``; the Haskind
    variants are then NaN and |R|²+|T|² need not be 1). ``tank_length`` (m): instead of radiation
    boundaries, a periodic tank of this length centred on x_G (a pedal tank); it must hold a whole
    number of incident wavelengths. No energy leaves a periodic tank, so the radiation damping vanishes
    and the motions resonate at the tank's sloshing frequencies (far-field fields are NaN). Returns
    :class:`SectionRAO`
    (see the module docstring for conventions). Raises ValueError naming a bad argument.
    """
    scalar = np.ndim(omega) == 0
    if incident not in ("airy", "deep"):
        raise ValueError(f"incident must be 'airy' or 'deep', got {incident!r}")
    deep_incident = incident == "deep"
    periodic = tank_length is not None
    if periodic:
        _check_positive("tank_length", tank_length)
    omegas = np.atleast_1d(np.asarray(omega, dtype=float))
    if omegas.ndim != 1 or not np.all(np.isfinite(omegas)) or np.any(omegas <= 0):
        raise ValueError(f"omega must be positive finite angular frequencies (rad/s), got {omega}")
    for name, value in (("depth", depth), ("mass", mass), ("inertia_pitch", inertia_pitch), ("rho", rho),
                        ("g", g), ("panels_per_wavelength", panels_per_wavelength), ("growth", growth)):
        _check_positive(name, value)
    if growth < 1.0:
        raise ValueError(f"growth must be >= 1, got {growth}")
    cog = np.asarray(cog, dtype=float)
    if cog.shape != (2,) or not np.all(np.isfinite(cog)):
        raise ValueError(f"cog must be the (x, y) centre of gravity in m, got {cog}")
    hydro = hydrostatics(polygon, cog, rho, g)
    displaced = rho * hydro["area"]
    if abs(mass - displaced) > 0.01 * displaced:
        warnings.warn(f"mass {mass:.6g} kg/m differs from the displaced mass {displaced:.6g} kg/m by more than "
                      "1 %: the section is not in equilibrium at this draft", stacklevel=2)
    beam = hydro["waterline"][1] - hydro["waterline"][0]
    if abs(hydro["centre_of_buoyancy"][0] - cog[0]) > 1e-3 * beam:
        warnings.warn("the centre of gravity is not above the centre of buoyancy: the section would trim",
                      stacklevel=2)

    ks = _wavenumber(omegas, depth, g)
    if periodic:
        n_waves = (omegas ** 2 / g if deep_incident else ks) * tank_length / (2 * np.pi)
        off = np.abs(n_waves - np.round(n_waves))
        if np.any(off > 1e-4 * np.maximum(n_waves, 1.0)) or np.any(np.round(n_waves) < 1):
            raise ValueError(f"tank_length {tank_length:.6g} m must hold a whole number of incident wavelengths; "
                             f"it holds {np.round(n_waves, 4).tolist()}")
        n_free = ks * tank_length / (2 * np.pi)
        if np.any(np.abs(n_free - np.round(n_free)) < 0.01):
            warnings.warn("the body's own waves fit the periodic tank within 1 % of a whole number of wavelengths "
                          "(a sloshing resonance of the empty tank): the lossless response is near-resonant and "
                          "very sensitive", stacklevel=2)
    path = _wetted_path(polygon)
    wetted_length = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    if panel_size is not None:
        _check_positive("panel_size", panel_size)
    if truncation is not None:
        _check_positive("truncation", truncation)
    if not mesh_band > 1.0:
        raise ValueError(f"mesh_band must be > 1, got {mesh_band}")

    mass_matrix = np.diag([mass, mass, inertia_pitch]).astype(float)
    stiffness = hydro["stiffness"].copy()
    free = []
    for dof in dofs:
        if dof not in MODES:
            raise ValueError(f"dofs: unknown mode {dof!r} (known: {', '.join(MODES)})")
        free.append(MODES.index(dof))
    free = sorted(set(free))
    for dof, value in (springs or {}).items():
        if dof not in MODES:
            raise ValueError(f"springs: unknown mode {dof!r} (known: {', '.join(MODES)})")
        if not np.isfinite(value) or value < 0:
            raise ValueError(f"springs.{dof}: stiffness must be finite and >= 0, got {value}")
        stiffness[MODES.index(dof), MODES.index(dof)] += float(value)
    n_w = omegas.size
    out = {name: np.zeros((n_w, 3, 3)) for name in ("added_mass", "damping", "damping_farfield")}
    for name in ("exciting_force", "exciting_force_haskind", "exciting_force_farfield", "rao", "radiated_left",
                 "radiated_right"):
        out[name] = np.zeros((n_w, 3), dtype=complex)
    refl = np.zeros(n_w, dtype=complex)
    trans = np.zeros(n_w, dtype=complex)
    meshes = [None] * n_w

    # frequencies whose wavenumbers lie within a factor mesh_band share a mesh sized for the shortest wave
    todo = list(np.argsort(-ks))
    while todo:
        k_top = ks[todo[0]]
        band = [i for i in todo if ks[i] * mesh_band >= k_top]
        todo = [i for i in todo if i not in band]
        lam_min = 2 * np.pi / k_top
        body_size = (min(wetted_length / 48, lam_min / panels_per_wavelength) if panel_size is None
                     else float(panel_size))
        far_size = max(lam_min / panels_per_wavelength, body_size)
        trunc = max(4.0 * depth, lam_min) if truncation is None else float(truncation)
        x_limits = (cog[0] - 0.5 * tank_length, cog[0] + 0.5 * tank_length) if periodic else None
        mesh = section_mesh(polygon, depth, body_size, far_size, trunc, growth, x_limits=x_limits)
        solved = _solve_band(mesh, omegas[band], ks[band], depth, cog, rho, g, deep_incident, periodic)
        for j, iw in enumerate(band):
            meshes[iw] = mesh
            for name, value in solved.items():
                if name in out:
                    out[name][iw] = value[j]
            refl[iw] = solved["reflection"][j]
            trans[iw] = solved["transmission"][j]
            w = omegas[iw]
            impedance = -w * w * (mass_matrix + out["added_mass"][iw]) - 1j * w * out["damping"][iw] + stiffness
            if free:
                sub = np.ix_(free, free)
                out["rao"][iw, free] = np.linalg.solve(impedance[sub], out["exciting_force"][iw, free])

    k_incident = omegas ** 2 / g if deep_incident else ks
    pitch_per_ka = out["rao"][:, 2] / k_incident

    def pick(a):
        return a[0] if scalar else a

    return SectionRAO(
        omega=pick(omegas), k=pick(k_incident), wavelength=pick(2 * np.pi / k_incident), k_radiated=pick(ks),
        added_mass=pick(out["added_mass"]), damping=pick(out["damping"]),
        damping_farfield=pick(out["damping_farfield"]), exciting_force=pick(out["exciting_force"]),
        exciting_force_haskind=pick(out["exciting_force_haskind"]),
        exciting_force_farfield=pick(out["exciting_force_farfield"]), rao=pick(out["rao"]),
        pitch_per_ka=pick(pitch_per_ka), reflection=pick(refl), transmission=pick(trans),
        radiated_left=pick(out["radiated_left"]), radiated_right=pick(out["radiated_right"]),
        stiffness=stiffness, mass_matrix=mass_matrix,
        meshes=meshes[0] if scalar else tuple(meshes))


def solve_boundary_problem(mesh, single, double, robin, flux, periodic=False):
    """Potential φ (N, m) on the panels of ``mesh`` of a harmonic function with ∂φ/∂n = robin·φ + flux
    on every panel: ``robin`` (N,) (1/m; K on the free surface, ik on radiation walls, 0 elsewhere),
    ``flux`` (N, m) (prescribed normal velocities, m columns of right-hand sides); ``single``/``double``
    from :func:`influence_matrices` at the panel midpoints. With ``periodic`` the left and right wall
    panels at equal heights are paired instead (equal φ, opposite ∂φ/∂n, i.e. continuous ∂φ/∂x) and
    ``robin``/``flux`` on the walls are ignored."""
    n = len(mesh.length)
    robin = np.asarray(robin, dtype=complex)
    flux = np.asarray(flux, dtype=complex)
    if not periodic:
        return np.linalg.solve(0.5 * np.eye(n) - double + single * robin[None, :], -single @ flux)
    left_idx = np.nonzero(mesh.kind == PanelMesh.LEFT)[0]
    right_idx = np.nonzero(mesh.kind == PanelMesh.RIGHT)[0]
    if left_idx.size != right_idx.size or not np.allclose(mesh.mid[left_idx, 1], mesh.mid[right_idx[::-1], 1]):
        raise ValueError("periodic conditions need mirror-image wall panels (build the mesh with section_mesh)")
    walls = np.concatenate([left_idx, right_idx])
    robin = robin.copy()
    flux = flux.copy()
    robin[walls] = 0.0
    flux[walls] = 0.0
    # unknowns: φ on every panel except the left wall's (a left panel copies its right partner), then
    # ∂φ/∂n on the right wall (the left partner takes the opposite value)
    kept = np.setdiff1d(np.arange(n), left_idx)
    column = np.full(n, -1)
    column[kept] = np.arange(kept.size)
    column[left_idx] = column[right_idx[::-1]]
    copy = np.zeros((n, kept.size))
    copy[np.arange(n), column] = 1.0
    wall_flux = np.zeros((n, right_idx.size))
    wall_flux[right_idx, np.arange(right_idx.size)] = 1.0
    wall_flux[left_idx, np.arange(right_idx.size)[::-1]] = -1.0
    matrix = np.hstack([(0.5 * np.eye(n) - double + single * robin[None, :]) @ copy, single @ wall_flux])
    solution = np.linalg.solve(matrix, -single @ flux)
    return copy @ solution[:kept.size]


def _solve_band(mesh, omegas, ks, depth, cog, rho, g, deep_incident=False, periodic=False):
    """Radiation (3 modes) and diffraction on one mesh for several frequencies (rad/s) and wavenumbers."""
    single, double = influence_matrices(mesh.mid, mesh)
    body = mesh.kind == PanelMesh.BODY
    fs = mesh.kind == PanelMesh.FREE_SURFACE
    walls = (mesh.kind == PanelMesh.LEFT) | (mesh.kind == PanelMesh.RIGHT)
    nb = mesh.normal[body]
    mb = mesh.mid[body]
    lb = mesh.length[body]
    gen_normal = np.stack([nb[:, 0], nb[:, 1], -(mb[:, 1] - cog[1]) * nb[:, 0] + (mb[:, 0] - cog[0]) * nb[:, 1]],
                          axis=1)  # (n_body, 3)

    n_w = omegas.size
    out = {name: np.zeros((n_w, 3, 3)) for name in ("added_mass", "damping", "damping_farfield")}
    for name in ("exciting_force", "exciting_force_haskind", "exciting_force_farfield", "radiated_left",
                 "radiated_right"):
        out[name] = np.zeros((n_w, 3), dtype=complex)
    out["reflection"] = np.zeros(n_w, dtype=complex)
    out["transmission"] = np.zeros(n_w, dtype=complex)

    left_idx = np.nonzero(mesh.kind == PanelMesh.LEFT)[0]
    right_idx = np.nonzero(mesh.kind == PanelMesh.RIGHT)[0]
    for iw, (w, k) in enumerate(zip(omegas, ks)):
        big_k = w * w / g
        beta = np.zeros(len(mesh.length), dtype=complex)
        beta[fs] = big_k
        beta[walls] = 1j * k
        # incident wave of unit amplitude, crest at x_G at t = 0
        amp_phi = -1j * g / w
        cosh_kh = np.cosh(k * depth)
        if deep_incident:
            # the pedal-wavemaker design: the deep-water wave, sustained by the driven bottom
            k_inc = big_k
            phi_inc = amp_phi * np.exp(k_inc * mb[:, 1]) * np.exp(1j * k_inc * (mb[:, 0] - cog[0]))
            grad_inc = np.stack([1j * k_inc * phi_inc, k_inc * phi_inc], axis=1)
        else:
            phase = np.exp(1j * k * (mb[:, 0] - cog[0]))
            phi_inc = amp_phi * np.cosh(k * (mb[:, 1] + depth)) / cosh_kh * phase
            grad_inc = np.stack([1j * k * phi_inc,
                                 amp_phi * k * np.sinh(k * (mb[:, 1] + depth)) / cosh_kh * phase], axis=1)
        dn_inc = np.sum(grad_inc * nb, axis=1)
        rhs_flux = np.zeros((len(mesh.length), 4), dtype=complex)
        rhs_flux[body, :3] = gen_normal
        rhs_flux[body, 3] = -dn_inc
        phi = solve_boundary_problem(mesh, single, double, beta, rhs_flux, periodic)  # (N, 4)
        phi_rad = phi[body, :3]
        phi_sca = phi[body, 3]

        integral = np.einsum("bi,bj,b->ij", gen_normal, phi_rad, lb)  # ∫ φ_j n_i ds
        out["added_mass"][iw] = rho * integral.real
        out["damping"][iw] = w * rho * integral.imag
        out["exciting_force"][iw] = 1j * w * rho * np.einsum("bi,b->i", gen_normal, (phi_inc + phi_sca) * lb)
        out["exciting_force_haskind"][iw] = 1j * w * rho * np.einsum(
            "b,bi->i", lb, phi_inc[:, None] * gen_normal - phi_rad * dn_inc[:, None])
        if deep_incident:  # the incident wave does not meet the rigid-bottom condition: no Haskind relation
            out["exciting_force_haskind"][iw] = np.nan

        # far field: project the wall potential on the propagating mode Z0 = cosh k(y+h)/cosh kh
        norm_z0 = (2 * k * depth + np.sinh(2 * k * depth)) / (4 * k * cosh_kh ** 2)

        def mode_amplitude(idx, values):
            y0 = np.minimum(mesh.start[idx, 1], mesh.end[idx, 1])
            y1 = np.maximum(mesh.start[idx, 1], mesh.end[idx, 1])
            weight = (np.sinh(k * (y1 + depth)) - np.sinh(k * (y0 + depth))) / (k * cosh_kh)
            return weight @ values / norm_z0

        a_left = mode_amplitude(left_idx, phi[left_idx])    # φ ≈ a_left Z0 e^{-ik(x - x_L)}
        a_right = mode_amplitude(right_idx, phi[right_idx])  # φ ≈ a_right Z0 e^{+ik(x - x_R)}
        # potentials referred to x_G, converted to elevation per unit body velocity: η = (iω/g) φ
        pot_left = a_left[:3] * np.exp(-1j * k * (cog[0] - mesh.x_left))
        pot_right = a_right[:3] * np.exp(1j * k * (cog[0] - mesh.x_right))
        out["radiated_left"][iw] = 1j * w / g * pot_left
        out["radiated_right"][iw] = 1j * w / g * pot_right
        energy = rho * w * w * _group_speed(w, k, depth) / g
        out["damping_farfield"][iw] = energy * (np.outer(pot_right, pot_right.conj()) +
                                                np.outer(pot_left, pot_left.conj())).real.T
        # Haskind in the far field: X_i = 2ωρk (-ig/ω) e^{ik(x_L - x_G)} a_left,i ∫Z0² (unit amplitude)
        out["exciting_force_farfield"][iw] = (2 * w * rho * k * amp_phi * norm_z0 *
                                              np.exp(1j * k * (mesh.x_left - cog[0])) * a_left[:3])
        if deep_incident:
            out["exciting_force_farfield"][iw] = np.nan
        # scattered wave amplitudes → reflection and transmission of the fixed section
        sca_left = 1j * w / g * a_left[3] * np.exp(-1j * k * (cog[0] - mesh.x_left))
        sca_right = 1j * w / g * a_right[3] * np.exp(1j * k * (cog[0] - mesh.x_right))
        out["reflection"][iw] = sca_left
        out["transmission"][iw] = 1.0 + sca_right
        if periodic:  # no far field in a closed periodic tank
            for name in ("damping_farfield", "exciting_force_farfield", "radiated_left", "radiated_right",
                         "reflection", "transmission"):
                out[name][iw] = np.nan

    return out


def _group_speed(omega, k, depth):
    kh2 = 2 * k * depth
    return 0.5 * omega / k * (1.0 + kh2 / np.sinh(kh2))
