"""fsiwave.sph: a dimension-generic weakly-compressible SPH solver (numpy + numba).

Public API: :class:`Particles`, :class:`DrivenGroup`, kind codes FLUID/WALL/MOVING/BODY,
:class:`SPHParams`, :class:`Solver`, :func:`sound_speed`, :func:`fluid_block`, :func:`wall_block`.
"""

from .builders import fluid_block, wall_block
from .params import SPHParams, sound_speed
from .solver import Solver
from .state import BODY, FLUID, MOVING, WALL, DrivenGroup, Particles

__all__ = ["Particles", "DrivenGroup", "FLUID", "WALL", "MOVING", "BODY", "SPHParams", "Solver", "sound_speed",
           "fluid_block", "wall_block"]
