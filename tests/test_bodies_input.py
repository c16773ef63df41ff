"""Hull loading, particle sampling and body_from_config: good hulls work, bad input is refused by name."""

import numpy as np
import pytest
import trimesh

from fsiwave.bodies import (body_from_config, box_mesh, count_self_intersections, lattice_mesh, load_mesh, sample_mesh,
                            sample_polygon, ship_mesh, validate_polygon, wigley_mesh)
from fsiwave.bodies.particles import winding_number
from fsiwave.sph.state import BODY


@pytest.mark.parametrize("name", ["box", "wigley", "ship"])
def test_shipped_hulls_are_valid_and_small(name):
    mesh = load_mesh(f"hulls/{name}.stl")
    assert mesh.is_volume
    assert len(mesh.faces) <= 6000


def test_generated_hulls_match_their_files():
    for make, name in ((lambda: box_mesh(1.0, 0.4, 0.3), "box"), (wigley_mesh, "wigley"), (ship_mesh, "ship")):
        assert load_mesh(f"hulls/{name}.stl").volume == pytest.approx(make().volume, rel=1e-6)


def test_obj_and_ply_load_too(tmp_path):
    mesh = wigley_mesh(n_length=16, n_draft=8)
    for suffix in ("obj", "ply"):
        path = tmp_path / f"hull.{suffix}"
        mesh.export(path)
        assert load_mesh(path).volume == pytest.approx(mesh.volume, rel=1e-6)


def test_missing_mesh_file_is_named(tmp_path):
    with pytest.raises(ValueError, match="mesh: mesh file not found"):
        body_from_config(tmp_path / "nothing.stl", draft=0.1)


def test_open_mesh_reports_its_open_edges(tmp_path):
    mesh = box_mesh(1.0, 0.4, 0.3)
    broken = trimesh.Trimesh(mesh.vertices, mesh.faces[:-1], process=False)
    path = tmp_path / "open.stl"
    broken.export(path)
    with pytest.raises(ValueError, match=r"mesh: mesh is not watertight: 3 open \(boundary\) edges"):
        body_from_config(path, draft=0.1)


def test_inconsistent_winding_is_refused():
    mesh = box_mesh(1.0, 0.4, 0.3)
    faces = mesh.faces.copy()
    faces[0] = faces[0][::-1]
    with pytest.raises(ValueError, match="not consistently wound"):
        load_mesh(trimesh.Trimesh(mesh.vertices, faces, process=False))


def test_self_intersecting_mesh_is_refused():
    a = box_mesh(1.0, 0.4, 0.3)
    b = box_mesh(0.5, 0.2, 0.6)
    b.apply_translation((0.3, -0.1, 0.05))
    both = trimesh.util.concatenate([a, b])  # each part closed, together they cross
    assert count_self_intersections(both) > 0
    with pytest.raises(ValueError, match="self-intersecting"):
        load_mesh(both)
    assert count_self_intersections(wigley_mesh(n_length=24, n_draft=12)) == 0


def test_inside_out_mesh_is_turned_outward():
    mesh = box_mesh(1.0, 0.4, 0.3)
    mesh.invert()
    assert load_mesh(mesh).volume == pytest.approx(0.12)


def test_body_heavier_than_its_displacement_is_refused():
    with pytest.raises(ValueError, match="mass: .* exceeds the displacement .* it would sink"):
        body_from_config(box_mesh(1.0, 0.4, 0.3), mass=121.0, cog=(0, 0.1, 0), dim=3, dx=0.05)
    with pytest.raises(ValueError, match="mass: .* exceeds the displacement"):
        body_from_config(box_mesh(1.0, 0.4, 0.3), mass=301.0, cog=(0, 0.1, 0), dim=2, dx=0.05)


