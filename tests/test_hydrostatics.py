"""Hydrostatics from meshes and section polygons against closed forms and independent integration.

References: the rectangular box (every quantity in closed form, including the
wall-sided heel formula GZ = sin φ (GM + BM tan² φ / 2)); the Wigley hull
w = (B/2)(1 - (2x/L)²)(1 - (z/T)²), for which V = 4LBT/9, KB = 5T/8, A_wp = 2LB/3,
I_T = 4B³L/105 and I_L = BL³/30 follow by elementary integration (derivation in
docs/bodies.md), and at heel/trim the same analytic surface integrated with
scipy's adaptive quadrature.
"""

import numpy as np
import pytest
from scipy import integrate

from fsiwave.bodies import (attitude_matrix, box_mesh, equilibrium_2d, equilibrium_3d, hull_section,
                            hydrostatics_2d, hydrostatics_3d, hydrostatics_at_pose, load_mesh, wigley_mesh)

RHO, G = 1000.0, 9.81
L, B, H = 1.0, 0.4, 0.3  # box: length (x), breadth (z), height (y)
WL, WB, WT, WD = 1.0, 0.1, 0.0625, 0.1  # Wigley: L/B = 10, B/T = 1.6, depth


@pytest.fixture(scope="module")
def box():
    return box_mesh(L, B, H)


@pytest.fixture(scope="module")
def wigley():
    return wigley_mesh(WL, WB, WT, WD, n_length=64, n_draft=32)


def test_box_upright_closed_forms(box):
    d, kg = 0.1, 0.12
    h = hydrostatics_3d(box, d, cog=(0.0, kg, 0.0), rho=RHO, g=G)
    assert h.volume == pytest.approx(L * B * d, rel=1e-12)
    np.testing.assert_allclose(h.centre_of_buoyancy, [0.0, -d / 2, 0.0], atol=1e-12)
    assert h.waterplane_area == pytest.approx(L * B, rel=1e-12)
    assert h.waterplane_inertia_transverse == pytest.approx(L * B ** 3 / 12, rel=1e-12)
    assert h.waterplane_inertia_longitudinal == pytest.approx(B * L ** 3 / 12, rel=1e-12)
    assert h.gm_transverse == pytest.approx(d / 2 + B ** 2 / (12 * d) - kg, rel=1e-12)
    assert h.gm_longitudinal == pytest.approx(d / 2 + L ** 2 / (12 * d) - kg, rel=1e-12)
    c = h.stiffness
    assert c[0, 0] == pytest.approx(RHO * G * L * B, rel=1e-12)
    assert c[1, 1] == pytest.approx(RHO * G * L * B * d * h.gm_transverse, rel=1e-12)
    assert c[2, 2] == pytest.approx(RHO * G * L * B * d * h.gm_longitudinal, rel=1e-12)
    assert np.max(np.abs(c - np.diag(np.diag(c)))) < 1e-9 * c[0, 0]


@pytest.mark.parametrize("heel_deg", [5.0, 12.0])
def test_box_heel_wall_sided_righting_lever(box, heel_deg):
    d, kg = 0.1, 0.12
    phi = np.radians(heel_deg)
    h0 = hydrostatics_3d(box, d, cog=(0.0, kg, 0.0))
    h = hydrostatics_3d(box, d, heel=phi, cog=(0.0, kg, 0.0))
    assert h.volume == pytest.approx(L * B * d, rel=1e-12)  # rotation about the waterline centre of a wall-sided box
    bm = B ** 2 / (12 * d)
    gz_expected = np.sin(phi) * (h0.gm_transverse + 0.5 * bm * np.tan(phi) ** 2)
    # positive heel sinks the +z side: buoyancy moves to +z; righting lever = z_B - z_G
    gz = h.centre_of_buoyancy[2] - h.cog[2]
    assert gz == pytest.approx(gz_expected, rel=1e-10)


def test_box_equilibrium_draft_and_trim_closed_form(box):
    mass, kg, a = 48.0, 0.1, 0.03
    d = mass / (RHO * L * B)
    eq = equilibrium_3d(box, mass, (0.0, kg, 0.0))
    assert eq.draft == pytest.approx(d, rel=1e-9)
    assert abs(eq.heel) < 1e-9 and abs(eq.trim) < 1e-9
    # G moved forward by a: bow goes down until tan θ (GM_L + BM_L tan²θ / 2) = -a (wall-sided)
    eq = equilibrium_3d(box, mass, (a, kg, 0.0))
    bm = L ** 2 / (12 * d)
    gm = d / 2 + bm - kg
    t = np.tan(eq.trim)
    assert t < 0
    assert t * (gm + 0.5 * bm * t * t) == pytest.approx(-a, rel=1e-7)
    assert eq.hydrostatics.volume * RHO == pytest.approx(mass, rel=1e-9)


