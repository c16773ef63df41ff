"""The one JIT policy of every numba kernel in fsiwave.

Every compiled function is declared with :func:`jit`, so the flags live here only:

- ``cache=True``: compiled code is kept on disk beside the module and reused by the next process.
- ``error_model="numpy"``: a division by zero gives inf/nan as in numpy instead of raising, which keeps
  the particle loops free of exception branches.
- ``fastmath`` = :data:`FASTMATH`: LLVM may reassociate floating-point sums, which lets it vectorise the
  neighbour loops (1.4-1.6x the particle-steps/s of strict IEEE order, benchmarks/bench_sph.py). The other
  fast-math flags stay off. ``nnan``/``ninf`` would let LLVM delete the kernels' own ``isfinite`` checks
  (the solver's divergence test); and reassociation together with contraction (``contract``) or
  approximate functions (``afn``), as in numba's ``fastmath=True``, made a run's results depend on
  whether its kernels were compiled in the running process or loaded from numba's cache (numba optimises
  a parallel loop differently in the two cases). With reassociation alone both give the same bits
  (tests/test_determinism.py).
"""

from __future__ import annotations

import numba

FASTMATH = frozenset({"reassoc"})
"""The LLVM fast-math flags of every kernel (see the module text for why only these)."""


def jit(*, parallel: bool = False, inline: bool = False):
    """Decorator compiling a kernel with the project's flags; ``parallel`` enables ``numba.prange``
    loops, ``inline`` inlines the function into its callers at numba IR level (small scalar laws)."""
    return numba.njit(cache=True, error_model="numpy", fastmath=set(FASTMATH), parallel=parallel,
                      inline="always" if inline else "never")