def test_body_thinner_than_two_kernel_supports_is_warned_about():
    box = np.array([[-0.1, 0.0], [0.1, 0.0], [0.1, 0.1], [-0.1, 0.1]])  # 0.1 m thick
    with pytest.warns(UserWarning, match="body: the hull is 5.0 particle spacings thick"):
        body_from_config(box, draft=0.05, dim=2, dx=0.02, h_factor=2.0)  # two supports = 8 dx
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        body_from_config(box, draft=0.05, dim=2, dx=0.01, h_factor=2.0)  # 10 spacings: no warning


def test_body_outside_the_tank_is_refused():
    with pytest.raises(ValueError, match="x: the body spans x = .* outside the tank"):
        body_from_config("hulls/box.toml", x=2.8, dx=0.02, tank=((0.0, -0.5), (3.0, 0.5)))
    with pytest.raises(ValueError, match="draft: the body spans y"):
        body_from_config("hulls/box.toml", x=1.5, dx=0.02, tank=((0.0, -0.05), (3.0, 0.5)))
    body = body_from_config("hulls/box.toml", x=1.5, dx=0.02, tank=((0.0, -0.5), (3.0, 0.5)))
    assert body.positions()[:, 0].min() > 0.99


@pytest.mark.parametrize("kwargs, key", [
    (dict(mass=40.0, draft=0.1), "mass"),
    (dict(), "mass"),
    (dict(draft=-0.1), "draft"),
    (dict(draft=0.1, dofs=("heave", "roll")), "dofs"),
    (dict(draft=0.1, dx=0.0), "dx"),
    (dict(draft=0.1, dim=4), "dim"),
    (dict(draft=0.1, spring={"heave": (1.0, 2.0, 3.0)}), "spring"),
    (dict(draft=0.1, spring={"twist": 1.0}), "spring"),
    (dict(draft=0.1, cog=(0.0, 0.29, 0.0), dim=3, dofs=("heave", "roll")), "cog"),  # G above the metacentre
    (dict(draft=0.35), "draft"),
])
def test_bad_arguments_are_named(kwargs, key):
    with pytest.raises(ValueError, match=rf"^{key}"):
        body_from_config(box_mesh(1.0, 0.4, 0.3), **{"cog": (0.0, 0.1, 0.0), "dx": 0.05, **kwargs})


def test_bad_polygons_are_named():
    with pytest.raises(ValueError, match="mesh: polygon is self-intersecting"):
        body_from_config(np.array([[0, 0], [1, 0], [0, 1], [0.5, 2.0]]), draft=0.1, dx=0.05)
    with pytest.raises(ValueError, match="polygon: expected an"):
        validate_polygon(np.zeros((2, 2)))


def test_unknown_metadata_key_is_named(tmp_path):
    (tmp_path / "hull.toml").write_text('mesh = "x.stl"\nbeam = 3\n')
    with pytest.raises(ValueError, match="beam: unknown key"):
        body_from_config(tmp_path / "hull.toml")


def test_box_particles_2d_form_the_lattice_and_close_the_surface():
    dx = 0.02
    poly = np.array([[-0.16, -0.1], [0.16, -0.1], [0.16, 0.06], [-0.16, 0.06]])
    bp = sample_polygon(poly, dx, n_layers=3)
    # layers at (k + 1/2) dx inside: exactly the Cartesian lattice of cell centres
    cells = (bp.positions - poly.min(axis=0)) / dx - 0.5
    np.testing.assert_allclose(cells, np.round(cells), atol=1e-9)
    assert len(np.unique(np.round(cells).astype(int), axis=0)) == bp.n
    assert bp.n == 16 * 8 - 10 * 2  # all but the 10 x 2 core cells deeper than 3 layers
    np.testing.assert_allclose(bp.surface_vector.sum(axis=0), 0.0, atol=1e-12)
    # hydrostatic check: -Σ p S with p = -ρ g y at the surface points gives ρ g A (Archimedes)
    surface_points = bp.positions + bp.surface_offset
    layer0 = bp.layer == 0
    p = -1000.0 * 9.81 * surface_points[layer0, 1]
    force = -(p[:, None] * bp.surface_vector[layer0]).sum(axis=0)
    area = 0.32 * 0.16
    assert force[1] == pytest.approx(1000.0 * 9.81 * area, rel=1e-9)


