"""Linear (Airy) progressive waves in finite or infinite depth.

Conventions: x along the channel, y up, still surface y = 0, bottom y = -h. The surface elevation is
eta(x, t) = a cos(k x - omega t) = Re(a e^{i(kx - omega t)}); every profile function returns the complex
amplitude F(y) of a field f(x, y, t) = Re(F(y) e^{i(kx - omega t)}). Particle displacements (xi_x, xi_y) are
the time integrals of (u, v): xi = i u / omega. In the pedal convention of the paper the bottom moves with
(chi, zeta) = Re(i x_b e^{i(kx - wt)}, y_b e^{i(kx - wt)}), so the orbit of a deep-water wave at depth y is
x_b = y_b = a e^{k y}.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.theory._validation import real_array, scalar_or_array
from fsiwave.theory.dispersion import group_speed



@dataclass(frozen=True)
class AiryWave:
    """A linear progressive wave of amplitude ``amplitude`` (m) and wavenumber ``k`` (rad/m) in depth ``h``
    (m; ``inf`` for deep water) under gravity ``g`` (m/s^2). Derived quantities are properties; the depth
    profiles (functions of y in m, -h <= y <= 0) return complex amplitudes in the module's convention."""

    h: float
    k: float
    amplitude: float
    g: float = GRAVITY

    @property
    def deep(self) -> bool:
        """True for the infinite-depth form (h = inf)."""
        return bool(np.isinf(self.h))

    @property
    def kh(self) -> float:
        """Dimensionless depth k h (inf for deep water)."""
        return self.k * self.h

    @property
    def omega(self) -> float:
        """Angular frequency (rad/s) from omega^2 = g k tanh(k h)."""
        return float(np.sqrt(self.g * self.k * (1.0 if self.deep else np.tanh(self.kh))))

    @property
    def period(self) -> float:
        """Wave period (s)."""
        return 2.0 * np.pi / self.omega

    @property
    def frequency(self) -> float:
        """Frequency (Hz)."""
        return self.omega / (2.0 * np.pi)

    @property
    def wavelength(self) -> float:
        """Wavelength (m)."""
        return 2.0 * np.pi / self.k

    @property
    def phase_speed(self) -> float:
        """Phase speed omega / k (m/s)."""
        return self.omega / self.k

    @property
    def group_speed(self) -> float:
        """Group speed (m/s)."""
        return float(group_speed(self.k, self.h, self.g))

    @property
    def steepness(self) -> float:
        """Wave steepness H / lambda = 2 a / lambda."""
        return 2.0 * self.amplitude / self.wavelength

    # Depth functions, written with decaying exponentials only so that large k h cannot overflow:
    # cosh k(y+h) / sinh kh = (e^{ky} + e^{-k(y+2h)}) / (1 - e^{-2kh}), and similarly for the others.
    def _depth_functions(self, y):
        y = real_array("y", y)
        depth = self.h if not self.deep else np.inf
        if np.any(y > 0) or np.any(y < -depth):
            raise ValueError(f"y must lie in [-h, 0] = [{-depth}, 0]")
        up = np.exp(self.k * y)
        if self.deep:
            return up, up, up, up
        down = np.exp(-self.k * (y + 2.0 * self.h))
        e2 = np.exp(-2.0 * self.k * self.h)
        cosh_over_sinh = (up + down) / (1.0 - e2)
        sinh_over_sinh = (up - down) / (1.0 - e2)
        cosh_over_cosh = (up + down) / (1.0 + e2)
        sinh_over_cosh = (up - down) / (1.0 + e2)
        return cosh_over_sinh, sinh_over_sinh, cosh_over_cosh, sinh_over_cosh

    def u(self, y):
        """Complex amplitude (m/s) of the horizontal velocity: a omega cosh k(y+h) / sinh kh."""
        return scalar_or_array(self.amplitude * self.omega * self._depth_functions(y)[0] + 0j)

    def v(self, y):
        """Complex amplitude (m/s) of the vertical velocity: -i a omega sinh k(y+h) / sinh kh."""
        return scalar_or_array(-1j * self.amplitude * self.omega * self._depth_functions(y)[1])

    def potential(self, y):
        """Complex amplitude (m^2/s) of the velocity potential: -i (g a / omega) cosh k(y+h) / cosh kh."""
        return scalar_or_array(-1j * self.g * self.amplitude / self.omega * self._depth_functions(y)[2])

    def pressure(self, y, rho=WATER_DENSITY):
        """Complex amplitude (Pa) of the dynamic pressure (total minus hydrostatic) for density ``rho``
        (kg/m^3): rho g a cosh k(y+h) / cosh kh."""
        rho = float(real_array("rho", rho, positive=True))
        return scalar_or_array(rho * self.g * self.amplitude * self._depth_functions(y)[2] + 0j)

    def displacement(self, y):
        """Complex amplitudes (xi_x, xi_y) (m) of the particle displacement about the mean position at depth y:
        (i a cosh k(y+h)/sinh kh, a sinh k(y+h)/sinh kh)."""
        c_s, s_s, _, _ = self._depth_functions(y)
        return scalar_or_array(1j * self.amplitude * c_s), scalar_or_array(self.amplitude * s_s + 0j)

    def orbit_semi_axes(self, y):
        """Particle-orbit semi-axes (horizontal, vertical) (m) at mean depth y: a cosh k(y+h)/sinh kh and
        a sinh k(y+h)/sinh kh (both a e^{ky} in deep water)."""
        c_s, s_s, _, _ = self._depth_functions(y)
        return scalar_or_array(self.amplitude * c_s), scalar_or_array(self.amplitude * s_s)

    def pedal_orbit(self, y):
        """The orbit at depth y in the pedal convention (x_b, y_b) (m), chi = Re(i x_b E), zeta = Re(y_b E),
        E = e^{i(kx - omega t)}: identical to ``orbit_semi_axes`` for this wave."""
        return self.orbit_semi_axes(y)

    def elevation(self, x, t):
        """Surface elevation eta(x, t) = a cos(k x - omega t) (m) at position x (m) and time t (s)."""
        x = real_array("x", x)
        t = real_array("t", t)
        return scalar_or_array(self.amplitude * np.cos(self.k * x - self.omega * t))

    def velocity(self, x, y, t):
        """Real velocity field (u, v) (m/s) at (x, y) (m) and time t (s), evaluated at the mean positions."""
        phase = np.exp(1j * (self.k * real_array("x", x) - self.omega * real_array("t", t)))
        return scalar_or_array(np.real(self.u(y) * phase)), scalar_or_array(np.real(self.v(y) * phase))


