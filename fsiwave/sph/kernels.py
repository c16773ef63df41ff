"""Smoothing kernels (scalar laws compiled with numba).

Both kernels have support radius 2h and are normalised in 2D and 3D.
Every function takes q = r/h; the normalisation factor sigma (1/m^dim)
is computed once per call of a neighbour loop by :func:`kernel_sigma`.

* Wendland C2 (Wendland 1995; Dehnen & Aly 2012):
  W = sigma (1 - q/2)^4 (2q + 1), sigma = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
* Cubic B-spline (Monaghan & Lattanzio 1985):
  W = sigma [1 - 3/2 q^2 + 3/4 q^3] (q < 1), sigma/4 (2 - q)^3 (1 <= q < 2),
  sigma = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D.

The gradient is returned as a factor F with grad_i W(r_ij) = F r_ij (r_ij = r_i - r_j),
F = (dW/dr)/r, which avoids a division by r in the loops.
"""

import math

from .jit import jit


WENDLAND = 0
CUBIC = 1


@jit(inline=True)
def kernel_sigma(kern, dim, h):
    """Normalisation factor sigma (1/m^dim) of kernel code ``kern`` in ``dim`` dimensions for smoothing length h (m)."""
    if kern == WENDLAND:
        if dim == 2:
            return 7.0 / (4.0 * math.pi * h * h)
        return 21.0 / (16.0 * math.pi * h * h * h)
    if dim == 2:
        return 10.0 / (7.0 * math.pi * h * h)
    return 1.0 / (math.pi * h * h * h)


# Both laws are written without data-dependent branches (max() clamps instead of `if q < ...`): the
# neighbour loops call them for every list entry, and a mispredicted branch costs more than the arithmetic.


@jit(inline=True)
def kernel_w(q, kern):
    """Kernel shape W/sigma at q = r/h (dimensionless, zero for q >= 2)."""
    if kern == WENDLAND:
        a = max(1.0 - 0.5 * q, 0.0)
        a2 = a * a
        return a2 * a2 * (2.0 * q + 1.0)
    a = max(2.0 - q, 0.0)
    b = max(1.0 - q, 0.0)
    return 0.25 * a * a * a - b * b * b


@jit(inline=True)
def kernel_f(q, kern):
    """Gradient factor h^2 (dW/dr)/(r sigma) at q = r/h (dimensionless, q > 0); grad W = sigma/h^2 * kernel_f * r_vec."""
    if kern == WENDLAND:
        a = max(1.0 - 0.5 * q, 0.0)
        return -5.0 * a * a * a
    a = max(2.0 - q, 0.0)
    b = max(1.0 - q, 0.0)
    return (3.0 * b * b - 0.75 * a * a) / max(q, 1e-12)
