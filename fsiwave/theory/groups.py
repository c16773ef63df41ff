"""Dimensionless groups of the pedal-wavemaker theory and the effective viscosity of SPH artificial viscosity.

k_bar = k h, lambda_bar = lambda / h, omega_bar = omega / sqrt(g k), theta_bar = 2 nu k^2 / omega,
Theta_bar = 2 nu / sqrt(g h^3) = theta_bar omega_bar / k_bar^{3/2}.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY
from fsiwave.theory._validation import broadcast, real_array, scalar_or_array


@dataclass(frozen=True)
class PedalGroups:
    """The dimensionless groups of one pedal-tank configuration (floats or arrays)."""

    k_bar: object
    lambda_bar: object
    omega_bar: object
    theta_bar: object
    Theta_bar: object


def pedal_groups(h, wavelength, omega, nu, g=GRAVITY) -> PedalGroups:
    """The dimensionless groups (k_bar, lambda_bar, omega_bar, theta_bar, Theta_bar) for depth ``h`` (m),
    wavelength ``wavelength`` (m), angular frequency ``omega`` (rad/s) and kinematic viscosity ``nu``
    (m^2/s, >= 0) under gravity ``g`` (m/s^2). Broadcasts over arrays."""
    h = real_array("h", h, positive=True)
    wavelength = real_array("wavelength", wavelength, positive=True)
    omega = real_array("omega", omega, positive=True)
    nu = real_array("nu", nu, nonnegative=True)
    g = float(real_array("g", g, positive=True))
    h, wavelength, omega, nu = broadcast(h=h, wavelength=wavelength, omega=omega, nu=nu)
    k = 2.0 * np.pi / wavelength
    return PedalGroups(k_bar=scalar_or_array(k * h), lambda_bar=scalar_or_array(wavelength / h),
                       omega_bar=scalar_or_array(omega / np.sqrt(g * k)),
                       theta_bar=scalar_or_array(2.0 * nu * k * k / omega),
                       Theta_bar=scalar_or_array(2.0 * nu / np.sqrt(g * h**3)))


def k_bar(k, h):
    """Dimensionless wavenumber k h for ``k`` (rad/m) and depth ``h`` (m)."""
    return scalar_or_array(real_array("k", k, positive=True) * real_array("h", h, positive=True))


def lambda_bar(wavelength, h):
    """Dimensionless wavelength lambda / h for ``wavelength`` (m) and depth ``h`` (m)."""
    return scalar_or_array(real_array("wavelength", wavelength, positive=True) / real_array("h", h, positive=True))


def omega_bar(omega, k, g=GRAVITY):
    """Frequency relative to deep water, omega / sqrt(g k), for ``omega`` (rad/s) and ``k`` (rad/m)."""
    omega = real_array("omega", omega, positive=True)
    k = real_array("k", k, positive=True)
    return scalar_or_array(omega / np.sqrt(real_array("g", g, positive=True) * k))


def theta_bar(nu, k, omega):
    """Dimensionless viscosity theta_bar = 2 nu k^2 / omega (nu in m^2/s, k in rad/m, omega in rad/s); it is the
    deep-water viscous amplitude decay rate 2 nu k^2 per radian of wave phase."""
    nu = real_array("nu", nu, nonnegative=True)
    k = real_array("k", k, positive=True)
    omega = real_array("omega", omega, positive=True)
    return scalar_or_array(2.0 * nu * k * k / omega)


def Theta_bar(nu, h, g=GRAVITY):
    """Depth-based dimensionless viscosity Theta_bar = 2 nu / sqrt(g h^3) (nu in m^2/s, h in m), independent
    of the wave."""
    nu = real_array("nu", nu, nonnegative=True)
    h = real_array("h", h, positive=True)
    return scalar_or_array(2.0 * nu / np.sqrt(real_array("g", g, positive=True) * h**3))


def pedal_dimensional(h, lambda_bar, omega_bar, Theta_bar, g=GRAVITY):
    """The dimensional (wavelength (m), omega (rad/s), nu (m^2/s)) of a pedal tank of depth ``h`` (m) given its
    dimensionless lambda_bar = lambda/h, omega_bar = omega/sqrt(g k) and Theta_bar = 2 nu / sqrt(g h^3)."""
    h = real_array("h", h, positive=True)
    lam = real_array("lambda_bar", lambda_bar, positive=True)
    wbar = real_array("omega_bar", omega_bar, positive=True)
    tbar = real_array("Theta_bar", Theta_bar, nonnegative=True)
    g = float(real_array("g", g, positive=True))
    h, lam, wbar, tbar = broadcast(h=h, lambda_bar=lam, omega_bar=wbar, Theta_bar=tbar)
    wavelength = lam * h
    omega = wbar * np.sqrt(g * 2.0 * np.pi / wavelength)
    nu = 0.5 * tbar * np.sqrt(g * h**3)
    return scalar_or_array(wavelength), scalar_or_array(omega), scalar_or_array(nu)


def sph_effective_viscosity(alpha, smoothing_length, sound_speed, dim):
    """Kinematic viscosity (m^2/s) equivalent to the Monaghan artificial viscosity of coefficient ``alpha``
    (-) with smoothing length ``smoothing_length`` (m) and sound speed ``sound_speed`` (m/s):
    nu = alpha h c0 / 8 in 2D and alpha h c0 / 10 in 3D (``dim`` = 2 or 3)."""
    alpha = real_array("alpha", alpha, nonnegative=True)
    smoothing_length = real_array("smoothing_length", smoothing_length, positive=True)
    sound_speed = real_array("sound_speed", sound_speed, positive=True)
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim!r}")
    return scalar_or_array(alpha * smoothing_length * sound_speed / (8.0 if dim == 2 else 10.0))
