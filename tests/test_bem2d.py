"""2D Rankine-panel potential-flow reference checked against independent references.

References: Green's identity for known harmonic functions; Ursell's (1949) multipole solution for the
heaving half-immersed circle in deep water (implemented here independently of the panel method); energy
conservation (radiated energy flux = damping, |R|² + |T|² = 1); the Haskind relation; reciprocity;
long-wave limits of a freely floating section; hydrostatics of a rectangle in closed form.
"""

import numpy as np
import pytest

from fsiwave.theory import bem2d
from fsiwave.theory.ursell import ursell_semicircle_heave
from fsiwave.theory.dispersion import dispersion_k

RHO, G = 1000.0, 9.81


# ------------------------------------------------------------------------ Ursell multipole reference

def test_ursell_reference_converged():
    coarse = ursell_semicircle_heave(1.0, 10, 40)
    fine = ursell_semicircle_heave(1.0, 24, 96)
    np.testing.assert_allclose(coarse, fine, rtol=5e-4)


# ------------------------------------------------------------------------------------ fixtures

def _semicircle_result(kr, depth=10.0, **kwargs):
    poly = bem2d.semicircle(1.0)
    mass = RHO * np.pi / 2
    omega = np.sqrt(G * np.asarray(kr))
    return bem2d.section_rao(poly, omega, depth, mass, (0.0, -0.2), mass * 0.3, **kwargs), mass, omega


@pytest.fixture(scope="module")
def semicircle_deep():
    return _semicircle_result(np.array([0.5, 1.0, 2.0]), panels_per_wavelength=40)


BOX = dict(beam=0.4, draft=0.1, depth=0.5)


def _box(omega, **kwargs):
    poly = bem2d.rectangle(BOX["beam"], BOX["draft"], freeboard=0.1, center_x=0.3)
    mass = RHO * BOX["beam"] * BOX["draft"]
    cog = (0.3, -0.02)
    return bem2d.section_rao(poly, omega, BOX["depth"], mass, cog, mass * (0.35 * BOX["beam"]) ** 2, **kwargs)


@pytest.fixture(scope="module")
def box_sweep():
    k = np.array([2.0, 5.0, 10.0, 20.0])
    omega = np.sqrt(G * k * np.tanh(k * BOX["depth"]))
    return _box(omega, panels_per_wavelength=80)


# ----------------------------------------------------------------------------------- the panel kernel

def test_double_layer_sums_to_half_on_closed_boundary():
    mesh = bem2d.section_mesh(bem2d.semicircle(1.0), 3.0, 0.1, 0.3, 6.0)
    assert mesh.count(mesh.BODY) > 10 and mesh.count(mesh.LEFT) > 3
    _, double = bem2d.influence_matrices(mesh.mid, mesh)
    np.testing.assert_allclose(double.sum(axis=1), 0.5, atol=1e-12)


@pytest.mark.parametrize("size", [0.2, 0.1, 0.05])
def test_green_identity_reproduces_harmonic_function(size):
    # u = e^{y} cos x is harmonic: ½u_i - Σ D_ij u_j + Σ S_ij ∂u/∂n_j → 0 as panels shrink
    mesh = bem2d.section_mesh(bem2d.rectangle(1.0, 0.4), 1.5, size, size, 2.0, growth=1.0)
    single, double = bem2d.influence_matrices(mesh.mid, mesh)
    x, y = mesh.mid[:, 0], mesh.mid[:, 1]
    u = np.exp(y) * np.cos(x)
    grad = np.stack([-np.exp(y) * np.sin(x), np.exp(y) * np.cos(x)], axis=1)
    un = np.sum(grad * mesh.normal, axis=1)
    residual = 0.5 * u - double @ u + single @ un
    # midpoint collocation with constant panels: error O(size) near corners
    assert np.max(np.abs(residual)) < 0.25 * size


# --------------------------------------------------------------------------------- published data

def test_semicircle_heave_matches_ursell_multipoles(semicircle_deep):
    res, mass, omega = semicircle_deep
    ref = np.array([ursell_semicircle_heave(kr) for kr in (0.5, 1.0, 2.0)])
    added = res.added_mass[:, 1, 1] / mass
    damping = res.damping[:, 1, 1] / (mass * omega)
    # h = 10 a is not infinitely deep: tanh(kh) >= 0.9999 at these frequencies
    np.testing.assert_allclose(added, ref[:, 0], rtol=0.02)
    np.testing.assert_allclose(damping, ref[:, 1], rtol=0.02)