@pytest.mark.parametrize("arc_points", [4, 16, 64])
def test_finely_faceted_2d_curve_is_sampled_at_the_spacing_not_at_every_facet(arc_points):
    """A box with rounded bilges (radius 2 dx) drawn with 4 … 64 points per quarter circle: its outermost
    layer holds one particle per dx of the layer's own perimeter (not one per facet), the whole body about
    one particle per dx² of the ring it fills, and the surface vectors close."""
    from fsiwave.bodies.hullforms import rounded_box_outline

    dx, radius = 0.02, 0.04
    outline = rounded_box_outline(0.3, 0.16, radius, arc_points=arc_points)
    bp = sample_polygon(outline, dx, n_layers=3)
    depth = 0.5 * dx  # layer 0: the outline moved in by dx/2; its bilge arcs have radius r - dx/2
    perimeter = 2 * (0.3 - 2 * depth) + 2 * (0.16 - 2 * depth) - 2 * (2 - np.pi / 2) * (radius - depth)
    assert abs(np.count_nonzero(bp.layer == 0) - perimeter / dx) <= 2
    ring = 0.3 * 0.16 - 2 * (1 - np.pi / 4) * radius ** 2 - (0.3 - 6 * dx) * (0.16 - 6 * dx)
    assert bp.n * dx ** 2 == pytest.approx(ring, rel=0.06)
    np.testing.assert_allclose(bp.surface_vector.sum(axis=0), 0.0, atol=1e-12)


def test_mesh_particles_3d_cover_the_surface_and_stay_inside():
    mesh = box_mesh(0.3, 0.2, 0.12)
    dx = 0.02
    bp = sample_mesh(mesh, dx, n_layers=3)
    layer0 = bp.layer == 0
    # each face passes its exact area vector on: the outward parts per axis are the face areas
    s = bp.surface_vector
    for axis, area in ((0, 0.2 * 0.12), (1, 0.3 * 0.2), (2, 0.3 * 0.12)):
        assert s[s[:, axis] > 0, axis].sum() == pytest.approx(area, rel=1e-12)
    np.testing.assert_allclose(s.sum(axis=0), 0.0, atol=1e-12)
    # Archimedes from the surface pressure integral of a linear field (approximate at edges)
    p = -1000.0 * 9.81 * (bp.positions + bp.surface_offset)[:, 1]
    force = -(p[:, None] * s).sum(axis=0)
    assert force[1] == pytest.approx(1000.0 * 9.81 * mesh.volume, rel=0.02)
    assert np.all(winding_number(bp.positions, mesh.triangles) > 0.5)
    # spacing close to dx: the number per layer-0 matches area / dx^2 within 25 %
    assert layer0.sum() == pytest.approx(mesh.area / dx ** 2, rel=0.25)
    particles = bp.to_particles(rho0=1000.0, group=2)
    assert np.all(particles.kind == BODY) and np.all(particles.group == 2)
    assert particles.mass[0] == pytest.approx(1000.0 * dx ** 3)


