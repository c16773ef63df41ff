"""The pedal-wavemaker tank: a periodic channel whose bottom moves on the orbits of linear theory.

Geometry (SI units, y up, still surface y = 0): a fluid layer of depth h on a lattice of spacing dx
over 0 ≤ x < L (periodic, L an integer number of wavelengths) and, in 3D, 0 ≤ z < W (periodic or
between wall layers). Under the fluid, enough bottom wall layers to cover the kernel support are
driven by :class:`fsiwave.motions.PedalBottom` with the orbit (x_b, y_b) from
``fsiwave.theory.pedal_design``, given the viscosity the SPH scheme really has (artificial
α h c₀/8 in 2D, /10 in 3D, plus the laminar ν), so that the recorded prediction compares like with
like. The solver box leaves room above the surface for the crest and below the bottom for its orbit.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from fsiwave.constants import GRAVITY, TAIT_GAMMA, WATER_DENSITY
from fsiwave.motions import PedalBottom, Ramp
from fsiwave.scenes.base import Scene
from fsiwave.scenes.config import Config, ConfigError
from fsiwave.scenes.settling import settled_start
from fsiwave.sph import FLUID, MOVING, WALL, Particles, SPHParams, fluid_block, sound_speed, wall_block
from fsiwave.sph.eos import density_from_pressure
from fsiwave.sph.params import kernel_support, wall_layers

__all__ = ["build", "drive_frequency", "steady_wave_particles"]


def drive_frequency(config: Config) -> float | None:
    """Forcing angular frequency ω = ω̄ √(g k) (rad/s), or None when ω̄ = 0 (the design mode chooses)."""
    if config.wave.omega_bar == 0:
        return None
    return config.wave.omega_bar * math.sqrt(GRAVITY * config.wave_number)


def _with(block: Particles, group: int, normal=None) -> Particles:
    """The block with its driven-group code (and wall normals) set."""
    block.group[:] = group
    if normal is not None:
        block.normal[:] = normal
    return block


def steady_wave_particles(particles: Particles, response, k: float, length: float, c0: float,
                          rho0: float = WATER_DENSITY, g: float = GRAVITY) -> Particles:
    """A copy of a resting pedal tank's ``particles`` placed inside the steady linear wave at t = 0.

    Every fluid particle, at mean position (x, y) with y clipped to [-h, 0], is displaced by the linear
    viscous pedal solution ``response`` (:class:`fsiwave.theory.PedalResponse`, wave number ``k`` in rad/m)
    by Re(ξ e^{ikx}), given the velocity Re((u, v) e^{ikx}) (m/s), and the pressure the linear solution
    has on the particle, p = p_rest + Re((p_dyn(y) − ρ0 g ξ_y(y)) e^{ikx}) (Pa; p_dyn = iωρ0φ; p_rest the
    particle's own pressure at rest: −ρ0 g y on the lattice, the scheme's own on a settled start), with the
    density of the Tait state (γ = 7, sound speed ``c0`` m/s, reference ``rho0`` kg/m³) at that pressure
    and the mass kept. In the deep-water Airy limit the pressure correction vanishes (paths are isobars);
    in finite depth and for forcing off the free-wave frequency it does not. x wraps into [0, ``length``).
    Together with a bottom already on its orbit (no ramp) no free wave is excited, so the tank is steady
    from the start up to the discretisation's own adjustment. Walls are left as they are.
    """
    fluid = np.flatnonzero(particles.kind == FLUID)
    h = float(np.asarray(response.h))
    x0 = particles.pos[fluid, 0]
    y0 = np.clip(particles.pos[fluid, 1], -h, 0.0)
    phase = np.exp(1j * k * x0)
    xi_x, xi_y = (np.asarray(c, dtype=complex) for c in response.displacement(y0))
    u, v = np.asarray(response.u(y0), dtype=complex), np.asarray(response.v(y0), dtype=complex)
    p_dyn = np.asarray(response.pressure(y0, rho=rho0), dtype=complex)
    pos, vel = particles.pos.copy(), particles.vel.copy()
    rho, pressure = particles.rho.copy(), particles.pressure.copy()
    pos[fluid, 0] = (x0 + np.real(xi_x * phase)) % length
    pos[fluid, 1] += np.real(xi_y * phase)
    vel[fluid, 0] = np.real(u * phase)
    vel[fluid, 1] = np.real(v * phase)
    p = np.maximum(particles.pressure[fluid] + np.real((p_dyn - rho0 * g * xi_y) * phase), 0.0)
    pressure[fluid] = p
    rho[fluid] = density_from_pressure(p, "tait", rho0, c0, TAIT_GAMMA)
    return dataclasses.replace(particles, pos=pos, vel=vel, rho=rho, pressure=pressure)


def build(config: Config) -> Scene:
    """Assemble the pedal tank of a validated config: particles, solver parameters, bottom motion, theory."""
    from fsiwave.theory import PedalDesign, dispersion_omega, pedal_design, pedal_response, sph_effective_viscosity

    tank, wave, sph = config.tank, config.wave, config.sph
    dim, h, L, dx = tank.dim, tank.depth, tank.length, sph.dx
    k = config.wave_number

    # c0 must not depend on the design (which depends on ν ∝ c0): size it from the target wave speed.
    omega_guess = drive_frequency(config) or float(dispersion_omega(k, h))
    u_max = 2.0 * wave.amplitude * omega_guess
    # A steady start puts crests and troughs in the initial column that the solver's Mach check measures.
    column = h + (2.0 * wave.amplitude + dx if config.start == "steady" else 0.0)
    c0 = sph.c0 if sph.c0 > 0 else sound_speed(column, u_max, GRAVITY)
    nu = sph_effective_viscosity(sph.alpha, sph.h_factor * dx, c0, dim) + sph.nu
    still = config.still
    try:
        # Still water (amplitude 0): a design at a nominal amplitude fixes ω; the orbit is then set to zero.
        design = pedal_design(h, wave.wavelength, 1e-3 * h if still else wave.amplitude,
                              omega=drive_frequency(config), nu=nu, mode=wave.mode, g=GRAVITY)
    except ValueError as exc:  # e.g. an inviscid free-wave design, resonant and unbounded
        raise ConfigError(f"wave.mode: {exc}") from None
    omega = float(design.omega)
    if wave.pedal_diameter > 0:
        # A prescribed circular orbit: the theory now predicts the amplitude instead of meeting a target.
        radius = 0.5 * wave.pedal_diameter
        response = pedal_response(h, wave.wavelength, omega, nu, radius, radius, GRAVITY)
        design = PedalDesign(x_b=complex(radius), y_b=complex(radius), omega=omega, k=k, h=h,
                             wavelength=wave.wavelength, amplitude=float(abs(response.eta)), nu=nu, mode=wave.mode,
                             response=response)
    period = 2 * math.pi / omega
    theory_amplitude = 0.0 if still else float(abs(design.response.eta))
    target_amplitude = theory_amplitude if wave.pedal_diameter > 0 else wave.amplitude
    x_b, y_b = (0j, 0j) if still else (complex(design.x_b), complex(design.y_b))

    support = kernel_support(sph.h_factor, dx)
    layers = wall_layers(sph.h_factor)

    # Fluid lattice: x periodic on [0, L), y in (-h, 0) (z in (0, W) in 3D), hydrostatic density.
    z_extent = ((0.0,), (tank.width,)) if dim == 3 else ((), ())
    fluid = fluid_block((0.0, -h) + z_extent[0], (L, 0.0) + z_extent[1], dx, WATER_DENSITY, GRAVITY, 0.0, c0,
                        eos="tait", gamma=TAIT_GAMMA)
    # Moving bottom: `layers` rows below y = -h, normals pointing up into the fluid.
    up = np.zeros(dim)
    up[1] = 1.0
    bottom = _with(wall_block((0.0, -h - layers * dx) + z_extent[0], (L, -h) + z_extent[1], dx, WATER_DENSITY, kind=MOVING),
                   0, up)
    blocks = [fluid, bottom]

    top = 3.0 * max(wave.amplitude, theory_amplitude) + 2 * support  # room for the crest (and splash)
    if dim == 3 and tank.sides == "walls":
        # Fixed side walls at z < 0 and z > W, from the bottom wall to above the highest crest.
        for z_lo, z_hi, nz_sign in ((-layers * dx, 0.0, 1.0), (tank.width, tank.width + layers * dx, -1.0)):
            inward = np.zeros(dim)
            inward[2] = nz_sign
            rows = int(math.floor((h + layers * dx + top) / dx + 1e-9))
            side = wall_block((0.0, -h - layers * dx, z_lo), (L, -h - layers * dx + rows * dx, z_hi), dx, WATER_DENSITY,
                              kind=WALL)
            blocks.append(_with(side, -1, inward))
    particles = Particles.concatenate(blocks)
    bottom_indices = np.flatnonzero(particles.kind == MOVING)

    plate = wave.wavelength / wave.segments if wave.bottom == "segments" else 0.0
    steady = config.start == "steady"
    motion = PedalBottom(indices=bottom_indices, reference_pos=particles.pos[bottom_indices].copy(),
                         x_b=x_b, y_b=y_b, k=float(design.k), omega=omega,
                         ramp=Ramp(0.0 if steady else wave.ramp_periods * period), plate_length=plate,
                         lattice=wave.bed_lattice if plate == 0 else "material")

    orbit = max(abs(x_b), abs(y_b))
    y_min = -h - layers * dx - orbit - support
    if dim == 2:
        domain_min, domain_max, periodic, gravity = (0.0, y_min), (L, top), (True, False), (0.0, -GRAVITY)
    else:
        z_lo, z_hi = (0.0, tank.width) if tank.sides == "periodic" else (-layers * dx - support,
                                                                       tank.width + layers * dx + support)
        domain_min, domain_max = (0.0, y_min, z_lo), (L, top, z_hi)
        periodic, gravity = (True, False, tank.sides == "periodic"), (0.0, -GRAVITY, 0.0)
    try:
        params = SPHParams(dim=dim, dx=dx, h_factor=sph.h_factor, kernel=sph.kernel, rho0=WATER_DENSITY, c0=c0, eos="tait",
                           gamma=TAIT_GAMMA, alpha=sph.alpha, nu=sph.nu, delta=sph.delta,
                           shifting=sph.shifting, gravity=gravity,
                           cfl=sph.cfl, domain_min=domain_min, domain_max=domain_max, periodic=periodic,
                           slip="no-slip", threads=sph.threads or None)
    except ValueError as exc:
        # The solver's own limits (e.g. a periodic axis shorter than three neighbour cells) name its
        # parameters; say which scene key sets them.
        key = {"axis 0": "tank.length", "axis 2": "tank.width"}
        name = next((v for k, v in key.items() if k in str(exc)), "sph")
        raise ConfigError(f"{name}: {exc}") from None
    settle_info = {}
    if sph.settle:
        particles, settle_info = settled_start(particles, params, h)
    if steady:
        particles = steady_wave_particles(particles, design.response, float(design.k), L, c0, WATER_DENSITY, GRAVITY)

    probes_x = np.asarray(config.output.probes_x, dtype=float)
    n_level = max(8, int(round(L / (2 * dx))))
    info = {
        "scene": "pedal", "nu_effective": nu, "nu_artificial": nu - sph.nu, "c0": c0, "k": float(design.k),
        "orbit_x_b_abs": abs(x_b), "orbit_y_b_abs": abs(y_b), "orbit_x_b_phase": math.atan2(x_b.imag, x_b.real),
        "orbit_y_b_phase": math.atan2(y_b.imag, y_b.real), "theory_eta_phase": float(np.angle(design.response.eta)),
        "pedal_diameter": 2 * orbit, "wall_layers": layers, "design_mode": wave.mode,
        "n_fluid": int(fluid.n), "n_bottom": int(bottom.n), "start": config.start, **settle_info,
    }
    return Scene(config=config, particles=particles, params=params, driven=(motion,), omega=omega, period=period,
                 t_end=config.run.periods * period, probes_x=probes_x, target_amplitude=target_amplitude,
                 theory_amplitude=theory_amplitude, theory=design,
                 probe_z=0.5 * tank.width if dim == 3 else None, still_level=0.0,
                 level_x=(np.arange(n_level) + 0.5) * L / n_level,
                 bottom_y=-h - orbit - 0.5 * dx, info=info)  # below the lowest bed position: through the wall
