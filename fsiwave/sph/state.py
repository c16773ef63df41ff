"""Particle state of the SPH solver as a structure of arrays.

Every array is contiguous, float64 unless stated, and ordered so that the
particles of one kind form contiguous blocks (fluid first, then fixed walls,
then prescribed-motion walls, then rigid-body particles) — the neighbour
search re-sorts a private index by cell, never this public order, so indices
handed to motions and bodies stay valid for the whole run.

Vectors are stored as ``(N, dim)`` arrays, dim = 2 (x, y) or 3 (x, y, z);
y is up, z across the tank in 3D.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

FLUID = 0
"""Kind code of a fluid particle (integrated by the solver)."""
WALL = 1
"""Kind code of a fixed wall particle (Adami-type dummy particle)."""
MOVING = 2
"""Kind code of a wall particle whose position/velocity/acceleration is prescribed each step."""
BODY = 3
"""Kind code of a rigid-body boundary particle (its motion comes from the body dynamics)."""

KIND_NAMES = {FLUID: "fluid", WALL: "wall", MOVING: "moving", BODY: "body"}


@dataclass
class Particles:
    """All particles of a scene.

    Attributes (N particles, dim dimensions; SI units):
      pos (N, dim) m; vel (N, dim) m/s; acc (N, dim) m/s^2 (prescribed acceleration of
      boundary particles, used by the wall pressure extrapolation; zero for fluid);
      rho (N,) kg/m^3; pressure (N,) Pa; mass (N,) kg (per metre of breadth in 2D);
      kind (N,) int32 codes FLUID/WALL/MOVING/BODY; ids (N,) int64 stable identifiers;
      normal (N, dim) outward wall normal pointing into the fluid (zero for fluid, optional);
      group (N,) int32: index of the motion or body that drives a MOVING/BODY particle, -1 otherwise.
    """

    pos: np.ndarray
    vel: np.ndarray
    rho: np.ndarray
    pressure: np.ndarray
    mass: np.ndarray
    kind: np.ndarray
    ids: np.ndarray = None
    acc: np.ndarray = None
    normal: np.ndarray = None
    group: np.ndarray = None

    def __post_init__(self):
        n, dim = self.pos.shape
        if dim not in (2, 3):
            raise ValueError(f"pos: expected shape (N, 2) or (N, 3), got {self.pos.shape}")
        if self.ids is None:
            self.ids = np.arange(n, dtype=np.int64)
        if self.acc is None:
            self.acc = np.zeros((n, dim))
        if self.normal is None:
            self.normal = np.zeros((n, dim))
        if self.group is None:
            self.group = np.full(n, -1, dtype=np.int32)
        for name in ("vel", "acc", "normal"):
            if getattr(self, name).shape != (n, dim):
                raise ValueError(f"{name}: expected shape {(n, dim)}, got {getattr(self, name).shape}")
        for name in ("rho", "pressure", "mass", "kind", "ids", "group"):
            if getattr(self, name).shape != (n,):
                raise ValueError(f"{name}: expected shape {(n,)}, got {getattr(self, name).shape}")

    @property
    def n(self) -> int:
        """Number of particles."""
        return self.pos.shape[0]

    @property
    def dim(self) -> int:
        """Number of space dimensions (2 or 3)."""
        return self.pos.shape[1]

    def of_kind(self, kind: int) -> np.ndarray:
        """Indices of the particles of one kind code (FLUID, WALL, MOVING, BODY)."""
        return np.flatnonzero(self.kind == kind)

    @staticmethod
    def concatenate(blocks: list["Particles"]) -> "Particles":
        """Join particle blocks into one set, renumbering ids 0..N-1."""
        fields = {}
        for name in ("pos", "vel", "rho", "pressure", "mass", "kind", "acc", "normal", "group"):
            fields[name] = np.concatenate([getattr(b, name) for b in blocks])
        fields["kind"] = fields["kind"].astype(np.int32)
        fields["group"] = fields["group"].astype(np.int32)
        return Particles(**fields)


@dataclass
class DrivenGroup:
    """Interface of anything that prescribes the motion of a block of boundary particles.

    A prescribed wall motion (pedal bottom, piston, flap) or a rigid body
    implements ``kinematics(t) -> (pos, vel, acc)``, three ``(len(indices), dim)``
    arrays at physical time ``t`` (s). A rigid body additionally receives the
    fluid force on each of its particles through ``receive_forces`` (N per metre
    in 2D) once per step. This base class is a fixed wall that never moves.
    """

    indices: np.ndarray
    reference_pos: np.ndarray
    extra: dict = field(default_factory=dict)

    def kinematics(self, t: float):
        """Position, velocity and acceleration of the driven particles at time ``t``."""
        zeros = np.zeros_like(self.reference_pos)
        return self.reference_pos.copy(), zeros, zeros.copy()