# ------------------------------------------------------------------------ conservation and identities

def test_farfield_damping_equals_pressure_damping(box_sweep, semicircle_deep):
    for res in (box_sweep, semicircle_deep[0]):
        for i in range(3):
            np.testing.assert_allclose(res.damping_farfield[:, i, i], res.damping[:, i, i], rtol=5e-3)


def test_haskind_matches_direct_diffraction(box_sweep):
    scale = np.abs(box_sweep.exciting_force)
    np.testing.assert_allclose(box_sweep.exciting_force_haskind, box_sweep.exciting_force, rtol=0,
                               atol=0.01 * scale.max())
    np.testing.assert_allclose(box_sweep.exciting_force_farfield, box_sweep.exciting_force, rtol=0,
                               atol=0.01 * scale.max())


def test_fixed_section_conserves_energy(box_sweep):
    balance = np.abs(box_sweep.reflection) ** 2 + np.abs(box_sweep.transmission) ** 2
    np.testing.assert_allclose(balance, 1.0, atol=0.01)


def test_reciprocity_and_symmetry(box_sweep):
    for name in ("added_mass", "damping"):
        mat = getattr(box_sweep, name)
        scale = np.sqrt(np.abs(mat[:, 0, 0] * mat[:, 2, 2]))
        assert np.all(np.abs(mat[:, 0, 2] - mat[:, 2, 0]) < 0.01 * scale)
        # a section symmetric about x_G: heave decouples from surge and pitch
        assert np.all(np.abs(mat[:, 0, 1]) < 1e-3 * np.abs(mat[:, 1, 1]))
        assert np.all(np.abs(mat[:, 1, 2]) < 1e-3 * np.sqrt(np.abs(mat[:, 1, 1] * mat[:, 2, 2])))


def test_radiation_condition_insensitive_to_truncation_distance():
    # moving the radiation boundaries from 4 to 6 depths away changes the radiation impedance
    # ω²A + iωB and the RAOs little: evanescent modes have decayed and spurious reflection is small
    omega = np.sqrt(G * 8.0 * np.tanh(8.0 * BOX["depth"]))
    near = _box(omega, truncation=4 * BOX["depth"], panels_per_wavelength=80)
    far = _box(omega, truncation=6 * BOX["depth"], panels_per_wavelength=80)
    for i in range(3):
        z_near = omega ** 2 * near.added_mass[i, i] + 1j * omega * near.damping[i, i]
        z_far = omega ** 2 * far.added_mass[i, i] + 1j * omega * far.damping[i, i]
        assert abs(z_near - z_far) < 0.01 * abs(z_far)
    np.testing.assert_allclose(near.rao, far.rao, rtol=0.01, atol=1e-3)


def test_energy_error_shrinks_with_panel_size():
    errors = []
    for size in (np.pi / 24, np.pi / 48, np.pi / 96):
        res, _, _ = _semicircle_result(2.0, depth=4.0, panel_size=size)
        errors.append(abs(abs(res.reflection) ** 2 + abs(res.transmission) ** 2 - 1.0))
    assert errors[1] < 0.7 * errors[0]
    assert errors[2] < 0.7 * errors[1]


# --------------------------------------------------------------------------------- freely floating

def test_long_wave_limits_of_free_section():
    kh = np.array([0.05, 0.1])
    k = kh / BOX["depth"]
    omega = np.sqrt(G * k * np.tanh(kh))
    res = _box(omega)
    # the section follows the water surface: heave -> a, pitch -> wave slope ik a, surge -> i a coth(kh)
    np.testing.assert_allclose(res.rao[:, 1], 1.0, atol=2e-3)
    np.testing.assert_allclose(res.pitch_per_ka, 1j, atol=3e-3)
    np.testing.assert_allclose(res.rao[:, 0], 1j / np.tanh(kh), rtol=5e-3)
    assert abs(res.rao[0, 1] - 1) < abs(res.rao[1, 1] - 1)


def test_rectangle_hydrostatics_closed_form():
    beam, draft, y_g = 0.4, 0.1, -0.02
    hydro = bem2d.hydrostatics(bem2d.rectangle(beam, draft), (0.0, y_g), RHO, G)
    assert hydro["area"] == pytest.approx(beam * draft)
    np.testing.assert_allclose(hydro["centre_of_buoyancy"], [0.0, -draft / 2], atol=1e-14)
    c = hydro["stiffness"]
    assert c[1, 1] == pytest.approx(RHO * G * beam)
    assert c[2, 2] == pytest.approx(RHO * G * (beam ** 3 / 12 + beam * draft * (-draft / 2 - y_g)))
    assert c[1, 2] == pytest.approx(0.0, abs=1e-9)


