"""Incident/reflected wave separation from fixed probes at one known frequency.

The free surface near the probes is modelled as two linear progressive waves of the same frequency in
finite depth h (complex amplitudes of exp(i(kx - ωt)), see :mod:`fsiwave.analysis.harmonics`):

    η(x, t) = Re[(A_I e^{ik(x - x_ref)} + A_R e^{-ik(x - x_ref)}) e^{-iωt}]

with k from the finite-depth dispersion relation ω² = g k tanh(kh).  A_I travels towards +x, A_R towards
-x; the reflection coefficient is |A_R| / |A_I|.  With two probes this is the method of Goda & Suzuki
(1976); with three or more it is the least-squares method of Mansard & Funke (1980), here applied to the
harmonic amplitudes fitted at the known frequency (equivalent to their Fourier-component formulation).

Separation is singular when every probe spacing is a multiple of half a wavelength.  The conditioning is
measured by ``quality`` = sqrt(1 - c²), c = |Σ_p e^{2ikx_p}| / N: for two probes quality = |sin(kΔx)|;
errors in the probe amplitudes are amplified by about 1/quality.  Goda & Suzuki's recommended spacing
0.05 < Δx/λ < 0.45 corresponds to quality > sin(0.1π) ≈ 0.31; below that a warning is issued, and below
``min_quality`` (default 0.05) a ValueError is raised.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from fsiwave.analysis.harmonics import fit_harmonic
from fsiwave.constants import GRAVITY
from fsiwave.theory.dispersion import dispersion_k

__all__ = ["ReflectionResult", "wavenumber", "separation_quality", "separate_amplitudes",
           "separate_two_probes", "separate_three_probes", "GODA_QUALITY"]

#: quality = |sin kΔx| at the edge of Goda & Suzuki's recommended range 0.05 < Δx/λ < 0.45
GODA_QUALITY = float(np.sin(0.1 * np.pi))


def wavenumber(omega, depth, g=GRAVITY):
    """Wavenumber k (rad/m) of linear gravity waves of angular frequency ``omega`` (rad/s) in water of
    ``depth`` (m), from ω² = g k tanh(k h) (:func:`fsiwave.theory.dispersion_k`)."""
    if not np.all(np.isfinite(omega)) or np.any(np.asarray(omega) <= 0):
        raise ValueError(f"omega must be positive and finite (rad/s), got {omega}")
    if not np.isfinite(depth) or depth <= 0:
        raise ValueError(f"depth must be positive and finite (m), got {depth}")
    if not np.isfinite(g) or g <= 0:
        raise ValueError(f"g must be positive (m/s²), got {g}")
    return dispersion_k(omega, depth, g=g)


@dataclass(frozen=True)
class ReflectionResult:
    """Incident and reflected complex amplitudes (m, referred to ``x_reference``), reflection coefficient
    |A_R|/|A_I| (-), wavenumber k (rad/m), spacing ``quality`` (-, see module docstring), and
    ``residual`` = rms misfit of the probe amplitudes / |A_I| (-, 0 for two probes).  Arrays carry an
    optional trailing axis of separate records."""

    incident: complex | np.ndarray
    reflected: complex | np.ndarray
    reflection_coefficient: float | np.ndarray
    k: float
    quality: float
    residual: float | np.ndarray
    x_reference: float

    def incident_at(self, x):
        """Complex amplitude (m) of the incident wave at position(s) ``x`` (m)."""
        return self.incident * np.exp(1j * self.k * (np.asarray(x, dtype=float) - self.x_reference))

    def reflected_at(self, x):
        """Complex amplitude (m) of the reflected wave at position(s) ``x`` (m)."""
        return self.reflected * np.exp(-1j * self.k * (np.asarray(x, dtype=float) - self.x_reference))


def separation_quality(probe_x, k):
    """Conditioning of incident/reflected separation (-, 0 singular ... 1 ideal) for probes at
    ``probe_x`` (m) and wavenumber ``k`` (rad/m): sqrt(1 - |mean_p e^{2ikx_p}|²), = |sin kΔx| for two."""
    x = np.asarray(probe_x, dtype=float)
    c = np.abs(np.mean(np.exp(2j * k * x)))
    return float(np.sqrt(max(0.0, 1.0 - c * c)))


def separate_amplitudes(probe_x, amplitudes, k, x_reference=0.0, min_quality=0.05) -> ReflectionResult:
    """Separate incident and reflected waves from complex probe amplitudes (m) at positions ``probe_x`` (m).

    ``amplitudes`` has shape (n_probes,) or (n_probes, n_records); ``k`` (rad/m) is the wavenumber.  Two
    probes: exact solution (Goda & Suzuki 1976); three or more: least squares (Mansard & Funke 1980).
    Warns when the spacing is outside Goda's recommended range (quality < 0.31) and raises ValueError
    when quality < ``min_quality`` (probe spacings too close to multiples of half a wavelength).
    """
    x = np.asarray(probe_x, dtype=float)
    z = np.asarray(amplitudes, dtype=complex)
    if x.ndim != 1 or x.size < 2:
        raise ValueError(f"probe_x must list at least 2 probe positions, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("probe_x contains NaN or infinite values")
    if z.shape[0] != x.size or z.ndim > 2:
        raise ValueError(f"amplitudes must have shape (n_probes,) or (n_probes, n_records) with "
                         f"n_probes = {x.size}, got {z.shape}")
    if not np.all(np.isfinite(z)):
        raise ValueError("amplitudes contain NaN or infinite values")
    if not np.isfinite(k) or k <= 0:
        raise ValueError(f"k must be a positive wavenumber (rad/m), got {k}")
    quality = separation_quality(x, k)
    spacing = np.diff(np.sort(x)) / (2 * np.pi / k)
    if quality < min_quality:
        raise ValueError(f"probe spacing is (nearly) singular for separation: spacings/λ = "
                         f"{np.round(spacing, 4).tolist()} are close to multiples of 1/2 (quality "
                         f"{quality:.3g} < min_quality {min_quality}); move the probes")
    if quality < GODA_QUALITY:
        warnings.warn(f"probe spacing close to a singular spacing (multiples of λ/2): spacings/λ = "
                      f"{np.round(spacing, 4).tolist()}, quality {quality:.3g} < {GODA_QUALITY:.3g}; "
                      f"probe amplitude errors are amplified about {1 / quality:.1f} times",
                      stacklevel=2)
    xr = x - x_reference
    design = np.stack([np.exp(1j * k * xr), np.exp(-1j * k * xr)], axis=1)
    coef, *_ = np.linalg.lstsq(design, z, rcond=None)
    misfit = z - design @ coef
    a_i, a_r = coef[0], coef[1]
    rms = np.sqrt(np.mean(np.abs(misfit) ** 2, axis=0))
    with np.errstate(divide="ignore", invalid="ignore"):
        refl = np.abs(a_r) / np.abs(a_i)
        resid = rms / np.abs(a_i)

    def scalar(v):
        return v.item() if np.ndim(v) == 0 else v

    return ReflectionResult(incident=scalar(a_i), reflected=scalar(a_r), reflection_coefficient=scalar(refl),
                            k=float(k), quality=quality, residual=scalar(resid), x_reference=float(x_reference))


def _separate_records(t, signals, probe_x, omega, depth, g, t_start, t_end, x_reference, min_quality,
                      n_expected):
    signals = np.asarray(signals, dtype=float)
    x = np.asarray(probe_x, dtype=float)
    if x.ndim != 1 or (n_expected is not None and x.size != n_expected):
        raise ValueError(f"probe_x must list {n_expected} probe positions, got {x.shape}")
    if signals.ndim != 2 or signals.shape[1] != x.size:
        raise ValueError(f"signals must have shape (n_t, {x.size}) (one column per probe), got {signals.shape}")
    fit = fit_harmonic(t, signals, omega, t_start=t_start, t_end=t_end)
    k = float(wavenumber(omega, depth, g))
    return separate_amplitudes(x, fit.complex_amplitude, k, x_reference=x_reference, min_quality=min_quality)


def separate_two_probes(t, signals, probe_x, omega, depth, g=GRAVITY, t_start=None, t_end=None,
                        x_reference=0.0, min_quality=0.05) -> ReflectionResult:
    """Goda & Suzuki (1976) separation from two surface-elevation records.

    ``t`` (s, (n_t,)), ``signals`` (m, (n_t, 2)), ``probe_x`` (m, 2 positions), ``omega`` (rad/s),
    ``depth`` (m); the records are fitted at ω over [t_start, t_end] (s) with
    :func:`~fsiwave.analysis.harmonics.fit_harmonic`.  Amplitudes are referred to ``x_reference`` (m).
    """
    return _separate_records(t, signals, probe_x, omega, depth, g, t_start, t_end, x_reference,
                             min_quality, 2)


def separate_three_probes(t, signals, probe_x, omega, depth, g=GRAVITY, t_start=None, t_end=None,
                          x_reference=0.0, min_quality=0.05) -> ReflectionResult:
    """Mansard & Funke (1980) least-squares separation from three (or more) surface-elevation records.

    Same arguments as :func:`separate_two_probes` with ``signals`` of shape (n_t, n_probes), n_probes >= 3.
    The ``residual`` of the result measures how far the records are from two linear waves.
    """
    if np.asarray(probe_x).size < 3:
        raise ValueError("separate_three_probes needs at least 3 probe positions in probe_x")
    return _separate_records(t, signals, probe_x, omega, depth, g, t_start, t_end, x_reference,
                             min_quality, None)