def test_box_2d_closed_forms_and_equilibrium():
    poly = np.array([[-L / 2, 0.0], [L / 2, 0.0], [L / 2, H], [-L / 2, H]])
    d, kg = 0.1, 0.12
    h = hydrostatics_2d(poly, d, cog=(0.0, kg))
    assert h.volume == pytest.approx(L * d, rel=1e-12)
    np.testing.assert_allclose(h.centre_of_buoyancy[:2], [0.0, -d / 2], atol=1e-12)
    assert h.waterplane_area == pytest.approx(L, rel=1e-12)  # waterline length
    assert h.gm_longitudinal == pytest.approx(d / 2 + L ** 2 / (12 * d) - kg, rel=1e-12)
    assert h.stiffness[0, 0] == pytest.approx(RHO * G * L, rel=1e-12)
    eq = equilibrium_2d(poly, 70.0, (0.0, kg))
    assert eq.draft == pytest.approx(70.0 / (RHO * L), rel=1e-9)


def test_wigley_upright_closed_forms(wigley):
    kg = WT / 2
    h = hydrostatics_3d(wigley, WT, cog=(0.0, kg, 0.0))
    volume = 4 * WL * WB * WT / 9
    assert h.volume == pytest.approx(volume, rel=1e-3)
    assert h.centre_of_buoyancy[1] == pytest.approx(-3 * WT / 8, rel=5e-3)
    assert h.waterplane_area == pytest.approx(2 * WL * WB / 3, rel=1e-3)
    gm_t = 5 * WT / 8 + (4 * WB ** 3 * WL / 105) / volume - kg
    gm_l = 5 * WT / 8 + (WB * WL ** 3 / 30) / volume - kg
    assert h.gm_transverse == pytest.approx(gm_t, rel=5e-3)
    assert h.gm_longitudinal == pytest.approx(gm_l, rel=5e-3)


def test_shipped_wigley_file_volume():
    mesh = load_mesh("hulls/wigley.stl")
    assert hydrostatics_3d(mesh, WT).volume == pytest.approx(4 * WL * WB * WT / 9, rel=1e-3)


def _wigley_half_breadth(x, y):
    section = 1.0 - ((WT - y) / WT) ** 2 if y <= WT else 1.0
    return 0.5 * WB * (1.0 - (2 * x / WL) ** 2) * section


def _wigley_heeled_reference(phi):
    """V and B (tank axes) of the analytic Wigley hull heeled by phi about (0, T, 0), by adaptive quadrature.

    Submerged: z > (y - T) cot(phi).  The z-integral is done in closed form; the y-integral is
    split where the waterplane meets the hull sides (the integrand's kinks), found by root bracketing.
    """
    from scipy.optimize import brentq

    cot = 1.0 / np.tan(phi)

    def kinks(x):
        out = []
        for sign in (1.0, -1.0):
            f = lambda y: (y - WT) * cot - sign * _wigley_half_breadth(x, y)
            if f(0.0) * f(WD) < 0:
                out.append(brentq(f, 0.0, WD, xtol=1e-15))
        return out

    def inner(x, kind):
        def f(y):
            w = _wigley_half_breadth(x, y)
            zl = max(-w, min(w, (y - WT) * cot))
            length = w - zl
            return {"v": length, "x": x * length, "y": y * length, "z": 0.5 * (w * w - zl * zl)}[kind]
        return integrate.quad(f, 0.0, WD, points=kinks(x) + [WT], epsabs=1e-14, epsrel=1e-11, limit=200)[0]

    def moment(kind):
        return integrate.quad(lambda x: inner(x, kind), -WL / 2, WL / 2, epsabs=1e-14, epsrel=1e-11, limit=200)[0]

    v = moment("v")
    body = np.array([moment("x"), moment("y"), moment("z")]) / v
    return v, attitude_matrix(roll=phi) @ (body - np.array([0.0, WT, 0.0]))