def test_bad_input_named():
    poly = bem2d.rectangle(0.4, 0.1)
    with pytest.raises(ValueError, match="omega"):
        bem2d.section_rao(poly, -1.0, 0.5, 40.0, (0, 0), 1.0)
    with pytest.raises(ValueError, match="depth"):
        bem2d.section_rao(poly, 5.0, 0.0, 40.0, (0, 0), 1.0)
    with pytest.raises(ValueError, match="bottom"):
        bem2d.section_rao(poly, 5.0, 0.05, 40.0, (0, 0), 1.0)
    with pytest.raises(ValueError, match="submerged"):
        bem2d.section_rao(poly - [0, 1.0], 5.0, 2.0, 40.0, (0, 0), 1.0)
    with pytest.raises(ValueError, match="cog"):
        bem2d.section_rao(poly, 5.0, 0.5, 40.0, (0, 0, 0), 1.0)
    with pytest.warns(UserWarning, match="displaced mass"):
        bem2d.section_rao(poly, 5.0, 0.5, 80.0, (0, -0.02), 1.0)


def test_held_surge_and_springs():
    k = 6.0
    omega = np.sqrt(G * k * np.tanh(k * BOX["depth"]))
    free = _box(omega)
    held = _box(omega, dofs=("heave", "pitch"))
    assert held.rao[0] == 0
    # the symmetric section's heave is decoupled from surge and pitch: unchanged when surge is held
    assert held.rao[1] == pytest.approx(free.rao[1], rel=1e-6)
    # a very stiff heave spring suppresses heave like F/C
    stiff = 1e9
    sprung = _box(omega, springs={"heave": stiff})
    assert abs(sprung.rao[1]) == pytest.approx(abs(sprung.exciting_force[1]) / stiff, rel=1e-3)
    with pytest.raises(ValueError, match="dofs"):
        _box(omega, dofs=("sway",))
    with pytest.raises(ValueError, match="springs"):
        _box(omega, springs={"heave": -1.0})


def test_haskind_newman_relation_links_diffraction_and_radiation(box_sweep):
    # symmetric section, each mode radiates equally to both sides: B_ii = |X_i|² / (2 ρ g c_g)
    k = box_sweep.k
    depth = BOX["depth"]
    c_g = 0.5 * box_sweep.omega / k * (1 + 2 * k * depth / np.sinh(2 * k * depth))
    # kB <= 4 here; at kB = 8 (k = 20) the misfit is 0.04 / 1.7 / 3.0 % (surge/heave/pitch) at these
    # 80 panels per wavelength and shrinks about 3x per halving of the panels (experiments/theory/bem2d_validation.py)
    short = k <= 10.0
    for i in range(3):
        from_force = np.abs(box_sweep.exciting_force[short, i]) ** 2 / (2 * RHO * G * c_g[short])
        np.testing.assert_allclose(from_force, box_sweep.damping[short, i, i], rtol=0.02)


