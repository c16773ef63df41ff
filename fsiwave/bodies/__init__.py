"""Floating rigid bodies: hull meshes, hydrostatics, boundary particles and rigid-body dynamics.

Axes and names follow the tank: x along (bow towards +x), y up, z across;
DOFs surge (x), heave (y), sway (z), roll (about x), pitch (about z), yaw
(about y).  trimesh is used only inside this package.  See docs/bodies.md.
"""

from .build import HullSpec, body_from_config, check_inside_tank, load_hull_spec, outside_body, placed_outline
from .frames import DOF_NAMES, DOFS_2D, attitude_angles, attitude_matrix
from .hullforms import box_mesh, ship_mesh, wigley_mesh
from .hydrostatics import (Equilibrium, Hydrostatics, equilibrium_2d, equilibrium_3d, hydrostatics_2d, hydrostatics_3d,
                           hydrostatics_at_pose)
from .mesh import count_self_intersections, load_mesh, validate_mesh
from .particles import BodyParticles, lattice_mesh, sample_mesh, sample_polygon
from .recorder import BodyRecorder
from .rigid import COLUMNS, VELOCITY_COLUMNS, ForcedOscillation, LinearSpring, RigidBody
from .section import hull_section, validate_polygon

__all__ = [
    "HullSpec", "body_from_config", "check_inside_tank", "load_hull_spec", "outside_body", "placed_outline",
    "DOF_NAMES", "DOFS_2D", "attitude_angles", "attitude_matrix",
    "box_mesh", "ship_mesh", "wigley_mesh",
    "Equilibrium", "Hydrostatics", "equilibrium_2d", "equilibrium_3d", "hydrostatics_2d", "hydrostatics_3d",
    "hydrostatics_at_pose",
    "count_self_intersections", "load_mesh", "validate_mesh",
    "BodyParticles", "lattice_mesh", "sample_mesh", "sample_polygon",
    "BodyRecorder", "COLUMNS", "VELOCITY_COLUMNS", "ForcedOscillation", "LinearSpring", "RigidBody",
    "hull_section", "validate_polygon",
]