def _wigley_trimmed_reference(theta):
    """V and B (tank axes) of the analytic Wigley hull trimmed by theta about (0, T, 0), by adaptive quadrature."""
    def top(x):
        return min(WD, WT - x * np.tan(theta))

    def moment(kind):
        def f(y, x):
            w = 2 * _wigley_half_breadth(x, y)
            return {"v": w, "x": x * w, "y": y * w}[kind]
        return integrate.dblquad(f, -WL / 2, WL / 2, 0.0, top, epsabs=1e-13, epsrel=1e-10)[0]

    v = moment("v")
    body = np.array([moment("x"), moment("y"), 0.0]) / v
    return v, attitude_matrix(pitch=theta) @ (body - np.array([0.0, WT, 0.0]))


@pytest.mark.parametrize("phi_deg", [4.0, 10.0])
def test_wigley_heeled_against_quadrature(wigley, phi_deg):
    phi = np.radians(phi_deg)
    v_ref, b_ref = _wigley_heeled_reference(phi)
    h = hydrostatics_3d(wigley, WT, heel=phi)
    assert h.volume == pytest.approx(v_ref, rel=1e-3)
    scale = np.abs(b_ref).max()
    np.testing.assert_allclose(h.centre_of_buoyancy, b_ref, atol=5e-3 * scale)
    assert h.centre_of_buoyancy[2] == pytest.approx(b_ref[2], rel=5e-3)


def test_wigley_trimmed_against_quadrature(wigley):
    theta = np.radians(1.5)
    v_ref, b_ref = _wigley_trimmed_reference(theta)
    h = hydrostatics_3d(wigley, WT, trim=theta)
    assert h.volume == pytest.approx(v_ref, rel=1e-3)
    assert h.centre_of_buoyancy[0] == pytest.approx(b_ref[0], rel=5e-3)
    assert h.centre_of_buoyancy[1] == pytest.approx(b_ref[1], rel=5e-3)


def test_wigley_equilibrium_draft_from_mass(wigley):
    mass = RHO * 4 * WL * WB * WT / 9
    eq = equilibrium_3d(wigley, mass, (0.0, 0.03, 0.0))
    assert eq.draft == pytest.approx(WT, rel=1e-3)
    assert abs(eq.heel) < 1e-8 and abs(eq.trim) < 1e-6


def test_wigley_sections_2d(wigley):
    # transverse midship section: w(y) = (B/2)(1 - ((T - y)/T)^2): A = 2BT/3, centroid 3T/8 below water,
    # waterline B, BM = (B^3/12)/A = B^2/(8T)
    section = hull_section(wigley, axis="x", at=0.0)
    kg = 0.03
    h = hydrostatics_2d(section, WT, cog=(0.0, kg))
    assert h.volume == pytest.approx(2 * WB * WT / 3, rel=1e-3)
    assert h.centre_of_buoyancy[1] == pytest.approx(-3 * WT / 8, rel=5e-3)
    assert h.waterplane_area == pytest.approx(WB, rel=1e-6)
    assert h.gm_longitudinal == pytest.approx(5 * WT / 8 + WB ** 2 / (8 * WT) - kg, rel=5e-3)
    # centreplane profile: a rectangle L x depth
    profile = hull_section(wigley, axis="z")
    h = hydrostatics_2d(profile, WT, cog=(0.0, kg))
    assert h.volume == pytest.approx(WL * WT, rel=1e-4)
    assert h.gm_longitudinal == pytest.approx(WT / 2 + WL ** 2 / (12 * WT) - kg, rel=1e-4)


@pytest.mark.parametrize("which", ["box", "wigley"])
def test_stiffness_matches_finite_differences_of_exact_restoring_force(box, wigley, which):
    mesh, cog = (box, np.array([0.04, 0.12, -0.02])) if which == "box" else (wigley, np.array([0.02, 0.03, 0.0]))
    eq = equilibrium_3d(mesh, RHO * hydrostatics_3d(mesh, 0.1 if which == "box" else WT).volume, cog)
    c = eq.hydrostatics.stiffness
    mass = RHO * eq.hydrostatics.volume
    step = np.array([1e-5, 1e-5, 1e-5])

    def load(xi):
        position = eq.cog_position + np.array([0.0, xi[0], 0.0])
        rotation = attitude_matrix(roll=xi[1], pitch=xi[2]) @ eq.rotation
        h = hydrostatics_at_pose(mesh, cog, position, rotation)
        m = h.moment_about_cog
        return np.array([h.buoyancy - mass * G, m[0], m[2]])

    fd = np.zeros((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = step[j]
        fd[:, j] = -(load(e) - load(-e)) / (2 * step[j])
    scale = np.abs(c).max()
    np.testing.assert_allclose(fd, c, atol=1e-4 * scale, rtol=1e-4)
