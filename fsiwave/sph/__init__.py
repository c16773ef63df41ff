"""fsiwave.sph: a dimension-generic weakly-compressible SPH solver (numpy + numba).

Public API: :class:`Particles`, :class:`DrivenGroup`, kind codes FLUID/WALL/MOVING/BODY,
:class:`SPHParams`, :class:`Solver`, :func:`sound_speed`, :func:`fluid_block`, :func:`wall_block`.
"""

import os

# Worker threads that sleep instead of spinning at the end of a parallel loop: the machines these runs
# share are often oversubscribed, where spinning siblings make a 2-thread step 6x slower than a serial
# one (measured); on an idle machine the cost is a few microseconds per loop. Set before numba loads its
# OpenMP layer; an explicit user setting wins.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from .builders import fluid_block, wall_block  # noqa: E402
from .params import SPHParams, sound_speed  # noqa: E402
from .solver import Solver  # noqa: E402
from .state import BODY, FLUID, MOVING, WALL, DrivenGroup, Particles  # noqa: E402

__all__ = ["Particles", "DrivenGroup", "FLUID", "WALL", "MOVING", "BODY", "SPHParams", "Solver", "sound_speed",
           "fluid_block", "wall_block"]
