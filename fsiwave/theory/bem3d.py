"""Three-dimensional linear potential-flow reference for a floating hull, solved by Capytaine (optional).

The 3D counterpart of :mod:`fsiwave.theory.bem2d`: radiation and diffraction of a rigid hull in regular
waves over a flat bottom (first-order panel method with the finite-depth free-surface Green function,
Capytaine, Ancellin & Dias 2019, J. Open Source Softw. 4(36), 1341), and the RAOs of the freely floating
hull with the same mass, centre of gravity, inertia, depth and free DOFs as an SPH run. Capytaine is the
optional ``[bem]`` extra (``pip install -e ".[bem]"``); importing this module does not need it, calling
:func:`hull_rao` does.

Axes and modes are the toolkit's tank axes (x along the tank, y up, z across; still water y = 0, bottom
y = -depth), in the order of the body motion columns: surge (x), heave (y), sway (z), roll (about x),
pitch (about z, positive when the +x end rises), yaw (about y), rotations about the centre of gravity G.
Internally the hull is handed to Capytaine in its axes (x, -z, y) (x along, y across, z up), whose pitch
is about -z of the tank, so pitch and sway change sign on the way back. Time factor e^{-iωt}; the
incident wave η = Re(a e^{i(k d·(x - x_G) - ωt)}) travels in the horizontal direction d = (cos ψ, sin ψ)
in the (x, z) plane, ψ = ``heading`` (ψ = 0: towards +x, head seas for a hull along x; a 2D section is a
long prism along z in the same wave, beam seas), crest at G at t = 0 — the phase reference of bem2d.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY

__all__ = ["HullRAO", "hull_rao", "TANK_MODES"]

TANK_MODES = ("surge", "heave", "sway", "roll", "pitch", "yaw")
"""Mode order of every array of :class:`HullRAO` (the body motion columns x, y, z, roll, pitch, yaw)."""
_CAPYTAINE_NAMES = ("Surge", "Heave", "Sway", "Roll", "Pitch", "Yaw")  # of each tank mode
_CAPYTAINE_ORDER = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")  # Capytaine's own, kept for every array
_SIGN = np.array([1.0, 1.0, -1.0, 1.0, -1.0, 1.0])  # tank mode = sign × Capytaine mode
_TO_CAPYTAINE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # (x, y, z) -> (x, -z, y)


@dataclass(frozen=True)
class HullRAO:
    """Frequency-domain results of a floating 3D hull (modes :data:`TANK_MODES`, about G).

    Leading axis: frequency. ``added_mass``, ``damping`` (n_ω, 6, 6) (kg, kg·m, kg·m² and the same per
    second), ``exciting_force`` (n_ω, 6) (N or N·m per m of wave amplitude, phase to the crest at G),
    ``rao`` (n_ω, 6) complex motion per unit wave amplitude (m/m, rad/m; zero for held modes),
    ``stiffness`` and ``mass_matrix`` (6, 6) (hydrostatic, N/m … N·m/rad; kg … kg·m²), ``k`` (rad/m) and
    ``wavelength`` (m) of the incident wave, ``free`` (the free modes), ``panels`` (immersed hull panels).
    """

    omega: np.ndarray
    k: np.ndarray
    wavelength: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    exciting_force: np.ndarray
    rao: np.ndarray
    stiffness: np.ndarray
    mass_matrix: np.ndarray
    free: tuple
    panels: int

    @property
    def heave_rao(self):
        """|heave| / a (-)."""
        return np.abs(self.rao[:, 1])

    @property
    def pitch_rao_per_ka(self):
        """|pitch| / (k a) (-)."""
        return np.abs(self.rao[:, 4]) / self.k


def _require_capytaine():
    try:
        import capytaine
    except ImportError as exc:  # an optional extra
        raise ImportError("the 3D linear reference needs Capytaine: pip install -e \".[bem]\"") from exc
    return capytaine


def _check(name, value, positive=True):
    value = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(value)) or (positive and np.any(value <= 0)):
        raise ValueError(f"{name}: must be finite{' and > 0' if positive else ''}, got {value}")
    return value


def hull_rao(mesh, omega, depth: float, mass: float, cog, inertia, *, dofs=("surge", "heave", "pitch"),
             heading: float = 0.0, springs=None, rho: float = WATER_DENSITY, g: float = GRAVITY,
             panel_size: float | None = None) -> HullRAO:
    """Linear radiation, diffraction and RAOs of a freely floating hull in finite depth (Capytaine).

    ``mesh``: a closed ``trimesh.Trimesh`` in tank axes at its floating position (still water y = 0, m);
    ``omega`` (rad/s, array); ``depth`` (m); ``mass`` (kg); ``cog`` (3,) (m, tank axes); ``inertia``
    (3, 3) (kg·m², about G, tank axes); ``dofs``: the free modes (names of :data:`TANK_MODES`; the others
    are held, RAO 0); ``heading`` (rad): the incident wave's direction of travel from +x towards +z;
    ``springs``: {mode: stiffness} of linear moorings (N/m or N·m/rad) added to the hydrostatic stiffness;
    ``panel_size`` (m): largest panel edge, default the smaller of a sixth of the smallest wetted extent
    and a tenth of the shortest wavelength. The hull's lid (a panelled waterplane inside it) removes the
    irregular frequencies. Raises ValueError naming the argument on bad input, ImportError without
    Capytaine.
    """
    cpt = _require_capytaine()
    import xarray as xr

    from fsiwave.theory.dispersion import dispersion_k

    omega = np.atleast_1d(_check("omega", omega))
    depth = float(_check("depth", depth))
    mass = float(_check("mass", mass))
    cog = _check("cog", cog, positive=False).reshape(3)
    inertia = _check("inertia", inertia, positive=False).reshape(3, 3)
    unknown = [d for d in dofs if d not in TANK_MODES]
    if unknown or not dofs:
        raise ValueError(f"dofs: unknown or no modes {unknown or list(dofs)}; use names from {', '.join(TANK_MODES)}")
    springs = dict(springs or {})
    for name in springs:
        if name not in TANK_MODES:
            raise ValueError(f"springs: unknown mode {name!r}; use one of {', '.join(TANK_MODES)}")
    bottom, top = float(mesh.bounds[0, 1]), float(mesh.bounds[1, 1])
    if not (bottom < 0.0 < top):
        raise ValueError(f"mesh: the hull must pierce the still water y = 0 (it spans y = {bottom:g} … {top:g} m)")
    if bottom <= -depth:
        raise ValueError(f"mesh: the hull reaches y = {bottom:g} m, at or below the bottom y = {-depth:g} m")
    k = dispersion_k(omega, depth, g=g)
    wavelength = 2 * np.pi / k
    if panel_size is None:
        wetted = mesh.bounds[1] - mesh.bounds[0]
        panel_size = min(min(wetted[0], wetted[2], -bottom) / 6.0, float(wavelength.min()) / 10.0)
    panel_size = float(_check("panel_size", panel_size))

    # Capytaine axes, with G above the origin so that the incident crest at t = 0 passes through G
    hull = mesh.copy()
    hull.apply_translation((-cog[0], 0.0, -cog[2]))
    hull = hull.subdivide_to_size(panel_size)
    # A vertex a rounding error off the waterline (an STL's single-precision coordinates, subdivided) leaves
    # the panel solver's cut at y = 0 a sliver it cannot clip: put vertices within 1e-6 of the hull's
    # height of the waterline on it.
    vertices = np.array(hull.vertices, dtype=float)
    vertices[np.abs(vertices[:, 1]) < 1e-6 * float(np.ptp(vertices[:, 1])), 1] = 0.0
    hull.vertices = vertices @ _TO_CAPYTAINE.T
    g_c = _TO_CAPYTAINE @ np.array([0.0, cog[1], 0.0])
    immersed = cpt.load_mesh(hull).immersed_part(water_depth=depth)
    body = cpt.FloatingBody(mesh=immersed, lid_mesh=immersed.generate_lid(z=-0.01 * panel_size),
                            dofs=cpt.rigid_body_dofs(rotation_center=g_c), center_of_mass=g_c, mass=mass)
    free = tuple(d for d in TANK_MODES if d in dofs)
    names = [n for n in _CAPYTAINE_ORDER if TANK_MODES[_CAPYTAINE_NAMES.index(n)] in free]
    body = body.with_only_dofs(names)

    index = [_CAPYTAINE_NAMES.index(n) for n in names]  # tank mode of each Capytaine mode
    sign = _SIGN[index]
    mass_c = np.zeros((6, 6))
    mass_c[:3, :3] = mass * np.eye(3)
    mass_c[3:, 3:] = _TO_CAPYTAINE @ inertia @ _TO_CAPYTAINE.T
    pick = [_CAPYTAINE_ORDER.index(n) for n in names]
    pair = {"influenced_dof": names, "radiating_dof": names}

    def matrix(values):
        return xr.DataArray(values, dims=("influenced_dof", "radiating_dof"), coords=pair)

    stiffness_free = np.asarray(body.compute_hydrostatic_stiffness(rho=rho, g=g).sel(pair).values)
    mass_free = mass_c[np.ix_(pick, pick)]
    spring_free = np.diag([springs.get(TANK_MODES[i], 0.0) for i in index])

    problems = xr.Dataset(coords={"omega": omega, "wave_direction": [-float(heading)], "radiating_dof": names,
                                  "water_depth": [depth], "rho": [rho], "g": [g]})
    data = cpt.BEMSolver().fill_dataset(problems, body, progress_bar=False)
    data["inertia_matrix"] = matrix(mass_free)
    data["hydrostatic_stiffness"] = matrix(stiffness_free)
    rao_c = cpt.post_pro.rao(data, stiffness=matrix(spring_free))

    def squeeze(array, dims):  # in the caller's frequency order; drop the single direction, depth, ρ, g axes
        array = array.isel({d: 0 for d in array.dims if d not in ("omega",) + dims}).sel(omega=omega)
        return np.asarray(array.transpose("omega", *dims).values).reshape((omega.size,) + (len(names),) * len(dims))

    added = squeeze(data.added_mass.sel(radiating_dof=names, influenced_dof=names), ("influenced_dof", "radiating_dof"))
    damping = squeeze(data.radiation_damping.sel(radiating_dof=names, influenced_dof=names),
                      ("influenced_dof", "radiating_dof"))
    exciting = squeeze(data.excitation_force.sel(influenced_dof=names), ("influenced_dof",))
    motion = squeeze(rao_c.sel(radiating_dof=names), ("radiating_dof",))

    def full(matrix):  # free-mode block (Capytaine signs) -> 6 x 6 tank modes
        out = np.zeros(matrix.shape[:-2] + (6, 6), dtype=matrix.dtype)
        out[..., np.ix_(index, index)[0], np.ix_(index, index)[1]] = matrix * np.outer(sign, sign)
        return out

    def full_vector(vector):
        out = np.zeros(vector.shape[:-1] + (6,), dtype=complex)
        out[..., index] = vector * sign
        return out

    return HullRAO(omega=omega, k=k, wavelength=wavelength, added_mass=full(added), damping=full(damping),
                   exciting_force=full_vector(exciting), rao=full_vector(motion),
                   stiffness=full(stiffness_free), mass_matrix=full(mass_free), free=free,
                   panels=int(immersed.nb_faces))
