"""Rigid-body dynamics of a floating body, coupled to the SPH solver as a driven group.

State (tank axes, SI units): centre of gravity G, its velocity V, the
orientation (unit quaternion of the principal-axes frame) and the angular
momentum L about G.  The same code serves 2D (x-y plane: surge, heave, pitch
about z, per metre of breadth) and 3D (six DOFs).

Forces: the fluid force on every body particle (pairwise SPH sum, delivered by
the solver), reduced to a force and a moment about G, plus gravity -m g e_y,
plus optional linear springs/dampers on named DOFs (soft moorings).

Time integration, synchronised with the solver's kick-drift-kick step
(``fsiwave.sph.solver``):

* ``step_hook(t, dt)`` — half kick with the force and moment received at t,
  V += dt/2 F/m, L += dt/2 M, then drift: G += dt V and the rotation over dt
  (exact about a fixed axis when one rotational DOF is free; the symmetric
  splitting of Dullweber, Leimkuhler & McLachlan (1997) — rotations about the
  principal axes x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2) — when all three are
  free, which conserves |L| exactly and the energy without drift; with two free
  rotational DOFs the angular velocity is solved on the free axes and the
  attitude advanced by the exponential map, an approximation);
* ``kinematics(t + dt)`` — particle positions at t + dt and the mid-step
  rigid velocity V + ω × r (the velocity that moved them, like the fluid's
  mid-step velocity in the solver's force evaluation);
* ``receive_forces(t + dt, F)`` — second half kick with the new force.

DOF mask: a fixed DOF keeps its velocity component (tank axes) at zero; the
constraint reactions are implied.  Prescribed motion (forced oscillation)
replaces the dynamics and the body only records the forces.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fsiwave.constants import GRAVITY, WATER_DENSITY
from .frames import (DOF_AXIS, DOF_NAMES, DOFS_2D, ROTATIONS, attitude_angles,
                     quaternion_from_matrix, quaternion_from_rotation_vector, quaternion_multiply,
                     quaternion_to_matrix, rotation_vector_from_matrix)
from .particles import BodyParticles

COLUMNS = ("x", "y", "z", "roll", "pitch", "yaw")
"""Order of the six motion columns: G position (m) and attitude angles (rad)."""
VELOCITY_COLUMNS = ("u", "v", "w", "roll_rate", "pitch_rate", "yaw_rate")
"""Order of the six velocity columns: G velocity (m/s) and angular velocity about x, z, y (rad/s)."""
_COLUMN_OF_DOF = {"surge": 0, "heave": 1, "sway": 2, "roll": 3, "pitch": 4, "yaw": 5}


def _cross(a, b):
    """Cross product of (..., 3) arrays (numpy's np.cross has a large per-call overhead)."""
    a = np.asarray(a)
    b = np.asarray(b)
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                     a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


def _angular_columns(vector3: np.ndarray) -> np.ndarray:
    """(about x, about z, about y) = (roll, pitch, yaw) components of a tank-axes angular vector."""
    return np.array([vector3[0], vector3[2], vector3[1]])


@dataclass(frozen=True)
class LinearSpring:
    """Linear spring and damper on one DOF, about the initial pose (a soft mooring).

    dof: one of surge, heave, sway, roll, pitch, yaw; stiffness: N/m (translations) or
    N m/rad (rotations), per metre in 2D; damping: N s/m or N m s/rad; rest: offset (m or
    rad) of the spring's neutral point from the initial pose.
    """

    dof: str
    stiffness: float
    damping: float = 0.0
    rest: float = 0.0

    def __post_init__(self):
        if self.dof not in DOF_NAMES:
            raise ValueError(f"spring: unknown DOF {self.dof!r}; use one of {', '.join(DOF_NAMES)}")
        for name in ("stiffness", "damping"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"spring: {name} of the {self.dof} spring must be non-negative, got {value!r}")


@dataclass(frozen=True)
class ForcedOscillation:
    """Prescribed harmonic motion of one DOF for radiation tests: q(t) = r(t) A sin(ω t + φ).

    dof: DOF name; amplitude A (m or rad); omega ω (rad/s); phase φ (rad); ramp_periods:
    the amplitude ramps in with r(t) = (1 - cos(π t / T_r))/2 over T_r = ramp_periods 2π/ω
    (0: no ramp).  Call with t (s) to get the 6-column displacement, velocity and acceleration.
    """

    dof: str
    amplitude: float
    omega: float
    phase: float = 0.0
    ramp_periods: float = 2.0

    def __post_init__(self):
        if self.dof not in DOF_NAMES:
            raise ValueError(f"dof: unknown DOF {self.dof!r}; use one of {', '.join(DOF_NAMES)}")
        if not (math.isfinite(self.omega) and self.omega > 0):
            raise ValueError(f"omega: must be positive, got {self.omega!r}")

    def __call__(self, t: float):
        """Displacement, velocity, acceleration (6 columns each) at time t (s)."""
        a, w = self.amplitude, self.omega
        s, c = math.sin(w * t + self.phase), math.cos(w * t + self.phase)
        tr = self.ramp_periods * 2 * math.pi / w
        if tr > 0 and t < tr:
            r = 0.5 * (1 - math.cos(math.pi * t / tr))
            dr = 0.5 * math.pi / tr * math.sin(math.pi * t / tr)
            ddr = 0.5 * (math.pi / tr) ** 2 * math.cos(math.pi * t / tr)
        else:
            r, dr, ddr = (1.0, 0.0, 0.0) if t >= 0 else (0.0, 0.0, 0.0)
        q = r * a * s
        dq = dr * a * s + r * a * w * c
        ddq = ddr * a * s + 2 * dr * a * w * c - r * a * w * w * s
        out = [np.zeros(6), np.zeros(6), np.zeros(6)]
        k = _COLUMN_OF_DOF[self.dof]
        out[0][k], out[1][k], out[2][k] = q, dq, ddq
        return tuple(out)


class RigidBody:
    """A rigid body of boundary particles that moves under the fluid force (a solver driven group).

    Parameters (tank axes, SI; per metre of breadth in 2D):
      layout: :class:`BodyParticles` in body axes; cog: centre of gravity in the same body axes (m);
      mass: kg (kg/m in 2D); inertia: (3, 3) tensor about G in body axes (kg m^2; in 2D only
      the zz entry, kg m, is used); position: tank position of G (m); rotation: body-to-tank
      matrix of the initial attitude; dofs: free DOF names (2D: a subset of surge, heave, pitch;
      default: all DOFs of the dimension);
      springs: :class:`LinearSpring` list; prescribed: callable t -> (disp6, vel6, acc6) about the
      initial pose (e.g. :class:`ForcedOscillation`), which replaces the dynamics; release_time: s,
      the body is held at its initial pose until then (the fluid settles around it) and free after; gravity: m/s^2
      (magnitude, along -y); rho0: density of the fluid for the particle masses (kg/m^3);
      indices: public particle indices in the solver's particle set (set them with
      :meth:`place_indices` after concatenating the blocks); group: the group code written into
      the particles.
    """

    def __init__(self, layout: BodyParticles, cog, mass: float, inertia, position, rotation=None, dim: int = 3,
                 dofs=None, springs=(), prescribed=None, gravity: float = GRAVITY, rho0: float = WATER_DENSITY,
                 indices=None, group: int = 0, name: str = "body", release_time: float = 0.0):
        if dim not in (2, 3):
            raise ValueError(f"dim: must be 2 or 3, got {dim!r}")
        self.dim = dim
        self.name = name
        dofs = (DOFS_2D if dim == 2 else DOF_NAMES) if dofs is None else tuple(dofs)
        for d in dofs:
            if d not in DOF_NAMES:
                raise ValueError(f"dofs: unknown DOF {d!r}; use names from {', '.join(DOF_NAMES)}")
            if dim == 2 and d not in DOFS_2D:
                raise ValueError(f"dofs: {d!r} is not a DOF of a 2D body (use surge, heave, pitch)")
        self.dofs = dofs
        if not (math.isfinite(mass) and mass > 0):
            raise ValueError(f"mass: must be positive, got {mass!r}")
        self.mass = float(mass)
        inertia = np.asarray(inertia, dtype=float)
        if inertia.shape != (3, 3) or not np.allclose(inertia, inertia.T):
            raise ValueError(f"inertia: expected a symmetric (3, 3) tensor, got shape {inertia.shape}")
        if dim == 2:
            if not inertia[2, 2] > 0:
                raise ValueError(f"inertia: the pitch moment of inertia must be positive, got {inertia[2, 2]!r}")
            inertia = np.diag([inertia[2, 2], inertia[2, 2], inertia[2, 2]])
        eigval, eigvec = np.linalg.eigh(inertia)
        if np.any(eigval <= 0):
            raise ValueError(f"inertia: principal moments must be positive, got {eigval}")
        if np.linalg.det(eigvec) < 0:
            eigvec[:, 0] = -eigvec[:, 0]
        self.principal_moments = eigval
        self._q_body_to_principal = eigvec  # columns: principal axes in body axes
        self.inertia_body = inertia
        self.gravity = float(gravity)
        self.rho0 = float(rho0)
        self.springs = tuple(springs)
        for s in self.springs:
            if dim == 2 and s.dof not in DOFS_2D:
                raise ValueError(f"spring: {s.dof!r} is not a DOF of a 2D body")
        self.prescribed = prescribed
        if not (math.isfinite(release_time) and release_time >= 0):
            raise ValueError(f"release_time: must be a non-negative time in s, got {release_time!r}")
        self.release_time = float(release_time)
        self.layout = layout
        self.group = int(group)
        cog = np.asarray(cog, dtype=float)
        self._cog_body = np.zeros(3)
        self._cog_body[:cog.shape[0]] = cog
        local = np.zeros((layout.n, 3))
        local[:, :dim] = layout.positions - cog[:dim]
        normals = np.zeros((layout.n, 3))
        normals[:, :dim] = layout.normals
        svec = np.zeros((layout.n, 3))
        svec[:, :dim] = layout.surface_vector
        soff = np.zeros((layout.n, 3))
        soff[:, :dim] = layout.surface_offset
        # particle data in principal axes, so the orientation is that of the principal frame
        to_p = eigvec.T
        self._local = local @ to_p.T
        self._normals = normals @ to_p.T
        self._svec = svec @ to_p.T
        self._soff = soff @ to_p.T
        rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
        self._r0 = rotation.copy()
        position3 = np.zeros(3)
        position3[:dim] = np.asarray(position, dtype=float)[:dim]
        self._x0 = position3.copy()
        self.indices = np.arange(layout.n) if indices is None else np.asarray(indices, dtype=np.int64)
        free = np.zeros(6, dtype=bool)
        for d in dofs:
            free[_COLUMN_OF_DOF[d]] = True
        self._free_lin = np.array([d in dofs for d in ("surge", "heave", "sway")])
        self._free_rot_axes = [DOF_AXIS[d] for d in ROTATIONS if d in dofs]  # tank axes index
        self.recorder = None
        self.wall_pressure = None
        self.reset()

    # ------------------------------------------------------------------ state
    def reset(self) -> None:
        """Return to the initial pose at rest, time 0, with no force received yet."""
        self.t = 0.0
        self.x = self._x0.copy()
        self.v = np.zeros(3)
        self.q = quaternion_from_matrix(self._r0 @ self._q_body_to_principal)
        self.L = np.zeros(3)
        self.omega = np.zeros(3)
        self.fluid_force = np.zeros(3)
        self.fluid_moment = np.zeros(3)
        self.accel = np.zeros(3)
        self.alpha = np.zeros(3)
        self._have_force = False
        self._pending_dt = None
        self._force_now = np.zeros(3)
        self._moment_now = np.zeros(3)

    def state_dict(self) -> dict:
        """The integrator state as plain arrays (for solver checkpoints)."""
        return dict(t=self.t, x=self.x.copy(), v=self.v.copy(), q=self.q.copy(), L=self.L.copy(),
                    omega=self.omega.copy(), fluid_force=self.fluid_force.copy(),
                    fluid_moment=self.fluid_moment.copy(), accel=self.accel.copy(), alpha=self.alpha.copy())

    def load_state_dict(self, state: dict) -> None:
        """Restore a state written by :meth:`state_dict`."""
        self.t = float(state["t"])
        for name in ("x", "v", "q", "L", "omega", "fluid_force", "fluid_moment", "accel", "alpha"):
            setattr(self, name, np.array(state[name], dtype=float))
        self._have_force = True
        self._pending_dt = None

    def place_indices(self, start: int) -> None:
        """Set ``indices`` to start .. start + n - 1 (the body block's place in the concatenated particles)."""
        self.indices = np.arange(int(start), int(start) + self.layout.n, dtype=np.int64)

    @property
    def rotation(self) -> np.ndarray:
        """Current body-to-tank rotation matrix (body axes as in the hull file)."""
        return quaternion_to_matrix(self.q) @ self._q_body_to_principal.T

    @property
    def inertia_tank(self) -> np.ndarray:
        """Inertia tensor about G in tank axes (kg m^2, per metre in 2D)."""
        rp = quaternion_to_matrix(self.q)
        return rp @ np.diag(self.principal_moments) @ rp.T

    def motion(self) -> np.ndarray:
        """Six motion columns (x, y, z of G in m; roll, pitch, yaw in rad; z, roll, yaw zero in 2D)."""
        roll, pitch, yaw = attitude_angles(self.rotation)
        return np.array([self.x[0], self.x[1], self.x[2], roll, pitch, yaw])

    def displacement(self) -> np.ndarray:
        """Six columns of displacement from the initial pose: G offset (m) and rotation vector components (rad)."""
        rv = rotation_vector_from_matrix(self.rotation @ self._r0.T)
        return np.concatenate([self.x - self._x0, _angular_columns(rv)])

    def velocity(self) -> np.ndarray:
        """Six velocity columns (u, v, w of G in m/s; angular velocity about x, z, y in rad/s)."""
        return np.concatenate([self.v, _angular_columns(self.omega)])

    def kinetic_energy(self) -> float:
        """Translational plus rotational kinetic energy (J, per metre in 2D)."""
        return 0.5 * self.mass * float(self.v @ self.v) + 0.5 * float(self.omega @ self.inertia_tank @ self.omega)

    def positions(self) -> np.ndarray:
        """Tank positions (n, dim) of the body particles at the current state."""
        rp = quaternion_to_matrix(self.q)
        return (self.x + self._local @ rp.T)[:, :self.dim]

    def particles(self):
        """The body's :class:`~fsiwave.sph.state.Particles` block (kind BODY) at the current pose."""
        rp = quaternion_to_matrix(self.q)
        nrm = (self._normals @ rp.T)[:, :self.dim]
        return self.layout.to_particles(self.rho0, self.group, positions=self.positions(), normals=nrm)

    # ------------------------------------------------------------ driven API
    def kinematics(self, t: float):
        """Positions (n, dim) at ``t`` (s), the rigid velocity and acceleration of each particle.

        Free bodies report the state left by the last ``step_hook`` (which must have
        drifted the body to ``t``); prescribed bodies evaluate their motion at ``t``.
        """
        if self.prescribed is not None:
            self._apply_prescribed(t)
        elif not self._have_force and self._pending_dt is None:
            self.t = float(t)  # the run may start at any time
        elif abs(t - self.t) > 1e-9 * max(1.0, abs(t)):
            raise ValueError(f"t: body {self.name!r} is at t = {self.t} s, asked for its kinematics at {t} s "
                             "(step_hook must run before kinematics)")
        rp = quaternion_to_matrix(self.q)
        r = self._local @ rp.T
        pos = self.x + r
        vel = self.v + _cross(self.omega, r)
        acc = self.accel + _cross(self.alpha, r) + _cross(self.omega, _cross(self.omega, r))
        d = self.dim
        return pos[:, :d].copy(), vel[:, :d].copy(), acc[:, :d].copy()

    def step_hook(self, t: float, dt: float) -> None:
        """First half kick with the force at ``t`` and drift over ``dt`` (s) to t + dt."""
        if self.prescribed is not None:
            return
        if abs(t - self.t) > 1e-9 * max(1.0, abs(t)):
            raise ValueError(f"t: body {self.name!r} is at t = {self.t} s, step_hook called at {t} s")
        if not self._have_force:
            raise ValueError(f"body {self.name!r}: step_hook before any receive_forces (the solver delivers "
                             "the initial force at construction)")
        if t < self.release_time:  # held: the first step that starts at or after the release moves it
            self.t = t + dt
            return
        self._kick(0.5 * dt)
        self._drift(dt)
        self.t = t + dt
        self._pending_dt = dt

    def receive_pressure(self, pressure: np.ndarray) -> None:
        """Take the solver's pressure (n,) Pa at the body's particles (wall-extrapolated), kept as
        ``wall_pressure`` for the surface pressure integral the recorder writes."""
        self.wall_pressure = np.asarray(pressure, dtype=float)

    def receive_forces(self, t: float, forces: np.ndarray) -> None:
        """Take the fluid force (n, dim; N, per metre in 2D) on each particle at time ``t`` and close the kick."""
        forces = np.asarray(forces, dtype=float)
        if forces.shape != (self.layout.n, self.dim):
            raise ValueError(f"forces: expected shape {(self.layout.n, self.dim)}, got {forces.shape}")
        f3 = np.zeros((forces.shape[0], 3))
        f3[:, :self.dim] = forces
        rp = quaternion_to_matrix(self.q)
        r = self._local @ rp.T
        self.fluid_force = f3.sum(axis=0)
        self.fluid_moment = _cross(r, f3).sum(axis=0)
        if self.prescribed is None:
            self._force_now, self._moment_now = self.total_force_and_moment()
            if self._pending_dt is not None:
                # second half kick of the step that step_hook opened, with the force at t + dt
                self._kick(0.5 * self._pending_dt)
                self._pending_dt = None
            self._update_accelerations()
            if t < self.release_time:  # a held body does not accelerate (its walls push as fixed walls)
                self.accel = np.zeros(3)
                self.alpha = np.zeros(3)
        self._have_force = True
        if self.recorder is not None:
            self.recorder.sample(t, self)

    # ---------------------------------------------------------------- physics
    def total_force_and_moment(self):
        """Force (3,) N and moment about G (3,) N m acting now: fluid + gravity + springs (per metre in 2D)."""
        force = self.fluid_force.copy()
        moment = self.fluid_moment.copy()
        force[1] -= self.mass * self.gravity
        if self.springs:
            disp = self.displacement()
            vel = self.velocity()
            for s in self.springs:
                k = _COLUMN_OF_DOF[s.dof]
                value = -s.stiffness * (disp[k] - s.rest) - s.damping * vel[k]
                if k < 3:
                    force[k] += value
                else:
                    moment[DOF_AXIS[s.dof]] += value
        return force, moment

    def _update_accelerations(self):
        force, moment = self.total_force_and_moment()
        self._force_now, self._moment_now = force, moment
        self.accel = np.where(self._free_lin, force / self.mass, 0.0)
        self.alpha = self._angular_acceleration(moment)

    def _angular_acceleration(self, moment):
        axes = self._free_rot_axes
        alpha = np.zeros(3)
        if not axes:
            return alpha
        inertia = self.inertia_tank
        gyro = moment - _cross(self.omega, inertia @ self.omega)
        sub = inertia[np.ix_(axes, axes)]
        alpha[axes] = np.linalg.solve(sub, gyro[axes])
        return alpha

    def _kick(self, half_dt):
        force, moment = self._force_now, self._moment_now
        self.v = np.where(self._free_lin, self.v + half_dt * force / self.mass, 0.0)
        axes = self._free_rot_axes
        if len(axes) == 3:
            self.L = self.L + half_dt * moment
            self.omega = np.linalg.solve(self.inertia_tank, self.L)
        elif len(axes) == 1:
            a = axes[0]
            inertia = self.inertia_tank[a, a]
            self.L = np.zeros(3)
            self.L[a] = inertia * self.omega[a] + half_dt * moment[a]
            self.omega = np.zeros(3)
            self.omega[a] = self.L[a] / inertia
        elif len(axes) == 2:
            self.omega = self.omega + half_dt * self._angular_acceleration(moment)
            self.L = self.inertia_tank @ self.omega

    def _drift(self, dt):
        self.x = self.x + dt * self.v
        axes = self._free_rot_axes
        if len(axes) == 3:
            self._drift_free_rotation(dt)
        elif axes:
            self.q = quaternion_multiply(quaternion_from_rotation_vector(dt * self.omega), self.q)
            self.q /= np.linalg.norm(self.q)
            self.L = self.inertia_tank @ self.omega if len(axes) == 2 else self.L

    def _drift_free_rotation(self, dt):
        """Dullweber-Leimkuhler-McLachlan splitting of the free rotor over dt (principal axes)."""
        rp = quaternion_to_matrix(self.q)
        pi = rp.T @ self.L  # body-frame angular momentum
        moments = self.principal_moments
        for axis, fraction in ((0, 0.5), (1, 0.5), (2, 1.0), (1, 0.5), (0, 0.5)):
            angle = fraction * dt * pi[axis] / moments[axis]
            c, s = math.cos(angle), math.sin(angle)
            rot = np.eye(3)
            j, k = (axis + 1) % 3, (axis + 2) % 3
            rot[j, j], rot[j, k], rot[k, j], rot[k, k] = c, -s, s, c
            rp = rp @ rot
            pi = rot.T @ pi
        q = quaternion_from_matrix(rp)
        if float(q @ self.q) < 0:
            q = -q
        self.q = q
        self.omega = rp @ (pi / moments)

    def _apply_prescribed(self, t):
        disp, vel, acc = self.prescribed(t)
        disp, vel, acc = (np.asarray(a, dtype=float) for a in (disp, vel, acc))
        self.t = t
        self.x = self._x0 + disp[:3]
        self.v = vel[:3].copy()
        self.accel = acc[:3].copy()
        # rotations about the tank axes through G (exact for one rotational DOF)
        rv = np.array([disp[3], disp[5], disp[4]])
        r = quaternion_to_matrix(quaternion_from_rotation_vector(rv)) @ self._r0
        self.q = quaternion_from_matrix(r @ self._q_body_to_principal)
        self.omega = np.array([vel[3], vel[5], vel[4]])
        self.alpha = np.array([acc[3], acc[5], acc[4]])

    # ------------------------------------------------------------ diagnostics
    def pressure_integral(self, pressure: np.ndarray, acceleration=None):
        """Force (3,) N and moment about G (3,) N m of the surface pressure, -Σ p_s S over layer-0 particles.

        ``pressure`` (n,) Pa: the solver's pressure at the body particles (Adami-extrapolated);
        it is moved to the hull surface point each particle represents with the
        hydrostatic-inertial gradient, p_s = p + ρ0 (g - a)·(x_s - x), except at dry particles
        (p exactly 0, no fluid within the kernel support), whose surface is at p_s = 0.  ``acceleration``
        (n, dim) of the particles defaults to the rigid acceleration.
        """
        pressure = np.asarray(pressure, dtype=float)
        if pressure.shape != (self.layout.n,):
            raise ValueError(f"pressure: expected shape {(self.layout.n,)}, got {pressure.shape}")
        rp = quaternion_to_matrix(self.q)
        r = self._local @ rp.T
        offset = self._soff @ rp.T
        svec = self._svec @ rp.T
        if acceleration is None:
            acc = self.accel + _cross(self.alpha, r) + _cross(self.omega, _cross(self.omega, r))
        else:
            acc = np.zeros_like(r)
            acc[:, :self.dim] = acceleration
        g = np.array([0.0, -self.gravity, 0.0])
        # a dry particle (no fluid in its support: the wall pass leaves exactly 0) stands for a dry surface at
        # atmospheric pressure; extrapolating it to the surface would invent a suction on the hull above water
        p_surface = np.where(pressure != 0.0, pressure + self.rho0 * np.einsum("ij,ij->i", g - acc, offset), 0.0)
        df = -p_surface[:, None] * svec
        return df.sum(axis=0), _cross(r + offset, df).sum(axis=0)