def airy(h, k, amplitude, g=GRAVITY, deep=False) -> AiryWave:
    """The linear Airy wave of wavenumber ``k`` (rad/m, > 0) and amplitude ``amplitude`` (m, >= 0) in depth
    ``h`` (m, > 0; ``inf`` means deep water) under gravity ``g`` (m/s^2). ``deep=True`` selects the
    infinite-depth form regardless of ``h`` (the profiles then decay as e^{ky} and omega^2 = g k)."""
    h = float(real_array("h", h, positive=True, allow_inf=True))
    k = float(real_array("k", k, positive=True))
    amplitude = float(real_array("amplitude", amplitude, nonnegative=True))
    g = float(real_array("g", g, positive=True))
    return AiryWave(h=np.inf if deep else h, k=k, amplitude=amplitude, g=g)


def airy_deep(k, amplitude, g=GRAVITY) -> AiryWave:
    """The deep-water Airy wave (omega^2 = g k, profiles e^{ky}) of wavenumber ``k`` (rad/m) and amplitude
    ``amplitude`` (m)."""
    return airy(np.inf, k, amplitude, g)


def orbit_ellipse(xi_x, xi_y):
    """Semi-axes and orientation of the ellipse traced by the displacement Re((xi_x, xi_y) e^{-i omega t}) for
    complex amplitudes ``xi_x``, ``xi_y`` (any length unit, broadcast). Returns (major, minor, angle) with
    major >= minor >= 0 in the same unit and ``angle`` (rad, in (-pi/2, pi/2]) of the major axis from +x.
    ``minor`` is signed: > 0 for counter-clockwise motion (x towards y), < 0 for clockwise."""
    xi_x = np.asarray(xi_x, dtype=complex)
    xi_y = np.asarray(xi_y, dtype=complex)
    # Position = Re(xi) cos(wt) + Im(xi) sin(wt): the columns of a real 2x2 matrix whose singular values are
    # the semi-axes; closed form via the invariants (trace of M M^T, det M).
    a, b = xi_x.real, xi_x.imag
    c, d = xi_y.real, xi_y.imag
    s = a * a + b * b + c * c + d * d
    det = a * d - b * c
    disc = np.sqrt(np.maximum(s * s - 4.0 * det * det, 0.0))
    major = np.sqrt(np.maximum(0.5 * (s + disc), 0.0))
    minor_abs = np.sqrt(np.maximum(0.5 * (s - disc), 0.0))
    # Major-axis direction: eigenvector of M M^T = [[a^2+b^2, ac+bd], [ac+bd, c^2+d^2]].
    angle = 0.5 * np.arctan2(2.0 * (a * c + b * d), (a * a + b * b) - (c * c + d * d))
    # Counter-clockwise when d/dt of the angle is positive: with position = (a, c) cos + (b, d) sin,
    # the signed area rate is proportional to a d - b c.
    minor = np.where(det >= 0, minor_abs, -minor_abs)
    return scalar_or_array(major), scalar_or_array(minor), scalar_or_array(angle)
