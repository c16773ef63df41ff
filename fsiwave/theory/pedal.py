"""Linear viscous response of a channel whose no-slip bottom moves on pedal orbits, and its inverse (design).

Problem (see docs/theory.md for the derivation). A 2D layer of depth h, kinematic viscosity nu, still
surface y = 0, bottom y = -h, whose bottom points move with
    (chi, zeta) = Re(i x_b E, y_b E),   E = e^{i(kx - omega t)},
x_b and y_b being complex amplitudes (m). With u = grad(phi) + curl(psi z) = (phi_x + psi_y, phi_y - psi_x),
the linearised Navier-Stokes equations give Laplace's equation for phi, psi_t = nu lap(psi) (so psi ~ e^{+-m y},
m^2 = k^2 - i omega / nu, Re m > 0) and p / rho = -phi_t - g y. Writing phi = (omega/k) Phi(y) E and
psi = (omega/k) Psi(y) E with
    Phi = a1 e^{k y} + a2 e^{-k (y + h)},   Psi = (c1 / beta) e^{m y} + (c2 / alpha) e^{-m (y + h)},
alpha = m/k, beta = 1 - i/theta_bar, theta_bar = 2 nu k^2 / omega, every exponential is bounded by 1 on
[-h, 0], so nothing overflows for large kh or large |m| h (small nu), and the four unknowns (a1, a2, c1, c2)
(metres) are all of the order of the motion. The four conditions are the tangential and normal stress at the
surface (with the kinematic condition substituted for eta) and no-slip u = chi_t, v = zeta_t at the bottom;
eta = i Phi'(0)/k + Psi(0).

nu = 0 exactly is the inviscid limit of these equations: the boundary layers shrink to zero thickness, the
potential flow slips along the bottom (x_b then has no effect) and eta / y_b = 1 / (cosh kh - (g k/omega^2)
sinh kh). Profiles at nu = 0 are the slip (potential) values, also at y = -h.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from fsiwave.theory._validation import broadcast, complex_array, real_array, scalar_or_array
from fsiwave.theory.airy import orbit_ellipse
from fsiwave.theory.dispersion import dispersion_omega

PEDAL_MODES = ("deep-water", "free-wave")


def _groups(k, h, omega, nu, g):
    """Complex-safe nondimensional groups; ``omega`` may be complex (free-mode search)."""
    kbar = k * h
    omega_bar2 = omega**2 / (g * k)
    theta = 2.0 * nu * k * k / omega
    # theta * alpha = sqrt(theta (theta - 2i)), the branch with Re(alpha) > 0 for Re(theta) >= 0
    theta_alpha = np.sqrt(theta * (theta - 2j))
    inviscid = nu == 0
    safe_ta = np.where(inviscid, 1.0, theta_alpha)
    safe_theta = np.where(inviscid, 1.0, theta)
    alpha = np.where(inviscid, np.inf, safe_ta / safe_theta)
    inv_alpha = np.where(inviscid, 0.0, safe_theta / safe_ta)
    inv_beta = theta / (theta - 1j)
    alpha_over_beta = theta_alpha / (theta - 1j)
    beta_over_alpha = np.where(inviscid, 0.0, (theta - 1j) / safe_ta)
    e_k = np.exp(-kbar)
    with np.errstate(over="ignore", invalid="ignore"):
        e_m = np.where(inviscid, 0.0, np.exp(-kbar * np.where(inviscid, 1.0, alpha)))
    return dict(kbar=kbar, omega_bar2=omega_bar2, theta=theta, theta_alpha=theta_alpha, alpha=alpha,
                inv_alpha=inv_alpha, inv_beta=inv_beta, alpha_over_beta=alpha_over_beta,
                beta_over_alpha=beta_over_alpha, e_k=e_k, e_m=e_m)


def _system_matrix(gr):
    """The 4x4 matrix (rows: tangential stress, normal stress, bottom u, bottom v; columns a1, a2, c1, c2)."""
    w2, th, ta = gr["omega_bar2"], gr["theta"], gr["theta_alpha"]
    ek, em = gr["e_k"], gr["e_m"]
    one = np.ones_like(ek * w2 * em)
    rows = [
        [1j * one, -1j * ek * one, one, gr["beta_over_alpha"] * em],
        [w2 * (th - 1j) + 1j, ek * (w2 * (th - 1j) - 1j), (1.0 - 1j * w2 * ta) * gr["inv_beta"],
         em * (1.0 + 1j * w2 * ta) * gr["inv_alpha"]],
        [1j * ek * one, 1j * one, gr["alpha_over_beta"] * em, -one],
        [1j * ek * one, -1j * one, em * gr["inv_beta"], gr["inv_alpha"] * one],
    ]
    return np.stack([np.stack(np.broadcast_arrays(*r), axis=-1) for r in rows], axis=-2)


@dataclass(frozen=True)
class PedalResponse:
    """The linear response of the pedal channel: ``eta`` (complex surface amplitude, m; eta(x, t) =
    Re(eta e^{i(kx - omega t)})), ``gain`` = |eta| / max(|x_b|, |y_b|), ``phase`` = arg(eta / y_b) (rad; the
    surface crest leads the bottom's highest point by this phase; arg(eta / x_b) when y_b = 0), the inputs and
    the solved coefficients (a1, a2, c1, c2) (m). The profile methods take y (m, -h <= y <= 0) and return complex
    amplitudes; with array parameters the coefficient arrays broadcast against y by numpy's rules."""

    h: object
    wavelength: object
    omega: object
    nu: object
    x_b: object
    y_b: object
    g: float
    k: object
    eta: object
    gain: object
    phase: object
    coefficients: tuple
    condition_number: object

    def _fields(self, y):
        y = real_array("y", y)
        h = np.asarray(self.h)
        if np.any(y > 1e-12 * h) or np.any(y < -h * (1 + 1e-12)):
            raise ValueError("y must lie in [-h, 0]")
        gr = _groups(np.asarray(self.k), h, np.asarray(self.omega), np.asarray(self.nu), self.g)
        a1, a2, c1, c2 = self.coefficients
        s = y / h
        kbar = gr["kbar"]
        up = np.exp(kbar * s)
        down = np.exp(-kbar * (s + 1.0))
        inviscid = np.asarray(self.nu) == 0
        with np.errstate(over="ignore", invalid="ignore"):
            m_bar = np.where(inviscid, 1.0, kbar * gr["alpha"])
            m_up = np.where(inviscid, 0.0, np.exp(m_bar * s))
            m_down = np.where(inviscid, 0.0, np.exp(-m_bar * (s + 1.0)))
        phi = a1 * up + a2 * down  # Phi (m)
        dphi = a1 * up - a2 * down  # Phi' / k (m)
        psi = gr["inv_beta"] * c1 * m_up + gr["inv_alpha"] * c2 * m_down
        dpsi = gr["alpha_over_beta"] * c1 * m_up - c2 * m_down
        return phi, dphi, psi, dpsi

    def potential(self, y):
        """Complex amplitude of the velocity potential phi (m^2/s) at depth y (m)."""
        phi = self._fields(y)[0]
        return scalar_or_array(np.asarray(self.omega) / np.asarray(self.k) * phi)

    def stream_function(self, y):
        """Complex amplitude of the stream function psi (m^2/s) at depth y (m); u = phi_x + psi_y."""
        psi = self._fields(y)[2]
        return scalar_or_array(np.asarray(self.omega) / np.asarray(self.k) * psi)

    def u(self, y):
        """Complex amplitude (m/s) of the horizontal velocity at mean depth y (m)."""
        phi, _, _, dpsi = self._fields(y)
        return scalar_or_array(np.asarray(self.omega) * (1j * phi + dpsi))

    def v(self, y):
        """Complex amplitude (m/s) of the vertical velocity at mean depth y (m)."""
        _, dphi, psi, _ = self._fields(y)
        return scalar_or_array(np.asarray(self.omega) * (dphi - 1j * psi))

    def pressure(self, y, rho=WATER_DENSITY):
        """Complex amplitude (Pa) of the dynamic pressure p + rho g y = i omega rho phi at depth y (m) for density
        ``rho`` (kg/m^3)."""
        rho = float(real_array("rho", rho, positive=True))
        return scalar_or_array(1j * np.asarray(self.omega) * rho * np.asarray(self.potential(y)))

    def displacement(self, y):
        """Complex amplitudes (xi_x, xi_y) (m) of the particle displacement about mean depth y (m):
        xi = i (u, v) / omega; at y = -h (nu > 0) they equal the bottom motion (i x_b, y_b)."""
        phi, dphi, psi, dpsi = self._fields(y)
        return scalar_or_array(1j * (1j * phi + dpsi)), scalar_or_array(1j * (dphi - 1j * psi))

    def pedal_orbit(self, y):
        """The orbit at depth y in the pedal convention (x_b(y), y_b(y)) (m): displacement = Re(i x_b(y) E,
        y_b(y) E); for an Airy deep-water wave both equal a e^{ky}."""
        xi_x, xi_y = self.displacement(y)
        return scalar_or_array(-1j * np.asarray(xi_x)), xi_y

    def orbit_ellipse(self, y):
        """(major, minor, angle) of the particle orbit at mean depth y (m): semi-axes (m; minor < 0 for
        clockwise motion) and the major axis' angle from +x (rad)."""
        return orbit_ellipse(*self.displacement(y))


def _check_pedal_inputs(h, wavelength, omega, nu, g):
    h = real_array("h", h, positive=True)
    wavelength = real_array("wavelength", wavelength, positive=True)
    omega = real_array("omega", omega, positive=True)
    nu = real_array("nu", nu, nonnegative=True)
    g = float(real_array("g", g, positive=True))
    return h, wavelength, omega, nu, g


def pedal_response(h, wavelength, omega, nu, x_b, y_b, g=GRAVITY) -> PedalResponse:
    """Linear response of a channel of depth ``h`` (m) and kinematic viscosity ``nu`` (m^2/s, >= 0) whose no-slip
    bottom moves with (chi, zeta) = Re(i x_b e^{i(kx - omega t)}, y_b e^{i(kx - omega t)}), k = 2 pi /
    ``wavelength`` (m), angular frequency ``omega`` (rad/s), complex orbit amplitudes ``x_b``, ``y_b`` (m).
    Solves the 4x4 boundary-value problem of the linearised Navier-Stokes equations (module docstring) with a
    batched complex solve; parameters broadcast. ``nu = 0`` gives the inviscid potential solution with a slipping
    bottom. Returns a :class:`PedalResponse`; raises ValueError at an exactly singular (inviscid resonant)
    configuration or when x_b = y_b = 0."""
    h, wavelength, omega, nu, g = _check_pedal_inputs(h, wavelength, omega, nu, g)
    x_b = complex_array("x_b", x_b)
    y_b = complex_array("y_b", y_b)
    h, wavelength, omega, nu, x_b, y_b = broadcast(h=h, wavelength=wavelength, omega=omega, nu=nu, x_b=x_b, y_b=y_b)
    forcing = np.maximum(np.abs(x_b), np.abs(y_b))
    if np.any(forcing == 0):
        raise ValueError("x_b and y_b are both zero: no bottom motion to respond to")
    k = 2.0 * np.pi / wavelength
    gr = _groups(k, h, omega, nu, g)
    matrix = _system_matrix(gr)
    rhs = np.stack(np.broadcast_arrays(0j * x_b, 0j * x_b, x_b, y_b), axis=-1)
    # Equilibrate the rows so that the condition number reflects the physics, not the units.
    row_scale = 1.0 / np.max(np.abs(matrix), axis=-1, keepdims=True)
    scaled = matrix * row_scale
    try:
        solution = np.linalg.solve(scaled, (rhs * row_scale[..., 0])[..., None])[..., 0]
    except np.linalg.LinAlgError:
        raise ValueError("the pedal system is singular: nu = 0 exactly at the free-wave resonance "
                         "omega^2 = g k tanh(kh) has no bounded response; give nu > 0") from None
    cond = np.linalg.cond(scaled)
    if np.any(~np.isfinite(solution)) or np.any(cond > 1e15):
        raise ValueError("the pedal system is singular or ill-conditioned (condition number > 1e15): nu = 0 at "
                         "the resonance omega^2 = g k tanh(kh), or omega_bar = 1 with kh > ~17 where the response's "
                         "sensitivity e^{2kh} exceeds double precision; give nu > 0 or move omega off resonance")
    a1, a2, c1, c2 = (solution[..., i] for i in range(4))
    eta = 1j * (a1 - a2 * gr["e_k"]) + gr["inv_beta"] * c1 + gr["inv_alpha"] * gr["e_m"] * c2
    reference = np.where(np.abs(y_b) > 0, y_b, x_b)
    return PedalResponse(
        h=scalar_or_array(h), wavelength=scalar_or_array(wavelength), omega=scalar_or_array(omega),
        nu=scalar_or_array(nu), x_b=scalar_or_array(x_b), y_b=scalar_or_array(y_b), g=g, k=scalar_or_array(k),
        eta=scalar_or_array(eta), gain=scalar_or_array(np.abs(eta) / forcing),
        phase=scalar_or_array(np.angle(eta / reference)),
        coefficients=tuple(scalar_or_array(c) for c in (a1, a2, c1, c2)), condition_number=scalar_or_array(cond))


def inviscid_pedal_gain(kh, omega_bar):
    """|eta / y_b| of the inviscid pedal channel, 1 / |cosh kh - sinh kh / omega_bar^2| (dimensionless), for
    dimensionless depth ``kh`` and omega_bar = omega / sqrt(g k); e^{kh} at omega_bar = 1."""
    kh = real_array("kh", kh, positive=True)
    omega_bar = real_array("omega_bar", omega_bar, positive=True)
    with np.errstate(divide="ignore"):
        return scalar_or_array(1.0 / np.abs(np.cosh(kh) - np.sinh(kh) / omega_bar**2))


def pedal_determinant(k, h, omega, nu, g=GRAVITY):
    """Determinant of the dimensionless 4x4 pedal matrix (unscaled rows) at wavenumber ``k`` (rad/m), depth
    ``h`` (m), possibly complex angular frequency ``omega`` (rad/s) and viscosity ``nu`` (m^2/s). Its zeros in
    complex omega at real k are the free (unforced) viscous gravity waves of the channel."""
    k = real_array("k", k, positive=True)
    h = real_array("h", h, positive=True)
    nu = real_array("nu", nu, nonnegative=True)
    omega = complex_array("omega", omega)
    g = float(real_array("g", g, positive=True))
    return scalar_or_array(np.linalg.det(_system_matrix(_groups(k, h, omega, nu, g))))


def viscous_free_wave_omega(k, h, nu, g=GRAVITY, tol=1e-14, max_iter=60):
    """Complex angular frequency omega (rad/s) of the free viscous gravity wave of wavenumber ``k`` (rad/m) in a
    channel of depth ``h`` (m) with a no-slip bottom and kinematic viscosity ``nu`` (m^2/s): the root of
    ``pedal_determinant`` near the inviscid omega, found by the secant method. The wave decays as
    e^{Im(omega) t}; in deep water Im(omega) -> -2 nu k^2 as nu -> 0 (Lamb)."""
    k = float(real_array("k", k, positive=True))
    h = float(real_array("h", h, positive=True))
    nu = float(real_array("nu", nu, nonnegative=True))
    omega0 = float(dispersion_omega(k, h, g))
    if nu == 0:
        return complex(omega0)
    w_prev = complex(omega0, -2.0 * nu * k * k)
    w = w_prev * (1 + 1e-4) + 1e-4j * omega0
    f_prev = pedal_determinant(k, h, w_prev, nu, g)
    for _ in range(max_iter):
        f = pedal_determinant(k, h, w, nu, g)
        if f == f_prev:
            break
        w_next = w - f * (w - w_prev) / (f - f_prev)
        w_prev, f_prev, w = w, f, w_next
        if abs(w - w_prev) <= tol * abs(w):
            return complex(w)
    if abs(w - w_prev) <= 1e3 * tol * abs(w):
        return complex(w)
    raise ValueError(f"no free viscous wave found near omega = {omega0} rad/s for k = {k}, h = {h}, nu = {nu}")


@dataclass(frozen=True)
class PedalDesign:
    """A designed pedal bottom orbit: ``x_b``, ``y_b`` (complex, m) in the convention (chi, zeta) =
    Re(i x_b E, y_b E), E = e^{i(kx - omega t)}, for ``omega`` (rad/s), ``k`` (rad/m), depth ``h`` (m),
    ``wavelength`` (m), target ``amplitude`` (m), viscosity ``nu`` (m^2/s) and ``mode``. The orbit is scaled by a
    complex factor so that ``response.eta`` equals ``amplitude`` (real: the surface crest at x = 0 at t = 0);
    ``response`` is the :class:`PedalResponse` of this orbit."""

    x_b: complex
    y_b: complex
    omega: float
    k: float
    h: float
    wavelength: float
    amplitude: float
    nu: float
    mode: str
    response: PedalResponse

    @property
    def omega_bar(self) -> float:
        """omega / sqrt(g k)."""
        return self.omega / np.sqrt(self.response.g * self.k)

    @property
    def period(self) -> float:
        """Wave period (s)."""
        return 2.0 * np.pi / self.omega

    @property
    def diameter(self) -> float:
        """Largest diameter of the bottom orbit (m)."""
        major, _, _ = orbit_ellipse(1j * self.x_b, self.y_b)
        return 2.0 * float(major)


def pedal_design(h, wavelength, amplitude, omega=None, nu=0.0, mode="deep-water", g=GRAVITY,
                 omega_bar=None) -> PedalDesign:
    """The bottom orbit (x_b, y_b) (m) of a pedal channel of depth ``h`` (m) and viscosity ``nu`` (m^2/s) that
    makes a surface wave of wavelength ``wavelength`` (m) and amplitude ``amplitude`` (m, > 0). ``mode``:
    "deep-water" — omega^2 = g k and the orbit shape of the Airy deep-water wave at y = -h (x_b = y_b, a circle),
    scaled so that the viscous response gives the target amplitude (nu = 0: exactly x_b = y_b = a e^{-kh});
    "free-wave" — omega from the finite-depth dispersion relation, where the inviscid response is resonant, with
    a circular orbit x_b = y_b (the finite-depth Airy orbit at a flat bed has no vertical motion) whose size the
    viscous theory sets; nu = 0 is then refused. An explicit ``omega`` (rad/s) or ``omega_bar`` (omega/sqrt(gk))
    overrides the mode's frequency (the mode then only names the orbit shape: a circle in both). Returns a
    :class:`PedalDesign`."""
    if mode not in PEDAL_MODES:
        raise ValueError(f"mode must be one of {PEDAL_MODES}, got {mode!r}")
    h = float(real_array("h", h, positive=True))
    wavelength = float(real_array("wavelength", wavelength, positive=True))
    amplitude = float(real_array("amplitude", amplitude, positive=True))
    nu = float(real_array("nu", nu, nonnegative=True))
    g = float(real_array("g", g, positive=True))
    if omega is not None and omega_bar is not None:
        raise ValueError("give omega or omega_bar, not both")
    k = 2.0 * np.pi / wavelength
    if omega is not None:
        omega = float(real_array("omega", omega, positive=True))
    elif omega_bar is not None:
        omega = float(real_array("omega_bar", omega_bar, positive=True)) * np.sqrt(g * k)
    elif mode == "deep-water":
        omega = float(np.sqrt(g * k))
    else:
        if nu == 0:
            raise ValueError("mode='free-wave' with nu=0: the inviscid response at omega^2 = g k tanh(kh) is "
                             "resonant (unbounded); give nu > 0 or an explicit omega")
        omega = float(dispersion_omega(k, h, g))
    # Both shapes are circles, x_b = y_b; the deep-water one carries the Airy magnitude a e^{-kh} so that the
    # inviscid design is exactly that orbit.
    shape = amplitude * np.exp(-k * h) if mode == "deep-water" else amplitude
    unit = pedal_response(h, wavelength, omega, nu, shape, shape, g)
    scale = amplitude / complex(unit.eta)
    x_b = complex(shape * scale)
    y_b = complex(shape * scale)
    response = pedal_response(h, wavelength, omega, nu, x_b, y_b, g)
    return PedalDesign(x_b=x_b, y_b=y_b, omega=omega, k=k, h=h, wavelength=wavelength, amplitude=amplitude, nu=nu,
                       mode=mode, response=response)