def test_lattice_particles_fill_a_box_like_the_fluid_lattice():
    # sides multiples of dx: the nodes are the fluid lattice's, (i + 1/2) dx from the faces, volume dx^3 each
    dx, n_layers = 0.02, 3
    mesh = box_mesh(0.32, 0.2, 0.14)
    bp = lattice_mesh(mesh, dx, n_layers=n_layers)
    lo = np.asarray(mesh.bounds[0])
    cells = (bp.positions - lo) / dx - 0.5
    np.testing.assert_allclose(cells, np.round(cells), atol=1e-9)
    shell = 16 * 10 * 7 - (16 - 2 * n_layers) * (10 - 2 * n_layers) * (7 - 2 * n_layers)
    assert bp.n == shell
    # the layer index is the lattice distance to the nearest face
    last = np.round(mesh.extents / dx).astype(int) - 1
    to_face = np.min(np.column_stack([cells, last - cells]), axis=1)
    np.testing.assert_array_equal(bp.layer, np.round(to_face).astype(int))
    s = bp.surface_vector
    ex = mesh.extents
    for axis, area in ((0, ex[1] * ex[2]), (1, ex[0] * ex[2]), (2, ex[0] * ex[1])):
        assert s[s[:, axis] > 0, axis].sum() == pytest.approx(area, rel=1e-12)
    assert np.all(s[bp.layer > 0] == 0)
    # Archimedes from the surface pressure integral of a hydrostatic field at the represented points: exact on
    # the faces, first-order in dx where an edge particle's area (and mean offset) spans two faces
    errors = []
    for spacing in (dx, dx / 2):
        lay = lattice_mesh(mesh, spacing, n_layers=n_layers)
        p = -1000.0 * 9.81 * (lay.positions + lay.surface_offset)[:, 1]
        errors.append(abs(-(p[:, None] * lay.surface_vector).sum(axis=0)[1] / (1000.0 * 9.81 * mesh.volume) - 1))
    assert errors[0] < 0.03 and errors[1] < 0.6 * errors[0]


@pytest.mark.parametrize("radius,n_layers", [(0.15, 2), (0.15, 3), (0.2, 2), (0.2, 3)])
def test_lattice_particles_of_a_sphere_hold_its_shell_volume(radius, n_layers):
    # the particles' volume n dx^3 is the exact volume of the shell n_layers dx thick under the surface, to the
    # lattice's quantisation (measured within 3.6 %; the surface sampling is 1-17 % over on these spheres)
    dx = 0.02
    mesh = trimesh.creation.icosphere(subdivisions=4, radius=radius)
    bp = lattice_mesh(mesh, dx, n_layers=n_layers)
    assert np.all(winding_number(bp.positions, mesh.triangles) > 0.5)
    np.testing.assert_allclose(bp.surface_vector.sum(axis=0), 0.0, atol=1e-12)
    r = (3 * mesh.volume / (4 * np.pi)) ** (1 / 3)
    shell = 4 / 3 * np.pi * (r ** 3 - (r - n_layers * dx) ** 3)
    assert bp.n * dx ** 3 == pytest.approx(shell, rel=0.04)
    assert np.all(bp.layer[np.linalg.norm(bp.positions, axis=1) < r - dx - 0.2 * dx] > 0)


@pytest.mark.parametrize("hull", ["box", "wigley", "ship"])
def test_body_from_hull_metadata_2d_and_3d(hull):
    for dim, dx in ((2, 0.01), (3, 0.02)):
        body = body_from_config(f"hulls/{hull}.toml", dim=dim, dx=dx, dofs=("heave", "pitch"))
        eq = body.hydrostatics
        assert np.max(np.abs(eq.residual[[0, 2]])) < 1e-7  # displacement and trim balance (roll is held)
        assert eq.hydrostatics.buoyancy == pytest.approx(body.mass * 9.81, rel=1e-7)
        particles = body.particles()
        assert particles.dim == dim and particles.n == body.layout.n
        # the G of the placed body is where the equilibrium put it
        np.testing.assert_allclose(body.x, eq.cog_position, atol=1e-12)


def test_hull_half_length_is_half_the_hulls_extent_along_the_tank_in_2d_and_3d():
    from fsiwave.scenes.body import hull_half_length

    for dim in (2, 3):  # 2D: the section polygon; 3D: the mesh
        body = body_from_config(box_mesh(0.32, 0.2, 0.2), draft=0.1, cog=(0, 0.05, 0), dim=dim, dx=0.02)
        assert hull_half_length(body) == pytest.approx(0.16, abs=1e-12)
