"""Neighbour loops of the weakly-compressible SPH equations (compiled with numba, parallel over particles).

All loops are gathers over the Verlet lists of particles sorted by cell: each particle
accumulates its own sums in a fixed order, so results do not depend on the thread count.
Notation: r_ij = r_i - r_j, V_j = m_j / rho_j, grad_i W_ij = F_ij r_ij (see kernels.py).

* Continuity with density diffusion (Antuono et al. 2010, with the hydrostatic correction of
  Fourtakas et al. 2019 applied per particle):
      drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij
                  + delta h c0 sum_{j fluid} 2 (rhoT_j - rhoT_i) (r_ji . grad_i W_ij) / |r_ij|^2 V_j,
  where rhoT = rho - rho_H(height) is the density minus its hydrostatic value, so a column at rest
  is an exact steady state of the diffusion term.
* Momentum (Monaghan 1992/2005):
      dv_i/dt = - sum_j m_j (p_i + p_j)/(rho_i rho_j) grad_i W_ij - sum_j m_j Pi_ij grad_i W_ij
                + sum_j m_j nu (rho_i + rho_j)/(rho_i rho_j) (r_ij . grad_i W_ij)/(r^2 + eta^2) v_ij + g,
  with Pi_ij = -alpha h c0 (v_ij . r_ij)/(r^2 + eta^2) / rho_bar_ij (1/rho_bar = (1/rho_i + 1/rho_j)/2) when v_ij . r_ij < 0 (Monaghan 1992),
  eta^2 = 0.01 h^2, and the laminar term of Morris, Fox & Zhu (1997).
* Walls: generalised wall boundary of Adami, Hu & Adams (2012):
      p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf,  rho_w = EOS^-1(p_w),
      no-slip: v_w,visc = 2 v_w - sum_f v_f W_wf / sum_f W_wf; free slip: no viscous wall term.
  The condition is chosen separately for BODY particles (``body_slip``) and for the other walls (``slip``).
"""

import math

import numba

from .eos import eos_density, eos_pressure
from .jit import jit
from .kernels import kernel_f, kernel_sigma, kernel_w
from .neighbours import min_image
from .state import BODY, FLUID, MOVING

FREE_SLIP = 1


@jit(inline=True)
def _free_slip(kind_j, slip, body_slip):
    """True when boundary particle j has no viscous wall term (its condition is free slip)."""
    return (body_slip if kind_j == BODY else slip) == FREE_SLIP


@jit(parallel=True)
def _pack_continuity(x, v, irho, rho_t, m, kind, work):
    n = x.shape[0]
    for j in numba.prange(n):
        work[j, 0] = x[j, 0]
        work[j, 1] = x[j, 1]
        work[j, 2] = x[j, 2]
        work[j, 3] = v[j, 0]
        work[j, 4] = v[j, 1]
        work[j, 5] = v[j, 2]
        work[j, 6] = m[j] * irho[j]
        work[j, 7] = rho_t[j]
        work[j, 8] = 1.0 if kind[j] == FLUID else 0.0


@jit(parallel=True)
def _continuity_loop(work, rho, kind, nb_start, nb_list, period, dt, h, kern, dim, delta, c0, eos, rho0,
                     gamma, rho_new, p, drho, grad_scale):
    n = work.shape[0]
    sig = grad_scale * kernel_sigma(kern, dim, h) / (h * h)
    inv_h = 1.0 / h
    cdiff = -2.0 * delta * h * c0
    half = 0.5 * dt
    for i in numba.prange(n):
        if kind[i] != FLUID:
            rho_new[i] = rho[i]
            continue
        xi0, xi1, xi2 = work[i, 0], work[i, 1], work[i, 2]
        vi0, vi1, vi2 = work[i, 3], work[i, 4], work[i, 5]
        rti = work[i, 7]
        acc_div = 0.0
        acc_dif = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            u0 = vi0 - work[j, 3]
            u1 = vi1 - work[j, 4]
            u2 = vi2 - work[j, 5]
            r0 = min_image(xi0 - work[j, 0], period[0]) - half * u0
            r1 = xi1 - work[j, 1] - half * u1
            r2 = min_image(xi2 - work[j, 2], period[2]) - half * u2
            rr = r0 * r0 + r1 * r1 + r2 * r2
            # entries beyond the support (the Verlet skin) give f = 0: no branch needed
            fv = sig * kernel_f(math.sqrt(rr) * inv_h, kern) * work[j, 6]
            acc_div += fv * (u0 * r0 + u1 * r1 + u2 * r2)
            acc_dif += work[j, 8] * (work[j, 7] - rti) * fv
        rate = rho[i] * acc_div + cdiff * acc_dif
        drho[i] = rate
        rn = rho[i] + dt * rate
        rho_new[i] = rn
        p[i] = eos_pressure(rn, eos, rho0, c0, gamma)


