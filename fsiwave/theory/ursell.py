"""Ursell's (1949) multipole solution for a heaving half-immersed circle in deep water.

An independent reference for the panel method of :mod:`fsiwave.theory.bem2d` (it shares no code with it):
a wave source at the centre plus multipoles that each satisfy the free-surface condition, fitted to the
body condition by least squares.
"""

from __future__ import annotations

import numpy as np
from scipy import special

__all__ = ["ursell_semicircle_heave"]


def ursell_semicircle_heave(kr: float, n_multipoles: int = 16, n_colloc: int = 60) -> tuple:
    """Heave added mass A/(ρπa²/2) and damping B/(ρπa²ω/2) of a half-immersed circle in deep water,
    K a = ω² a / g = kr, by Ursell's multipole expansion: a wave source at the centre plus the
    multipoles cos(2mθ)/r^{2m} + K cos((2m-1)θ)/((2m-1) r^{2m-1}) (θ from the downward vertical), each
    satisfying the free-surface condition, fitted to the body condition by least squares."""
    a, big_k = 1.0, kr
    theta = (np.arange(n_colloc) + 0.5) / n_colloc * np.pi / 2

    def source(r, t):
        # PV ∫ e^{k z}/(k - K) dk (z = y + ix, x >= 0) = e^{Kz}(E1(Kz) + iπ); outgoing wave term iπ e^{Ky}cos Kx
        x, y = r * np.sin(t), -r * np.cos(t)
        z = y + 1j * x
        pv = np.exp(big_k * z) * (special.exp1(big_k * z) + 1j * np.pi)
        dpv = -1.0 / z + big_k * pv
        wave = 1j * np.pi * np.exp(big_k * y)
        value = pv.real + wave * np.cos(big_k * x)
        dx = -dpv.imag - wave * big_k * np.sin(big_k * x)
        dy = dpv.real + wave * big_k * np.cos(big_k * x)
        return value, np.sin(t) * dx - np.cos(t) * dy

    m = np.arange(1, n_multipoles + 1)[None, :]
    tt = theta[:, None]
    multipole_dr = -2 * m * np.cos(2 * m * tt) / a ** (2 * m + 1) - big_k * np.cos((2 * m - 1) * tt) / a ** (2 * m)
    matrix = np.hstack([source(a, theta)[1][:, None], multipole_dr])
    # heave with unit upward velocity: ∂φ/∂r = -cos θ on r = a
    coef, *_ = np.linalg.lstsq(matrix, -np.cos(theta).astype(complex), rcond=None)
    xg, wg = np.polynomial.legendre.leggauss(64)
    tg, wg = (xg + 1) * np.pi / 4, wg * np.pi / 4
    mg = np.cos(2 * m * tg[:, None]) + big_k / (2 * m - 1) * np.cos((2 * m - 1) * tg[:, None])
    phi = coef[0] * source(a, tg)[0] + mg @ coef[1:]
    integral = 2 * a * np.sum(wg * phi * np.cos(tg))  # ∫ φ n_y ds over the wetted half circle
    return integral.real / (np.pi / 2), integral.imag / (np.pi / 2)
