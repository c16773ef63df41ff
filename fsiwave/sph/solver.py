"""The weakly-compressible SPH solver: time loop, walls, driven groups, diagnostics and restart.

One time step (kick-drift-kick, one force evaluation per step; call order that driven
groups can rely on):

1. dt = min(cfl h/(c0 + |v|max), 0.25 sqrt(h/|a|max), 0.125 h^2/nu) from the state at t.
2. Fluid half kick and drift: v += dt/2 a(t); x += dt v.
3. ``group.step_hook(t, dt)`` for every driven group that has one (a rigid body integrates its own
   half kick and drift here, using the force it received at t).
4. ``group.kinematics(t + dt)`` -> (pos, vel, acc) of its particles, and ``group.surface_velocity(t + dt)``
   for a group that has one: the velocity of the wall's surface that the viscous wall terms and the wall
   power use, when it differs from the particles' own (a bed lattice that stays in place while its
   surface slides; see :class:`fsiwave.motions.PedalBottom`).
5. Neighbour lists are rebuilt if any particle moved more than half the skin.
6. Continuity (density update over dt at mid-step separations, EOS), Adami wall extrapolation,
   momentum: a(t + dt); fluid force on MOVING/BODY particles F(t + dt).
7. ``group.receive_forces(t + dt, F)`` (the pairwise force sum on the group's particles).
8. Fluid half kick v += dt/2 a(t + dt); t += dt.
9. ``group.fluid_hook(t + dt, dt, x, v, kind)`` for every driven group that has one: it may change the
   fluid velocities in place (e.g. a damping zone, :mod:`fsiwave.sph.damping`); the arrays are the
   solver's internal (N, 3) ones, in its private order.

At construction (and after a restart) steps 4, 6 and 7 are run at the initial time, so that a
group always holds the force at the current time when ``step_hook`` is called.
"""

from __future__ import annotations

import math
import os

import numba
import numpy as np

from ..errors import SimulationError
from . import equations as eq
from .integrator import fluid_energies, kick, kick_drift
from .neighbours import Grid, NeighbourLists, max_displacement2
from .params import SPHParams
from .shifting import apply_shift, shift_pass, surface_pass
from .state import BODY, FLUID, MOVING, Particles

_STATE_ARRAYS = ("x", "v", "a", "acc_w", "v_visc", "force", "x_build", "rho", "irho", "p", "m", "rho_t", "drho",
                 "kind", "pub")