def test_polygon_orientation_and_start_vertex_do_not_matter():
    omega = np.sqrt(G * 6.0 * np.tanh(6.0 * BOX["depth"]))
    poly = bem2d.rectangle(0.4, 0.1, freeboard=0.1)
    kw = dict(depth=BOX["depth"], mass=40.0, cog=(0.0, -0.02), inertia_pitch=1.0, panels_per_wavelength=30)
    ref = bem2d.section_rao(poly, omega, **kw)
    for variant in (poly[::-1], np.roll(poly, 1, axis=0), np.vstack([poly, poly[:1]])):
        other = bem2d.section_rao(variant, omega, **kw)
        np.testing.assert_allclose(other.added_mass, ref.added_mass, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(other.rao, ref.rao, rtol=1e-9, atol=1e-12)


def test_pedal_incident_wave_matches_airy_in_deep_water_only():
    poly = bem2d.rectangle(0.4, 0.1, freeboard=0.1)
    kw = dict(mass=40.0, cog=(0.0, -0.02), inertia_pitch=40.0 * 0.14 ** 2)
    omega = np.sqrt(G * 6.0)  # deep-water k = 6 rad/m
    deep_tank = [bem2d.section_rao(poly, omega, 1.5, incident=inc, truncation=2.0, **kw)
                 for inc in ("airy", "deep")]
    # kh = 9: cosh k(y+h)/cosh kh = e^{ky} to 1e-7 and tanh kh = 1: the two incident waves coincide
    np.testing.assert_allclose(deep_tank[1].rao, deep_tank[0].rao, rtol=1e-4, atol=1e-6)
    assert deep_tank[1].k == pytest.approx(6.0) and np.isnan(deep_tank[1].exciting_force_haskind).all()
    omega = np.sqrt(G * 3.0)
    shallow = [bem2d.section_rao(poly, omega, 0.3, incident=inc, **kw) for inc in ("airy", "deep")]
    assert shallow[1].k == pytest.approx(3.0)
    assert shallow[0].k > 3.0 * 1.05  # finite-depth dispersion: a shorter wave at the same ω
    assert abs(abs(shallow[1].rao[1]) / abs(shallow[0].rao[1]) - 1) > 0.03
    with pytest.raises(ValueError, match="incident"):
        bem2d.section_rao(poly, omega, 0.3, incident="pedal", **kw)


def _periodic_harmonic_error(size):
    # u = e^{iκx} cosh κ(y + h) is harmonic, periodic over L = 2·2π/κ, with u_y = 0 on the bottom; impose
    # ∂u/∂n = K'u + (u_y - K'u) on y = 0 with K' = 4.5 /m, between the tank's sloshing values
    # κ_m tanh κ_m h (2.9 and 6.3 /m), so that the discrete problem is well conditioned
    depth, length, k_robin = 0.5, 2.0, 4.5
    kappa = 2 * np.pi * 2 / length
    mesh = bem2d.section_mesh(bem2d.rectangle(0.4, 0.1), depth, size, size, None, growth=1.0,
                              x_limits=(-0.5 * length, 0.5 * length))
    single, double = bem2d.influence_matrices(mesh.mid, mesh)
    x, y = mesh.mid[:, 0], mesh.mid[:, 1]
    u = np.exp(1j * kappa * x) * np.cosh(kappa * (y + depth))
    grad = np.stack([1j * kappa * u, kappa * np.exp(1j * kappa * x) * np.sinh(kappa * (y + depth))], axis=1)
    un = np.sum(grad * mesh.normal, axis=1)
    surface = mesh.kind == mesh.FREE_SURFACE
    robin = np.where(surface, k_robin, 0.0)
    flux = np.where(surface, un - k_robin * u, np.where(mesh.kind == mesh.BODY, un, 0.0))[:, None]
    phi = bem2d.solve_boundary_problem(mesh, single, double, robin, flux, periodic=True)[:, 0]
    return np.max(np.abs(phi - u)) / np.max(np.abs(u))


def test_periodic_solver_reproduces_a_periodic_harmonic_function():
    coarse, fine = _periodic_harmonic_error(0.04), _periodic_harmonic_error(0.02)
    # constant panels, midpoint collocation: first order near the corners (5.0e-2, 2.5e-2 measured)
    assert fine < 0.6 * coarse
    assert fine < 0.03


def test_periodic_tank_has_no_radiation_damping_and_long_wave_limit():
    poly = bem2d.rectangle(0.4, 0.1, freeboard=0.1)
    kw = dict(mass=40.0, cog=(0.0, -0.02), inertia_pitch=40.0 * 0.14 ** 2, incident="deep")
    wavelength = 10.0
    omega = np.sqrt(G * 2 * np.pi / wavelength)
    tank = bem2d.section_rao(poly, omega, 0.5, tank_length=2 * wavelength, **kw)
    # no energy can leave a closed periodic tank
    assert np.all(np.abs(np.diag(tank.damping)) < 1e-9 * np.abs(np.diag(tank.added_mass)))
    # long waves, far from the tank's resonances (k_radiated = 1.9 k): as in open water
    open_water = bem2d.section_rao(poly, omega, 0.5, **kw)
    np.testing.assert_allclose(tank.rao[1:], open_water.rao[1:], rtol=0.01)
    with pytest.raises(ValueError, match="whole number"):
        bem2d.section_rao(poly, omega, 0.5, tank_length=1.5 * wavelength, **kw)
    with pytest.warns(UserWarning, match="resonan"):
        airy = dict(kw, incident="airy")
        k = dispersion_k(omega, 0.5, g=G)
        bem2d.section_rao(poly, omega, 0.5, tank_length=2 * 2 * np.pi / k, **airy)