def continuity_pass(x, v, rho, irho, rho_t, m, kind, nb_start, nb_list, period, dt, h, kern, dim,
                    delta, c0, eos, rho0, gamma, rho_new, p, drho, work, grad_scale=1.0):
    """Advance fluid densities over dt with the continuity rate at mid-step positions, then apply the EOS.

    Mid-step separations are r_ij - dt/2 v_ij (positions are at the end of the drift, velocities at
    mid-step); irho = 1/rho. Writes rho_new (kg/m^3), the pressure p (Pa) of fluid particles and the rate
    drho. Boundary particles keep their density. ``work`` is an (N, 10) scratch array: the neighbour data
    are packed row-wise first, so that one neighbour costs one or two cache lines.
    """
    _pack_continuity(x, v, irho, rho_t, m, kind, work)
    _continuity_loop(work, rho, kind, nb_start, nb_list, period, dt, h, kern, dim, delta, c0, eos, rho0,
                     gamma, rho_new, p, drho, float(grad_scale))


@jit(parallel=True)
def wall_pass(x, v, v_wall, rho, p, kind, acc_w, nb_start, nb_list, period, h, kern, dim, gravity,
              slip, body_slip, eos, rho0, c0, gamma, v_visc, irho):
    """Adami et al. (2012) wall state: pressure p (Pa) and density rho of boundary particles from their
    fluid neighbours, including the hydrostatic (g - a_w) term, and the velocity v_visc (m/s) seen by
    the viscous terms (no-slip extrapolation or the wall's own velocity for free slip; ``body_slip`` for
    BODY particles, ``slip`` for the others); also irho = 1/rho
    of every particle (fluid densities must be up to date). ``v_wall`` is the velocity of the wall's
    surface at each boundary particle (m/s): the particle's own velocity, except for a wall whose
    particles stay in place while its surface slides past them (a pedal bed on a fixed lattice)."""
    n = x.shape[0]
    inv_h = 1.0 / h
    g0, g1, g2 = gravity[0], gravity[1], gravity[2]
    for i in numba.prange(n):
        if kind[i] == FLUID:
            v_visc[i, 0] = v[i, 0]
            v_visc[i, 1] = v[i, 1]
            v_visc[i, 2] = v[i, 2]
            irho[i] = 1.0 / rho[i]
            continue
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        sw = 0.0
        sp = 0.0
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        sv0 = 0.0
        sv1 = 0.0
        sv2 = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            r0 = min_image(xi0 - x[j, 0], period[0])
            r1 = xi1 - x[j, 1]
            r2 = min_image(xi2 - x[j, 2], period[2])
            rr = r0 * r0 + r1 * r1 + r2 * r2
            w = kernel_w(math.sqrt(rr) * inv_h, kern)
            sw += w
            sp += p[j] * w
            rw = rho[j] * w
            s0 += rw * r0
            s1 += rw * r1
            s2 += rw * r2
            sv0 += v[j, 0] * w
            sv1 += v[j, 1] * w
            sv2 += v[j, 2] * w
        if sw > 1e-12:
            pw = (sp + (g0 - acc_w[i, 0]) * s0 + (g1 - acc_w[i, 1]) * s1 + (g2 - acc_w[i, 2]) * s2) / sw
            p[i] = pw
            rw = eos_density(pw, eos, rho0, c0, gamma)
            rho[i] = rw
            irho[i] = 1.0 / rw
            if _free_slip(kind[i], slip, body_slip):
                v_visc[i, 0] = v_wall[i, 0]
                v_visc[i, 1] = v_wall[i, 1]
                v_visc[i, 2] = v_wall[i, 2]
            else:
                v_visc[i, 0] = 2.0 * v_wall[i, 0] - sv0 / sw
                v_visc[i, 1] = 2.0 * v_wall[i, 1] - sv1 / sw
                v_visc[i, 2] = 2.0 * v_wall[i, 2] - sv2 / sw
        else:
            p[i] = 0.0
            rho[i] = rho0
            irho[i] = 1.0 / rho0
            v_visc[i, 0] = v_wall[i, 0]
            v_visc[i, 1] = v_wall[i, 1]
            v_visc[i, 2] = v_wall[i, 2]