class Solver:
    """Weakly-compressible SPH solver for 2D and 3D scenes of fluid, wall, moving-wall and body particles.

    ``particles``: the initial :class:`Particles` (public order, kept for the whole run);
    ``params``: :class:`SPHParams`; ``driven``: objects with ``indices`` (public indices of MOVING or BODY
    particles), ``kinematics(t) -> (pos, vel, acc)`` (each (n, dim), SI units) and optionally
    ``receive_forces(t, forces)`` (N, per metre in 2D) and ``step_hook(t, dt)``; see the module docstring
    for the call order. Raises ValueError on an inconsistent setup (particles outside the domain, c0 too
    small for the scene, spacing larger than the depth, indices that do not address boundary particles).
    """

    def __init__(self, particles: Particles, params: SPHParams, driven=(), t0: float = 0.0, _restart=None):
        if not isinstance(params, SPHParams):
            raise ValueError(f"params: expected SPHParams, got {type(params).__name__}")
        if particles.dim != params.dim:
            raise ValueError(f"particles: dimension {particles.dim} differs from params.dim={params.dim}")
        self.params = params
        self.driven = list(driven)
        self.threads = self._thread_count(params.threads, particles.n)
        numba.set_num_threads(self.threads)
        self._template = particles
        dim = params.dim
        n = particles.n
        self.n = n
        self.dim = dim
        self._codes = params.codes
        self._gravity = np.zeros(3)
        self._gravity[:dim] = params.gravity
        self._g_mag = params.g_magnitude
        self.grid = Grid(params.domain_min, params.domain_max, params.periodic, params.cutoff, dim)
        self.nbl = NeighbourLists(self.grid, n)
        self._skin = params.cutoff - params.support
        self._gscale = 1.0 / params.lattice_gradient_moment if params.gradient_correction else 1.0
        self._group_pub = []
        for k, grp in enumerate(self.driven):
            idx = np.asarray(grp.indices, dtype=np.int64).ravel()
            if idx.size and (idx.min() < 0 or idx.max() >= n):
                raise ValueError(f"driven[{k}].indices: out of range 0..{n - 1}")
            bad = ~np.isin(particles.kind[idx], (MOVING, BODY))
            if bad.any():
                raise ValueError(f"driven[{k}].indices: particle {int(idx[bad][0])} is not a MOVING or BODY particle")
            self._group_pub.append(idx)
        if _restart is None:
            self._init_fresh(particles, t0)
        else:
            self._init_restart(_restart)

    # ------------------------------------------------------------------ setup
    SMALL_N = 3000
    """Below this many particles a step runs on one thread: the fork/join cost of a parallel loop then
    exceeds its gain, badly so on a machine shared with other jobs."""

    LOAD_CHECK_STEPS = 256
    """With ``threads=None`` the thread count is revisited this often (steps) from the machine load."""

    @classmethod
    def _thread_count(cls, requested, n, current=0):
        """Threads for a step: the request if given; else one for small sets or when other jobs already
        occupy the cores (1-minute load average minus our own threads of at least half a core): a parallel
        loop whose threads wait for a descheduled sibling is slower than a serial one."""
        if requested is not None:
            return int(requested)
        if n < cls.SMALL_N:
            return 1
        try:
            others = os.getloadavg()[0] - current
        except OSError:
            others = 0.0
        return 1 if others >= 0.5 else numba.config.NUMBA_NUM_THREADS

    def _alloc(self):
        n = self.n
        for name in ("x", "v", "v_wall", "a", "acc_w", "v_visc", "force", "force_visc", "x_build"):
            setattr(self, name, np.zeros((n, 3)))
        self.work = np.zeros((n, 10))
        # scratch of the particle shifting (recomputed every step, so never reordered)
        self._shepard = np.ones(n)
        self._normal = np.zeros((n, 3))
        self._shift_vec = np.zeros((n, 3))
        for name in ("rho", "rho_new", "irho", "p", "m", "rho_t", "drho"):
            setattr(self, name, np.zeros(n))
        self.kind = np.zeros(n, dtype=np.int32)
        self.pub = np.arange(n, dtype=np.int64)
        self.inv = np.arange(n, dtype=np.int64)

    def _check_setup(self, particles):
        prm = self.params
        for name in ("pos", "vel", "rho", "mass"):
            arr = getattr(particles, name)
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"particles.{name}: contains NaN or infinite values")
        if np.any(particles.rho <= 0) or np.any(particles.mass <= 0):
            raise ValueError("particles: density and mass must be positive")
        lo = np.asarray(prm.domain_min)
        hi = np.asarray(prm.domain_max)
        outside = np.flatnonzero(np.any((particles.pos < lo) | (particles.pos > hi), axis=1))
        if outside.size:
            k = int(outside[0])
            raise ValueError(f"particles: {outside.size} particles start outside the domain "
                             f"{prm.domain_min}..{prm.domain_max}, e.g. particle {k} at {particles.pos[k].tolist()}")
        fluid = particles.kind == FLUID
        if fluid.any() and self._g_mag > 0:
            gdir = np.asarray(prm.gravity) / self._g_mag
            height = -particles.pos[fluid] @ gdir
            depth = float(height.max() - height.min()) + prm.dx
            if prm.dx > 0.5 * depth:
                raise ValueError(f"dx: the spacing {prm.dx} m is too large for the fluid depth {depth:.4g} m "
                                 "(fewer than two particle layers)")
            vmax = float(np.sqrt((particles.vel[fluid] ** 2).sum(axis=1)).max())
            need = max(math.sqrt(self._g_mag * depth), vmax) / prm.max_mach
            if prm.c0 < need * (1 - 1e-9):
                raise ValueError(f"c0: {prm.c0} m/s is too small for this scene (fluid depth {depth:.4g} m, "
                                 f"|v|max {vmax:.4g} m/s): need c0 >= {need:.4g} m/s for Mach <= {prm.max_mach}; "
                                 "see fsiwave.sph.sound_speed")

    def _init_fresh(self, particles, t0):
        self._check_setup(particles)
        self._alloc()
        dim = self.dim
        prm = self.params
        self.x[:, :dim] = particles.pos
        self.v[:, :dim] = particles.vel
        self.v_wall[:, :dim] = particles.vel
        self.acc_w[:, :dim] = particles.acc
        self.rho[:] = particles.rho
        self.m[:] = particles.mass
        self.kind[:] = particles.kind
        fluid = self.kind == FLUID
        if fluid.any() and self._g_mag > 0:
            self._h_ref = float((-(self.x[fluid] @ self._gravity) / self._g_mag).max())
        else:
            self._h_ref = 0.0
        self.t = float(t0)
        self.n_steps = 0
        self.wall_work = 0.0
        self._apply_kinematics(self.t)
        lo = np.asarray(prm.domain_min)
        hi = np.asarray(prm.domain_max)
        for k, idx in enumerate(self._group_pub):
            pos = self.x[idx, :dim]
            bad = np.flatnonzero(np.any((pos < lo) | (pos > hi) | ~np.isfinite(pos), axis=1))
            if bad.size:
                raise ValueError(f"driven[{k}].kinematics: at t0 = {self.t} s particle {int(idx[bad[0]])} is outside "
                                 f"the domain {prm.domain_min}..{prm.domain_max} (at {pos[bad[0]].tolist()})")
        self._rebuild()
        kern, eos, slip, body_slip = self._codes
        from .eos import pressure_from_density

        fluid = self.kind == FLUID  # in the cell order the rebuild just put the arrays in
        self.p[fluid] = pressure_from_density(self.rho[fluid], prm.eos, prm.rho0, prm.c0, prm.gamma)
        self._rates()
        self._power = self._wall_power()
        self._vmax2, self._amax2, bad = self._norms()
        self._deliver_forces(self.t)
        self._public_step = -1

    def _norms(self):
        fl = self.kind == FLUID
        vm = float((self.v[fl] ** 2).sum(axis=1).max()) if fl.any() else 0.0
        am = float((self.a[fl] ** 2).sum(axis=1).max()) if fl.any() else 0.0
        return vm, am, -1

    # ----------------------------------------------------------- components
    def _apply_kinematics(self, t):
        dim = self.dim
        for k, grp in enumerate(self.driven):
            pos, vel, acc = grp.kinematics(t)
            ii = self.inv[self._group_pub[k]]
            self.x[ii, :dim] = pos
            self.v[ii, :dim] = vel
            self.acc_w[ii, :dim] = acc
            surface = getattr(grp, "surface_velocity", None)
            self.v_wall[ii, :dim] = vel if surface is None else surface(t)

    def _rebuild(self):
        order, bad = self.nbl.sort_keys(self.x)
        if bad >= 0:
            self._fail(f"particle {int(self.pub[bad])} ({self._kind_name(bad)}) left the domain at "
                       f"{self.x[bad, :self.dim].tolist()}")
        if not np.array_equal(order, np.arange(self.n)):
            for name in ("x", "v", "v_wall", "acc_w", "rho", "irho", "m", "rho_t", "kind", "pub"):
                arr = getattr(self, name)
                arr[...] = arr[order]
        self.inv[self.pub] = np.arange(self.n)
        self.nbl.build_lists(self.x, self.kind)
        self.x_build[:] = self.x

    def _kind_name(self, i):
        from .state import KIND_NAMES

        return KIND_NAMES.get(int(self.kind[i]), "?")

    def _fail(self, what):
        """Raise SimulationError for the step in progress (number n_steps + 1, starting at time t)."""
        raise SimulationError(f"{what} during step {self.n_steps + 1} (t = {self.t:.6g} s)")

    def _rates(self):
        prm = self.params
        kern, eos, slip, body_slip = self._codes
        nb = self.nbl
        per = self.grid.period
        h = prm.smoothing_length
        eq.wall_pass(self.x, self.v, self.v_wall, self.rho, self.p, self.kind, self.acc_w, nb.nb_start, nb.nb_list,
                     per, h, kern, self.dim, self._gravity, slip, body_slip, eos, prm.rho0, prm.c0, prm.gamma,
                     self.v_visc, self.irho)
        eq.momentum_pass(self.x, self.v_visc, self.irho, self.p, self.m, self.kind, nb.nb_start, nb.nb_list, per,
                         h, kern, self.dim, self._gravity, prm.alpha, prm.nu, prm.c0, slip, body_slip, self.a,
                         self.work, self._gscale)
        if self._group_pub or np.any(self.kind >= MOVING):
            eq.boundary_force_pass(self.x, self.v_visc, self.irho, self.p, self.m, self.kind, nb.nb_start,
                                   nb.nb_list, per, h, kern, self.dim, prm.alpha, prm.nu, prm.c0, slip, body_slip,
                                   self.force, self.force_visc, self._gscale)

    def _shift(self, dt):
        """Particle shifting after the drift (fsiwave.sph.shifting) on the current Verlet lists, with
        CFL Ma = U_max dt / h from the largest fluid speed of the last step."""
        prm = self.params
        nb = self.nbl
        per = self.grid.period
        h = prm.smoothing_length
        kern = self._codes[0]
        surface_pass(self.x, self.kind, nb.nb_start, nb.nb_list, per, h, kern, self.dim, prm.dx, self._shepard,
                     self._normal)
        shift_pass(self.x, self.kind, nb.nb_start, nb.nb_list, per, h, kern, self.dim, prm.dx,
                   prm.shifting * math.sqrt(self._vmax2) * dt / h, self._shepard, self._normal, self._shift_vec)
        apply_shift(self.x, self._shift_vec, self.kind)

    def _wall_power(self):
        """Power (W, per metre in 2D) the MOVING/BODY particles deliver to the fluid: the pressure part of
        their force through their own velocity (the one the continuity equation sees), the viscous part
        through the wall velocity of the viscous terms. A fixed bed lattice moves its particles vertically
        only: its horizontal surface velocity acts on the fluid through the viscous terms alone."""
        if not self._group_pub:
            return 0.0
        total = 0.0
        for idx in self._group_pub:
            ii = self.inv[idx]
            viscous = self.force_visc[ii]
            total -= float(np.sum((self.force[ii] - viscous) * self.v[ii]) + np.sum(viscous * self.v_visc[ii]))
        return total

    def _deliver_forces(self, t):
        dim = self.dim
        for k, grp in enumerate(self.driven):
            take_pressure = getattr(grp, "receive_pressure", None)
            if take_pressure is not None:  # before the forces, so that a group records both of the same step
                take_pressure(self.p[self.inv[self._group_pub[k]]])  # fancy indexing: already a copy
            fn = getattr(grp, "receive_forces", None)
            if fn is not None:
                fn(t, self.force[self.inv[self._group_pub[k]], :dim].copy())

    # -------------------------------------------------------------- stepping
    def stable_dt(self) -> float:
        """Largest stable time step (s) for the current state: CFL, force and viscous limits."""
        prm = self.params
        h = prm.smoothing_length
        dt = prm.cfl * h / (prm.c0 + math.sqrt(self._vmax2))
        if self._amax2 > 0:
            dt = min(dt, 0.25 * math.sqrt(h / math.sqrt(self._amax2)))
        if prm.nu > 0:
            dt = min(dt, 0.125 * h * h / prm.nu)
        return dt

    def step(self, dt: float | None = None) -> float:
        """Advance one time step (s); ``dt`` defaults to :meth:`stable_dt` and may only be smaller. Returns dt."""
        prm = self.params
        if self.params.threads is None and self.n_steps % self.LOAD_CHECK_STEPS == 0:
            self.threads = self._thread_count(None, self.n, self.threads)
        if numba.get_num_threads() != self.threads:
            numba.set_num_threads(self.threads)
        dt_max = self.stable_dt()
        if dt is None:
            dt = dt_max
        elif not (0.0 < dt <= dt_max * (1 + 1e-12)):
            raise ValueError(f"dt: {dt} s must be positive and at most the stable step {dt_max:.4g} s")
        kern, eos, slip, body_slip = self._codes
        dim = self.dim
        t_new = self.t + dt
        kick_drift(self.x, self.v, self.a, self.rho, self.rho_t, self.kind, dt, dim, self._gravity, self._g_mag,
                   self._h_ref, eos, prm.rho0, prm.c0, prm.gamma)
        for grp in self.driven:
            hook = getattr(grp, "step_hook", None)
            if hook is not None:
                hook(self.t, dt)
        self._apply_kinematics(t_new)
        if prm.shifting > 0.0:
            self._shift(dt)
        g = self.grid
        d2, bad, nan = max_displacement2(self.x, self.x_build, g.lo, g.length, g.check, dim)
        if nan >= 0:
            self._fail(f"non-finite position (NaN) of {self._kind_name(nan)} particle {int(self.pub[nan])}")
        if bad >= 0:
            self._fail(f"particle {int(self.pub[bad])} ({self._kind_name(bad)}) left the domain at "
                       f"{self.x[bad, :dim].tolist()}")
        if 4.0 * d2 > self._skin * self._skin:
            self._rebuild()
        nb = self.nbl
        eq.continuity_pass(self.x, self.v, self.rho, self.irho, self.rho_t, self.m, self.kind, nb.nb_start, nb.nb_list,
                           g.period, dt, prm.smoothing_length, kern, dim, prm.delta, prm.c0, eos, prm.rho0,
                           prm.gamma, self.rho_new, self.p, self.drho, self.work, self._gscale)
        self.rho, self.rho_new = self.rho_new, self.rho
        self._rates()
        power = self._wall_power()
        self.wall_work += 0.5 * dt * (self._power + power)
        self._power = power
        self._deliver_forces(t_new)
        vmax2, amax2, bad = kick(self.v, self.a, self.kind, dt, dim)
        if bad >= 0:
            self._fail(f"non-finite acceleration or velocity (NaN) of fluid particle {int(self.pub[bad])}")
        for grp in self.driven:
            relax = getattr(grp, "fluid_hook", None)
            if relax is not None:
                relax(t_new, dt, self.x, self.v, self.kind)
        self.t = t_new
        self.n_steps += 1
        self._vmax2, self._amax2 = vmax2, amax2
        return dt

    def advance(self, t_end: float, callback=None, checkpoint_path=None, checkpoint_every: float | None = None) -> int:
        """Step until ``t == t_end`` exactly (the last steps are shortened); returns the number of steps.

        ``callback(solver)``, if given, is called after every step. With ``checkpoint_path`` and
        ``checkpoint_every`` (s of physical time) a checkpoint is written after the first step that reaches
        each multiple of ``checkpoint_every`` and at t_end; a run killed at any moment and resumed with
        ``Solver.from_checkpoint(path).advance(t_end, ...)`` ends with the uninterrupted result.
        """
        if t_end < self.t:
            raise ValueError(f"t_end: {t_end} s is before the current time {self.t} s")
        if (checkpoint_path is None) != (checkpoint_every is None):
            raise ValueError("checkpoint_every: give both checkpoint_path and checkpoint_every, or neither")
        if checkpoint_every is not None and not checkpoint_every > 0:
            raise ValueError(f"checkpoint_every: must be positive, got {checkpoint_every}")
        next_ck = None
        if checkpoint_every is not None:
            next_ck = (math.floor(self.t / checkpoint_every + 1e-9) + 1) * checkpoint_every
        steps = 0
        while self.t < t_end:
            dt = self.stable_dt()
            remaining = t_end - self.t
            last = False
            if remaining <= dt * (1 + 1e-9):
                dt = remaining
                last = True
            elif remaining < 2.0 * dt:
                dt = 0.5 * remaining
            self.step(min(dt, self.stable_dt()))
            if last:
                self.t = float(t_end)
            steps += 1
            if callback is not None:
                callback(self)
            if next_ck is not None and (self.t >= next_ck * (1 - 1e-12) or self.t == t_end):
                self.save_checkpoint(checkpoint_path)
                while next_ck <= self.t * (1 + 1e-12):
                    next_ck += checkpoint_every
        return steps

    # ------------------------------------------------------------ diagnostics
    @property
    def particles(self) -> Particles:
        """Snapshot of the particles in the original public order (a copy: edits do not affect the run)."""
        if self._public_step != self.n_steps:
            dim = self.dim
            inv = self.inv
            tpl = self._template
            acc = np.zeros((self.n, dim))
            bnd = self.kind[inv] != FLUID
            acc[bnd] = self.acc_w[inv][bnd, :dim]
            self._public = Particles(pos=self.x[inv, :dim].copy(), vel=self.v[inv, :dim].copy(),
                                     rho=self.rho[inv].copy(), pressure=self.p[inv].copy(),
                                     mass=self.m[inv].copy(), kind=self.kind[inv].copy(), ids=tpl.ids.copy(),
                                     acc=acc, normal=tpl.normal.copy(), group=tpl.group.copy())
            self._public_step = self.n_steps
        return self._public

    def fluid_acceleration(self) -> np.ndarray:
        """Acceleration (m/s^2) of every particle at the current time in public order (zero for boundaries)."""
        return self.a[self.inv, :self.dim].copy()

    def energy(self) -> dict:
        """Energy budget (J, per metre in 2D): fluid kinetic, potential (m g y, zero at y = 0), elastic
        (compression) energy, ``wall_work`` done on the fluid by moving walls and bodies since the start,
        and ``total`` = kinetic + potential + elastic - wall_work (constant without dissipation)."""
        prm = self.params
        kern, eos, slip, body_slip = self._codes
        ek, ep, ei = fluid_energies(self.x, self.v, self.rho, self.m, self.kind, self.dim, self._gravity, eos,
                                    prm.rho0, prm.c0, prm.gamma)
        return dict(kinetic=ek, potential=ep, elastic=ei, wall_work=self.wall_work,
                    total=ek + ep + ei - self.wall_work)

    def _points3(self, pts):
        pts = np.asarray(pts, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != self.dim:
            raise ValueError(f"points: expected an array of shape (m, {self.dim}), got {pts.shape}")
        out = np.zeros((pts.shape[0], 3))
        out[:, :self.dim] = pts
        return out

    def probe(self, points):
        """Fluid velocity (m, dim) m/s and pressure (m,) Pa at points (m, dim), by Shepard-normalised kernel
        interpolation over fluid particles; NaN where no fluid lies within the kernel support."""
        from .interpolation import probe_points

        pts = self._points3(points)
        vel = np.zeros((pts.shape[0], 3))
        p = np.zeros(pts.shape[0])
        g = self.grid
        prm = self.params
        probe_points(pts, self.x, self.v, self.rho, self.p, self.m, self.kind, self.nbl.cell_start, g.lo, g.length,
                     g.ncell, g.period, self.dim, prm.smoothing_length, self._codes[0], vel, p)
        return vel[:, :self.dim], p

    def surface_elevation(self, x, z=None) -> np.ndarray:
        """Free-surface height y (m) above each gauge position x (m) (and z in 3D): the highest point of the
        vertical line where the kernel-summed fluid volume fraction sum_j V_j W equals 1/2; NaN if dry."""
        from .interpolation import surface_heights

        gx = np.atleast_1d(np.asarray(x, dtype=float))
        if self.dim == 3:
            if z is None:
                raise ValueError("z: gauge z positions are required in 3D")
            gz = np.broadcast_to(np.atleast_1d(np.asarray(z, dtype=float)), gx.shape).copy()
        else:
            gz = np.zeros_like(gx)
        out = np.zeros(gx.shape[0])
        g = self.grid
        prm = self.params
        surface_heights(gx, gz, self.x, self.rho, self.m, self.kind, self.nbl.cell_start, g.lo, g.length, g.ncell,
                        g.period, self.dim, prm.smoothing_length, self._codes[0], prm.dx, out)
        return out

    # ---------------------------------------------------------------- restart
    def save_checkpoint(self, path) -> None:
        """Write the complete solver state to an HDF5 file at ``path`` atomically (temporary file, then
        rename); driven groups with ``state_dict()`` have their state stored too."""
        from ..io.checkpoint import write_checkpoint

        arrays = {name: getattr(self, name) for name in _STATE_ARRAYS}
        arrays["nb_start"] = self.nbl.nb_start
        arrays["nb_list"] = self.nbl.nb_list[: int(self.nbl.nb_start[-1])]
        arrays["cell_start"] = self.nbl.cell_start
        for name in ("pos", "vel", "rho", "pressure", "mass", "kind", "ids", "acc", "normal", "group"):
            arrays["template/" + name] = getattr(self._template, name)
        scalars = dict(t=self.t, n_steps=self.n_steps, wall_work=self.wall_work, power=self._power,
                       vmax2=self._vmax2, amax2=self._amax2, h_ref=self._h_ref, n_builds=self.nbl.n_builds)
        groups = []
        for grp in self.driven:
            fn = getattr(grp, "state_dict", None)
            groups.append(fn() if fn is not None else None)
        write_checkpoint(path, arrays, params=self.params.to_dict(), scalars=scalars, groups=groups)

    @classmethod
    def from_checkpoint(cls, path, driven=()) -> "Solver":
        """Rebuild a solver from a checkpoint written by :meth:`save_checkpoint` (verified on load); the
        ``driven`` groups must be the same kind of objects as in the saved run (their ``load_state_dict`` is
        called with the saved state when they have one). Continuing gives the uninterrupted result to round-off."""
        from ..io.checkpoint import read_checkpoint

        arrays, params, scalars, groups = read_checkpoint(path)
        prm = SPHParams.from_dict(params)
        driven = list(driven)
        if len(driven) != len(groups):
            raise ValueError(f"driven: the checkpoint has {len(groups)} driven groups, got {len(driven)}")
        for grp, state in zip(driven, groups):
            if state is not None:
                fn = getattr(grp, "load_state_dict", None)
                if fn is None:
                    raise ValueError(f"driven: group {grp!r} has no load_state_dict for its saved state")
                fn(state)
        tpl = Particles(**{name: arrays["template/" + name] for name in
                           ("pos", "vel", "rho", "pressure", "mass", "kind", "ids", "acc", "normal", "group")})
        return cls(tpl, prm, driven=driven, _restart=(arrays, scalars))

    def _init_restart(self, restart):
        arrays, scalars = restart
        self._alloc()
        for name in _STATE_ARRAYS:
            getattr(self, name)[...] = arrays[name]
        self.v_wall[...] = self.v  # driven groups set theirs again at the next step's kinematics
        self.inv[self.pub] = np.arange(self.n)
        nb = self.nbl
        nb.nb_start[:] = arrays["nb_start"]
        nb.nb_list = np.ascontiguousarray(arrays["nb_list"], dtype=np.int32)
        nb.cell_start[:] = arrays["cell_start"]
        nb.n_builds = int(scalars["n_builds"])
        self.t = float(scalars["t"])
        self.n_steps = int(scalars["n_steps"])
        self.wall_work = float(scalars["wall_work"])
        self._power = float(scalars["power"])
        self._vmax2 = float(scalars["vmax2"])
        self._amax2 = float(scalars["amax2"])
        self._h_ref = float(scalars["h_ref"])
        self._public_step = -1
        self._deliver_forces(self.t)
