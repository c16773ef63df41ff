"""Prescribed wall motions (driven groups): pedal bottom orbits, piston and flap paddles, start-up ramps.

Every motion implements the :class:`fsiwave.sph.state.DrivenGroup` interface,
``kinematics(t) -> (pos, vel, acc)``, three ``(n, dim)`` arrays (m, m/s, m/s^2) for the particles
``indices`` whose mean (rest) positions are ``reference_pos``. Velocity and acceleration are the exact
first and second time derivatives of the ramped displacement (product rule on ramp × orbit), so a wall
never moves inconsistently with the velocity it reports to the fluid. Everything is vectorised numpy.

Phase convention (project-wide): harmonic quantities are complex amplitudes of exp(i(kx − ωt)). The
pedal bottom point with mean position x is displaced by (paper, eq. 2)

    χ(x, t) = Re(i x_b e^{i(kx − ωt)}),   ζ(x, t) = Re(y_b e^{i(kx − ωt)}),

horizontally and vertically; for the deep-water design x_b = y_b = a e^{−kh} this is the Airy orbit of
a fluid particle at depth h under the surface wave η = a cos(kx − ωt).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fsiwave.sph.state import DrivenGroup

__all__ = ["Ramp", "PedalBottom", "PistonPaddle", "FlapPaddle", "segment_index", "pedal_displacement"]


@dataclass(frozen=True)
class Ramp:
    """Smooth start-up factor r(t) rising from 0 at t = 0 to 1 at t = duration (s), then 1.

    ``shape`` "cosine": r = ½(1 − cos(π t/T_r)) (continuous velocity; the acceleration of the driven
    wall jumps by ½(π/T_r)² times the displacement at both ends of the ramp); "quintic":
    r = 10s³ − 15s⁴ + 6s⁵ with s = t/T_r (continuous acceleration too). duration 0 means no ramp.
    """

    duration: float = 0.0
    shape: str = "cosine"

    def __post_init__(self):
        if not (self.duration >= 0 and math.isfinite(self.duration)):
            raise ValueError(f"ramp duration: must be a finite number >= 0 s, got {self.duration}")
        if self.shape not in ("cosine", "quintic"):
            raise ValueError(f"ramp shape: must be 'cosine' or 'quintic', got {self.shape!r}")

    def factor(self, t: float) -> tuple[float, float, float]:
        """(r, dr/dt, d²r/dt²) at time ``t`` (s); (0, 0, 0) for t ≤ 0 and (1, 0, 0) after the ramp."""
        if self.duration == 0.0:
            return (1.0, 0.0, 0.0) if t >= 0 else (0.0, 0.0, 0.0)
        if t <= 0.0:
            return 0.0, 0.0, 0.0
        if t >= self.duration:
            return 1.0, 0.0, 0.0
        T = self.duration
        if self.shape == "cosine":
            w = math.pi / T
            return 0.5 * (1 - math.cos(w * t)), 0.5 * w * math.sin(w * t), 0.5 * w * w * math.cos(w * t)
        s = t / T
        r = s ** 3 * (10 - 15 * s + 6 * s * s)
        dr = 30 * s * s * (1 - s) ** 2 / T
        ddr = 60 * s * (1 - s) * (1 - 2 * s) / T ** 2
        return r, dr, ddr


def pedal_displacement(x, t, x_b: complex, y_b: complex, k: float, omega: float):
    """Unramped pedal orbit of bottom points with mean x (m): displacement, velocity, acceleration.

    Returns three ``(len(x), 2)`` arrays (χ, ζ) in m, m/s, m/s² from χ = Re(i x_b E),
    ζ = Re(y_b E), E = e^{i(kx − ωt)}; the time derivatives follow from dE/dt = −iωE.
    """
    x = np.asarray(x, dtype=float)
    phasor = np.exp(1j * (k * x - omega * t))
    amp = np.stack([1j * complex(x_b) * phasor, complex(y_b) * phasor], axis=1)
    disp = amp.real
    vel = (-1j * omega * amp).real
    acc = (-(omega ** 2) * amp).real
    return disp, vel, acc


def segment_index(x, plate_length: float) -> np.ndarray:
    """Index of the bottom plate (of length ``plate_length``, m, starting at x = 0) holding each mean x."""
    if not plate_length > 0:
        raise ValueError(f"plate_length: must be > 0 m, got {plate_length}")
    x = np.asarray(x, dtype=float)
    # A tolerance keeps particles on a plate edge (x = j·plate up to round-off) on the right-hand plate.
    return np.floor(x / plate_length + 1e-9).astype(np.int64)


@dataclass
class PedalBottom(DrivenGroup):
    """Pedal-wavemaker bottom: every driven particle moves on the ramped orbit χ, ζ of the paper (eq. 2).

    ``x_b``, ``y_b`` complex orbit amplitudes (m); ``k`` wavenumber (rad/m); ``omega`` (rad/s);
    ``ramp`` start-up :class:`Ramp`. ``plate_length`` 0 = "continuous" bottom (each particle follows the
    orbit of its own mean x); > 0 = "segments": rigid plates of that length (m) starting at x = 0, each
    translating (no rotation) on the orbit of its centre. In 3D the motion is uniform across z.

    ``lattice`` "material": the particles are the bed's material points and move on the full orbit (their
    spacing along the bed stretches and shrinks with ∂χ/∂x). "fixed" (continuous bottom only): the
    particles keep their mean x and move vertically with ζ, which is the bed's surface y = ζ(x, t) to first
    order in the orbit, while the horizontal orbital velocity ∂χ/∂t is the surface velocity that
    :meth:`surface_velocity` gives the viscous wall terms. A material lattice's stretching acts on the fluid
    through the continuity equation over the whole kernel support, far thicker than the bed's Stokes layer.
    """

    x_b: complex = 0j
    y_b: complex = 0j
    k: float = 0.0
    omega: float = 0.0
    ramp: Ramp = field(default_factory=Ramp)
    plate_length: float = 0.0
    lattice: str = "material"

    def __post_init__(self):
        self.reference_pos = np.ascontiguousarray(self.reference_pos, dtype=float)
        self.indices = np.asarray(self.indices, dtype=np.int64)
        if self.reference_pos.ndim != 2 or self.reference_pos.shape[1] not in (2, 3):
            raise ValueError(f"reference_pos: expected shape (n, 2) or (n, 3), got {self.reference_pos.shape}")
        if self.indices.shape != (self.reference_pos.shape[0],):
            raise ValueError(f"indices: expected shape ({self.reference_pos.shape[0]},), got {self.indices.shape}")
        if not (self.omega > 0 and self.k > 0):
            raise ValueError(f"omega and k: must be > 0, got omega = {self.omega}, k = {self.k}")
        if self.plate_length < 0:
            raise ValueError(f"plate_length: must be >= 0 m, got {self.plate_length}")
        if self.lattice not in ("material", "fixed"):
            raise ValueError(f"lattice: must be 'material' or 'fixed', got {self.lattice!r}")
        if self.lattice == "fixed" and self.plate_length > 0:
            raise ValueError("lattice: 'fixed' needs a continuous bottom (plate_length 0); rigid plates translate")
        x = self.reference_pos[:, 0]
        if self.plate_length > 0:
            self.phase_x = (segment_index(x, self.plate_length) + 0.5) * self.plate_length
        else:
            self.phase_x = x.copy()
        self._last = (None, None)

    def _ramped(self, t: float):
        """Ramped orbit displacement, velocity, acceleration (n, 2) at time ``t`` (s); the solver asks for
        the kinematics and the surface velocity at the same t, so the last result is kept."""
        if self._last[0] != t:
            r, dr, ddr = self.ramp.factor(t)
            disp, vel, acc = pedal_displacement(self.phase_x, t, self.x_b, self.y_b, self.k, self.omega)
            self._last = (t, (r * disp, r * vel + dr * disp, r * acc + 2 * dr * vel + ddr * disp))
        return self._last[1]

    def kinematics(self, t: float):
        """Positions, velocities, accelerations (n, dim) of the bottom particles at time ``t`` (s)."""
        disp, vel, acc = self._ramped(t)
        axes = slice(0, 2) if self.lattice == "material" else slice(1, 2)
        pos = self.reference_pos.copy()
        v = np.zeros_like(pos)
        a = np.zeros_like(pos)
        pos[:, axes] += disp[:, axes]
        v[:, axes] = vel[:, axes]
        a[:, axes] = acc[:, axes]
        return pos, v, a

    def surface_velocity(self, t: float):
        """Velocity (n, dim) m/s of the bed's surface at the particles at time ``t`` (s): the full orbital
        velocity (∂χ/∂t, ∂ζ/∂t), whatever the lattice."""
        v = np.zeros_like(self.reference_pos)
        v[:, :2] = self._ramped(t)[1]
        return v

    def orbit_extent(self) -> tuple[float, float]:
        """Largest horizontal and vertical excursion from the mean position (m): |x_b|, |y_b|."""
        return abs(self.x_b), abs(self.y_b)


def _harmonic(stroke_half: float, omega: float, ramp: Ramp, t: float):
    """Ramped s(t) = A r(t) sin(ωt) and its first two time derivatives."""
    r, dr, ddr = ramp.factor(t)
    s, c = math.sin(omega * t), math.cos(omega * t)
    f, df, ddf = stroke_half * s, stroke_half * omega * c, -stroke_half * omega ** 2 * s
    return r * f, r * df + dr * f, r * ddf + 2 * dr * df + ddr * f


def _check_paddle(group):
    group.reference_pos = np.ascontiguousarray(group.reference_pos, dtype=float)
    group.indices = np.asarray(group.indices, dtype=np.int64)
    if group.reference_pos.ndim != 2 or group.reference_pos.shape[1] not in (2, 3):
        raise ValueError(f"reference_pos: expected shape (n, 2) or (n, 3), got {group.reference_pos.shape}")
    if group.indices.shape != (group.reference_pos.shape[0],):
        raise ValueError(f"indices: expected shape ({group.reference_pos.shape[0]},), got {group.indices.shape}")
    if not (group.stroke >= 0 and math.isfinite(group.stroke)):
        raise ValueError(f"stroke: must be a finite number >= 0 m, got {group.stroke}")
    if not group.omega > 0:
        raise ValueError(f"omega: must be > 0 rad/s, got {group.omega}")


@dataclass
class PistonPaddle(DrivenGroup):
    """Piston wavemaker: the whole plate translates along x by X(t) = (S/2) r(t) sin(ωt).

    ``stroke`` S peak to peak (m); ``omega`` (rad/s); ``ramp`` start-up :class:`Ramp`.
    """

    stroke: float = 0.0
    omega: float = 1.0
    ramp: Ramp = field(default_factory=Ramp)

    def __post_init__(self):
        _check_paddle(self)

    def displacement(self, t: float) -> tuple[float, float, float]:
        """Piston displacement X (m), velocity (m/s) and acceleration (m/s²) at time ``t`` (s)."""
        return _harmonic(0.5 * self.stroke, self.omega, self.ramp, t)

    def kinematics(self, t: float):
        """Positions, velocities, accelerations (n, dim) of the paddle particles at time ``t`` (s)."""
        X, V, A = self.displacement(t)
        pos = self.reference_pos.copy()
        pos[:, 0] += X
        vel = np.zeros_like(pos)
        acc = np.zeros_like(pos)
        vel[:, 0] = V
        acc[:, 0] = A
        return pos, vel, acc


@dataclass
class FlapPaddle(DrivenGroup):
    """Hinged flap wavemaker rotating about a horizontal hinge at (``hinge_x``, ``hinge_y``) (m).

    The flap angle from the vertical is θ(t) = Θ r(t) sin(ωt) (positive: the top moves towards +x), with
    Θ = arctan((S/2)/(0 − hinge_y)) so that the flap face crosses the still-water level y = 0 at
    ±S/2 from its mean position at full stroke. ``stroke`` S peak to peak at y = 0 (m), ``hinge_y`` < 0
    (m; hinge_y = −h + hinge_height), ``omega`` (rad/s), ``ramp`` :class:`Ramp`. Particles rotate rigidly:
    pos = hinge + R(−θ)(p₀ − hinge); vel = θ̇ (r_y, −r_x); acc = θ̈ (r_y, −r_x) − θ̇² r with r = pos − hinge.
    """

    stroke: float = 0.0
    omega: float = 1.0
    hinge_x: float = 0.0
    hinge_y: float = -1.0
    ramp: Ramp = field(default_factory=Ramp)

    def __post_init__(self):
        _check_paddle(self)
        if not self.hinge_y < 0:
            raise ValueError(f"hinge_y: the hinge must lie below the still-water level y = 0, got {self.hinge_y}")
        self.max_angle = math.atan2(0.5 * self.stroke, -self.hinge_y)

    def angle(self, t: float) -> tuple[float, float, float]:
        """Flap angle θ (rad), angular velocity (rad/s) and acceleration (rad/s²) at time ``t`` (s)."""
        return _harmonic(self.max_angle, self.omega, self.ramp, t)

    def kinematics(self, t: float):
        """Positions, velocities, accelerations (n, dim) of the flap particles at time ``t`` (s)."""
        theta, dtheta, ddtheta = self.angle(t)
        c, s = math.cos(theta), math.sin(theta)
        rx0 = self.reference_pos[:, 0] - self.hinge_x
        ry0 = self.reference_pos[:, 1] - self.hinge_y
        rx = c * rx0 + s * ry0
        ry = -s * rx0 + c * ry0
        pos = self.reference_pos.copy()
        pos[:, 0] = self.hinge_x + rx
        pos[:, 1] = self.hinge_y + ry
        vel = np.zeros_like(pos)
        acc = np.zeros_like(pos)
        vel[:, 0] = dtheta * ry
        vel[:, 1] = -dtheta * rx
        acc[:, 0] = ddtheta * ry - dtheta ** 2 * rx
        acc[:, 1] = -ddtheta * rx - dtheta ** 2 * ry
        return pos, vel, acc