@jit(parallel=True)
def _pack_momentum(x, v_visc, irho, p, m, kind, slip, body_slip, work):
    n = x.shape[0]
    for j in numba.prange(n):
        work[j, 0] = x[j, 0]
        work[j, 1] = x[j, 1]
        work[j, 2] = x[j, 2]
        work[j, 3] = v_visc[j, 0]
        work[j, 4] = v_visc[j, 1]
        work[j, 5] = v_visc[j, 2]
        work[j, 6] = p[j]
        work[j, 7] = irho[j]
        work[j, 8] = m[j]
        work[j, 9] = 1.0 if kind[j] == FLUID else (0.0 if _free_slip(kind[j], slip, body_slip) else 1.0)


@jit(parallel=True)
def _momentum_loop(work, kind, nb_start, nb_list, period, h, kern, dim, gravity, alpha, nu, c0, a, grad_scale):
    n = work.shape[0]
    sig = grad_scale * kernel_sigma(kern, dim, h) / (h * h)
    inv_h = 1.0 / h
    eta2 = 0.01 * h * h
    ahc = alpha * h * c0
    g0, g1, g2 = gravity[0], gravity[1], gravity[2]
    for i in numba.prange(n):
        if kind[i] != FLUID:
            a[i, 0] = 0.0
            a[i, 1] = 0.0
            a[i, 2] = 0.0
            continue
        xi0, xi1, xi2 = work[i, 0], work[i, 1], work[i, 2]
        vi0, vi1, vi2 = work[i, 3], work[i, 4], work[i, 5]
        pi_ = work[i, 6]
        iri = work[i, 7]
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        for k in range(nb_start[i], nb_start[i + 1]):
            j = nb_list[k]
            r0 = min_image(xi0 - work[j, 0], period[0])
            r1 = xi1 - work[j, 1]
            r2 = min_image(xi2 - work[j, 2], period[2])
            rr = r0 * r0 + r1 * r1 + r2 * r2
            # entries beyond the support (the Verlet skin) give f = 0: no branch needed
            f = sig * kernel_f(math.sqrt(rr) * inv_h, kern)
            irj = work[j, 7]
            mj = work[j, 8]
            u0 = vi0 - work[j, 3]
            u1 = vi1 - work[j, 4]
            u2 = vi2 - work[j, 5]
            ur = u0 * r0 + u1 * r1 + u2 * r2
            inv_d = 1.0 / (rr + eta2)
            mv = mj * work[j, 9]  # zero for free-slip walls: no viscous wall term
            # pressure, then branch-free artificial viscosity (only approaching pairs, ur < 0, contribute)
            coef = -mj * (pi_ + work[j, 6]) * (iri * irj) + mv * ahc * min(ur, 0.0) * inv_d * 0.5 * (iri + irj)
            a0 += coef * f * r0
            a1 += coef * f * r1
            a2 += coef * f * r2
            if nu > 0.0:
                lam = mv * nu * (iri + irj) * f * rr * inv_d
                a0 += lam * u0
                a1 += lam * u1
                a2 += lam * u2
        a[i, 0] = a0 + g0
        a[i, 1] = a1 + g1
        a[i, 2] = a2 + g2


