"""Input checks shared by the theory modules: every failure names the offending argument."""

from __future__ import annotations

import numpy as np


def real_array(name: str, value, *, positive: bool = False, nonnegative: bool = False,
               allow_inf: bool = False) -> np.ndarray:
    """``value`` as a float array; ValueError naming ``name`` if it is not real, is NaN, or breaks the sign rule."""
    if np.iscomplexobj(value) or isinstance(value, complex):
        raise ValueError(f"{name} must be real, got a complex value")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real number or array of real numbers, got {value!r}") from exc
    if np.any(np.isnan(arr)):
        raise ValueError(f"{name} contains NaN")
    if not allow_inf and np.any(np.isinf(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if positive and np.any(arr <= 0):
        raise ValueError(f"{name} must be > 0, got {_show(arr)}")
    if nonnegative and np.any(arr < 0):
        raise ValueError(f"{name} must be >= 0, got {_show(arr)}")
    return arr


def complex_array(name: str, value) -> np.ndarray:
    """``value`` as a complex array; ValueError naming ``name`` if it is not numeric, NaN or infinite."""
    try:
        arr = np.asarray(value, dtype=complex)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a (complex) number or array, got {value!r}") from exc
    if np.any(np.isnan(arr)):
        raise ValueError(f"{name} contains NaN")
    if np.any(np.isinf(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def broadcast(**arrays) -> tuple[np.ndarray, ...]:
    """Broadcast the named arrays together; ValueError naming them all if their shapes do not match."""
    try:
        return tuple(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{name} {np.shape(a)}" for name, a in arrays.items())
        raise ValueError(f"arguments have mismatched shapes: {shapes}") from None


def scalar_or_array(value: np.ndarray):
    """A 0-d array as a Python scalar (float or complex), anything else unchanged."""
    return value[()] if isinstance(value, np.ndarray) and value.ndim == 0 else value


def _show(arr: np.ndarray) -> str:
    return repr(arr[()]) if arr.ndim == 0 else f"an array with min {arr.min()!r}"