def momentum_pass(x, v_visc, irho, p, m, kind, nb_start, nb_list, period, h, kern, dim, gravity,
                  alpha, nu, c0, slip, body_slip, a, work, grad_scale=1.0):
    """Acceleration a (m/s^2) of fluid particles: pressure gradient, Monaghan artificial viscosity,
    Morris laminar viscosity and gravity; boundary particles get a = 0 here. irho = 1/rho (m^3/kg);
    the mean density of the artificial viscosity is taken as 1/rho_bar = (1/rho_i + 1/rho_j)/2.
    ``work`` is an (N, 10) scratch array for the packed neighbour data."""
    _pack_momentum(x, v_visc, irho, p, m, kind, slip, body_slip, work)
    _momentum_loop(work, kind, nb_start, nb_list, period, h, kern, dim, gravity, alpha, nu, c0, a, float(grad_scale))


@jit(parallel=True)
def boundary_force_pass(x, v_visc, irho, p, m, kind, nb_start, nb_list, period, h, kern, dim,
                        alpha, nu, c0, slip, body_slip, force, force_visc, grad_scale):
    """Force (N, per metre in 2D) of the fluid on each MOVING/BODY particle: minus the sum of the pair
    terms that the momentum pass gives its fluid neighbours (so the exchange conserves momentum), and in
    ``force_visc`` its viscous part alone (artificial and laminar): the pressure part acts through the
    particle's own motion, the viscous part through the wall velocity ``v_visc`` of the viscous terms, so
    the power a wall delivers needs the two apart. ``grad_scale`` must be the one given to the momentum pass."""
    n = x.shape[0]
    sig = grad_scale * kernel_sigma(kern, dim, h) / (h * h)
    inv_h = 1.0 / h
    eta2 = 0.01 * h * h
    ahc = alpha * h * c0
    for w in numba.prange(n):
        kw = kind[w]
        if kw != MOVING and kw != BODY:
            for d in range(3):
                force[w, d] = 0.0
                force_visc[w, d] = 0.0
            continue
        xw0, xw1, xw2 = x[w, 0], x[w, 1], x[w, 2]
        vw0, vw1, vw2 = v_visc[w, 0], v_visc[w, 1], v_visc[w, 2]
        irw = irho[w]
        pw = p[w]
        mw = m[w]
        wall_visc = not _free_slip(kw, slip, body_slip)
        f0 = 0.0
        f1 = 0.0
        f2 = 0.0
        g0 = 0.0
        g1 = 0.0
        g2 = 0.0
        for k in range(nb_start[w], nb_start[w + 1]):
            i = nb_list[k]
            # separation and relative velocity from the fluid particle's side (r_iw = r_i - r_w)
            r0 = min_image(x[i, 0] - xw0, period[0])
            r1 = x[i, 1] - xw1
            r2 = min_image(x[i, 2] - xw2, period[2])
            rr = r0 * r0 + r1 * r1 + r2 * r2
            f = sig * kernel_f(math.sqrt(rr) * inv_h, kern)
            iri = irho[i]
            c = -m[i] * mw * (p[i] + pw) * (iri * irw) * f
            f0 -= c * r0
            f1 -= c * r1
            f2 -= c * r2
            if wall_visc:
                u0 = v_visc[i, 0] - vw0
                u1 = v_visc[i, 1] - vw1
                u2 = v_visc[i, 2] - vw2
                ur = u0 * r0 + u1 * r1 + u2 * r2
                inv_d = 1.0 / (rr + eta2)
                cv = m[i] * mw * ahc * min(ur, 0.0) * inv_d * 0.5 * (iri + irw) * f
                g0 -= cv * r0
                g1 -= cv * r1
                g2 -= cv * r2
                if nu > 0.0:
                    lam = mw * nu * (iri + irw) * f * rr * inv_d
                    g0 -= m[i] * lam * u0
                    g1 -= m[i] * lam * u1
                    g2 -= m[i] * lam * u2
        force[w, 0] = f0 + g0
        force[w, 1] = f1 + g1
        force[w, 2] = f2 + g2
        force_visc[w, 0] = g0
        force_visc[w, 1] = g1
        force_visc[w, 2] = g2
