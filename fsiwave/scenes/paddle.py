"""The paddle wave tank: a piston or hinged-flap wavemaker at x = 0 and an absorbing far end.

Geometry (2D, SI units, y up, still surface y = 0, bottom y = -h; x measured from the paddle's mean
position, so ``output.probes_x`` are distances from the paddle):

- fluid on a lattice of spacing dx over 0 < x < L_f (L_f = ``tank.length`` rounded down to whole
  spacings), -h < y < 0, hydrostatic density;
- the paddle: ``max(paddle.thickness_layers, kernel support / dx)`` particle layers behind x = 0, from
  the bottom to above the highest crest, driven by :class:`fsiwave.motions.PistonPaddle` (horizontal
  stroke) or :class:`fsiwave.motions.FlapPaddle` (rotation about a hinge at x = 0, ``paddle.hinge_height``
  above the bottom; the plate below a raised hinge is a fixed wall, as in Biésel's flap theory);
- fixed walls: a bottom that reaches behind the paddle's rearmost position, a vertical end wall at L_f;
- the absorber (``beach.type``): ``damping`` = a sponge over the last ``beach.length`` metres inside the
  tank (:class:`fsiwave.sph.damping.DampingZone`, relaxation rate rising quadratically to
  ``beach.strength``), or ``slope`` = a plane beach of fixed wall particles rising with ``beach.slope``
  from its toe at L_f - ``beach.length`` (fluid above the beach only).

The user asks for a wave, not a stroke: ``wave.wavelength`` and ``wave.amplitude`` are the free
progressive wave the paddle must make, the frequency follows from the finite-depth dispersion relation
ω² = g k tanh kh (``wave.omega_bar`` is not used), and the stroke at the still-water level from the
Biésel transfer function H/S (``fsiwave.theory.piston_height_to_stroke``/``flap_height_to_stroke``),
unless ``paddle.stroke`` is given (then the wave follows from it). The paddle starts with a
``wave.ramp_periods`` cosine ramp. Refused with a :class:`ConfigError` naming the key: a stroke larger
than the depth, a wave above the breaking limit H/λ > 0.14 tanh kh, a hinge at or above the still water
or below the bottom, a 3D tank. Empty ``output.probes_x`` puts probes every λ/10 along the whole tank.
A damping zone shorter than :data:`SHORT_DAMPING_ZONE` wavelengths gets a warning: its reflection grows
quickly below one wavelength (docs/paddle.md, "Absorbers").
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from fsiwave.constants import GRAVITY, TAIT_GAMMA, WATER_DENSITY
from fsiwave.motions import FlapPaddle, PistonPaddle, Ramp
from fsiwave.scenes.base import Scene
from fsiwave.scenes.config import BREAKING_STEEPNESS, Config, ConfigError
from fsiwave.scenes.settling import settled_start
from fsiwave.sph import FLUID, MOVING, WALL, Particles, SPHParams, fluid_block, sound_speed
from fsiwave.sph.damping import DampingZone
from fsiwave.sph.params import kernel_support, wall_layers

__all__ = ["build", "paddle_design", "PaddleDesign", "automatic_damping_rate"]

SHORT_DAMPING_ZONE = 0.65
"""Damping zones shorter than this many wavelengths are warned about: measured reflection (dx = 10 mm,
h = 0.24 m, automatic strength) 1.1 % at one wavelength, 4.9 % at 0.67 λ, 13 % at 0.5 λ, 27 % at 0.33 λ."""
DAMPING_TARGET = 0.01
"""Automatic sponge strength: the round-trip amplitude decay through the zone predicted by
exp(-sigma_max L_d / (3 c_g)) (velocity relaxation removes energy at rate sigma, amplitude at sigma/2,
integrated over the quadratic profile there and back) is set to this factor."""


class PaddleDesign:
    """The linear design of a paddle wavemaker (SI units).

    paddle "piston" or "flap"; depth h (m); k (rad/m), omega (rad/s), wavelength (m), period (s);
    hinge_height (m above the bottom, flap only); height_to_stroke: Biésel's H/S; stroke S (m, peak to
    peak at the still-water level); amplitude: the far-field amplitude H/2 = (H/S) S/2 of that stroke (m);
    group_speed c_g (m/s).
    """

    def __init__(self, paddle, depth, k, omega, hinge_height, height_to_stroke, stroke):
        self.paddle = paddle
        self.depth = float(depth)
        self.k = float(k)
        self.omega = float(omega)
        self.hinge_height = float(hinge_height)
        self.height_to_stroke = float(height_to_stroke)
        self.stroke = float(stroke)
        self.amplitude = 0.5 * self.height_to_stroke * self.stroke
        kh = self.k * self.depth
        self.group_speed = 0.5 * (self.omega / self.k) * (1.0 + 2.0 * kh / math.sinh(2.0 * kh))

    @property
    def wavelength(self) -> float:
        """λ = 2π/k (m)."""
        return 2 * math.pi / self.k

    @property
    def period(self) -> float:
        """T = 2π/ω (s)."""
        return 2 * math.pi / self.omega

    def near_field(self, x, n_modes=None) -> np.ndarray:
        """Complex surface amplitude (m) at distances ``x`` (m, >= 0) for the paddle's drive
        X = (S/2) sin ωt (the motions' phase), in the project convention η = Re(η(x) e^{-iωt})."""
        from fsiwave.theory import paddle_near_field

        hinge = self.hinge_height / self.depth if self.paddle == "flap" else 0.0
        # paddle_near_field assumes X = (S/2) cos ωt; sin ωt = Re(i e^{-iωt}) multiplies every amplitude by i.
        return 1j * np.asarray(paddle_near_field(x, self.depth, self.omega, self.stroke, self.paddle, hinge,
                                                 n_modes=n_modes, g=GRAVITY))


def paddle_design(paddle: str, depth: float, wavelength: float, amplitude: float = 0.0, stroke: float = 0.0,
                  hinge_height: float = 0.0) -> PaddleDesign:
    """Design a piston/flap paddle for a free wave of ``wavelength`` (m) in ``depth`` (m): frequency from
    the finite-depth dispersion, Biésel's H/S, and the stroke S = 2 ``amplitude`` / (H/S) (m), or the given
    ``stroke`` (m, > 0) whose wave amplitude then follows. ``hinge_height`` (m above the bottom) for a flap.
    Raises ConfigError (naming the config key) for a stroke larger than the depth, a wave above the
    breaking limit H/λ > 0.14 tanh kh, or a hinge outside [0, depth)."""
    from fsiwave.theory import dispersion_omega, flap_height_to_stroke, piston_height_to_stroke

    if paddle not in ("piston", "flap"):
        raise ConfigError(f"paddle.type: must be 'piston' or 'flap', got {paddle!r}")
    k = 2 * math.pi / wavelength
    kh = k * depth
    omega = float(dispersion_omega(k, depth))
    if paddle == "flap":
        if hinge_height < 0:
            raise ConfigError(f"paddle.hinge_height: a hinge below the bottom ({hinge_height:g} m) is outside the "
                              "Biésel flap theory used here; use 0 <= hinge_height < tank.depth")
        if hinge_height >= depth:
            raise ConfigError(f"paddle.hinge_height: the hinge must lie below the still-water level "
                              f"(< tank.depth = {depth:g} m), got {hinge_height:g}")
        ratio = float(flap_height_to_stroke(kh, hinge_height / depth))
    else:
        ratio = float(piston_height_to_stroke(kh))
    limit = BREAKING_STEEPNESS * math.tanh(kh)
    if stroke > 0:
        wave_height = ratio * stroke
        if wave_height / wavelength > limit:
            raise ConfigError(f"paddle.stroke: a stroke of {stroke:g} m makes a wave of height H = {wave_height:.4g} m, "
                              f"H/λ = {wave_height / wavelength:.4g} above the breaking limit 0.14 tanh(kh) = {limit:.4g}")
        key = "paddle.stroke"
    elif amplitude == 0:
        key = "wave.amplitude"  # still water: the paddle stays at rest
    else:
        if not amplitude > 0:
            raise ConfigError(f"wave.amplitude: must be >= 0, got {amplitude:g}")
        if 2 * amplitude / wavelength > limit:
            raise ConfigError(f"wave.amplitude: wave height H/λ = {2 * amplitude / wavelength:.4g} exceeds the "
                              f"breaking limit 0.14 tanh(kh) = {limit:.4g}")
        stroke = 2 * amplitude / ratio
        key = "wave.amplitude"
    if stroke > depth:
        raise ConfigError(f"{key}: the paddle stroke S = {stroke:.4g} m exceeds the depth {depth:g} m "
                          f"(H/S = {ratio:.4g} at kh = {kh:.4g}); ask for a smaller wave or a deeper tank")
    return PaddleDesign(paddle, depth, k, omega, hinge_height if paddle == "flap" else 0.0, ratio, stroke)


def automatic_damping_rate(group_speed: float, length: float) -> float:
    """End rate sigma_max (1/s) of a quadratic sponge of ``length`` (m) for waves of group speed
    ``group_speed`` (m/s): the rate whose predicted round-trip amplitude decay exp(-sigma_max L / (3 c_g))
    equals :data:`DAMPING_TARGET`."""
    if not (group_speed > 0 and length > 0):
        raise ValueError(f"group_speed and length: must be > 0, got {group_speed} m/s and {length} m")
    return 3.0 * group_speed * math.log(1.0 / DAMPING_TARGET) / length


def _lattice(x0: float, nx: int, y0: float, ny: int, dx: float) -> np.ndarray:
    """Cell-centred lattice points (nx·ny, 2): x0 + (i + ½)dx, y0 + (j + ½)dx."""
    xs = x0 + (np.arange(nx) + 0.5) * dx
    ys = y0 + (np.arange(ny) + 0.5) * dx
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    return np.stack([gx.ravel(), gy.ravel()], axis=1)


def _boundary(pos: np.ndarray, kind: int, group: int, normal, dx: float) -> Particles:
    """Boundary particles at ``pos`` (n, 2) m: the density and mass dx² of water, the given kind, group and normal."""
    n = pos.shape[0]
    normals = np.zeros((n, 2))
    normals[:] = normal
    return Particles(pos=pos, vel=np.zeros((n, 2)), rho=np.full(n, WATER_DENSITY), pressure=np.zeros(n),
                     mass=np.full(n, WATER_DENSITY * dx * dx), kind=np.full(n, kind, dtype=np.int32),
                     normal=normals, group=np.full(n, group, dtype=np.int32))


def build(config: Config) -> Scene:
    """Assemble the paddle tank of a validated config: particles, solver parameters, paddle motion,
    absorber and the Biésel design (``Scene.theory`` is the :class:`PaddleDesign`)."""
    from fsiwave.theory import sph_effective_viscosity

    tank, wave, sph, pad, beach = config.tank, config.wave, config.sph, config.paddle, config.beach
    if tank.dim != 2:
        raise ConfigError(f"tank.dim: the paddle tank is two-dimensional in this version, got {tank.dim}")
    h, dx = tank.depth, sph.dx
    design = paddle_design(pad.type, h, wave.wavelength, wave.amplitude, pad.stroke, pad.hinge_height)
    omega, period, stroke = design.omega, design.period, design.stroke
    support = kernel_support(sph.h_factor, dx)
    layers = wall_layers(sph.h_factor)
    plate_layers = max(pad.thickness_layers, layers)

    n_fluid_x = int(math.floor(tank.length / dx + 1e-9))
    length_f = n_fluid_x * dx
    absorber = beach.length if beach.length > 0 else wave.wavelength
    if absorber >= length_f:
        raise ConfigError(f"beach.length: the absorber ({absorber:g} m) must be shorter than the tank "
                          f"({length_f:g} m)")

    # The paddle face moves ±S/2 and the piston's water follows it; the crest near a paddle runs up higher
    # than in the far field, so the walls reach 3 amplitudes plus a kernel support above the still level.
    amplitude = design.amplitude
    u_max = 0.5 * stroke * omega + amplitude * omega
    c0 = sph.c0 if sph.c0 > 0 else sound_speed(h, u_max, GRAVITY)
    top = 3.0 * amplitude + 2.0 * support
    n_rows = int(math.ceil((h + top) / dx))
    y_top = -h + n_rows * dx

    fluid = fluid_block((0.0, -h), (length_f, 0.0), dx, WATER_DENSITY, GRAVITY, 0.0, c0, eos="tait", gamma=TAIT_GAMMA)
    blocks = []

    # Paddle plate behind the face x = 0.
    plate = _lattice(-plate_layers * dx, plate_layers, -h, n_rows, dx)
    hinge_y = -h + design.hinge_height
    if pad.type == "flap" and design.hinge_height > 0:
        below = plate[:, 1] < hinge_y
        blocks.append(_boundary(plate[below], WALL, -1, (1.0, 0.0), dx))
        plate = plate[~below]
    paddle_block = _boundary(plate, MOVING, 0, (1.0, 0.0), dx)

    # Bottom under the whole fluid, behind the paddle's rearmost face position by a kernel support, and
    # under the end wall.
    back = int(math.ceil(0.5 * stroke / dx)) + plate_layers + layers
    bottom = _lattice(-back * dx, back + n_fluid_x + layers, -h - layers * dx, layers, dx)
    blocks.append(_boundary(bottom, WALL, -1, (0.0, 1.0), dx))
    end_wall = _lattice(length_f, layers, -h, n_rows, dx)
    blocks.append(_boundary(end_wall, WALL, -1, (-1.0, 0.0), dx))

    driven_extra = []
    info_beach = {}
    if beach.type == "slope":
        toe = length_f - absorber
        slope = beach.slope
        cos_phi = 1.0 / math.sqrt(1.0 + slope * slope)

        def normal_height(p):
            return (p[:, 1] - (-h + slope * (p[:, 0] - toe))) * cos_phi

        # Fluid above the beach only; lattice points within 0.4 dx of the plane are left empty so that no
        # fluid particle starts closer than about half a spacing to a beach particle.
        d_fluid = normal_height(fluid.pos)
        keep = (fluid.pos[:, 0] < toe) | (d_fluid > 0.4 * dx)
        fluid = Particles(pos=fluid.pos[keep], vel=fluid.vel[keep], rho=fluid.rho[keep],
                          pressure=fluid.pressure[keep], mass=fluid.mass[keep], kind=fluid.kind[keep])
        n_cols = n_fluid_x - int(math.floor(toe / dx + 1e-9))
        beach_pts = _lattice(length_f - n_cols * dx, n_cols, -h, n_rows, dx)
        d_beach = normal_height(beach_pts)
        in_beach = (beach_pts[:, 0] > toe) & (d_beach <= 0.0) & (d_beach > -layers * dx)
        normal = (-slope * cos_phi, cos_phi)
        blocks.append(_boundary(beach_pts[in_beach], WALL, -1, normal, dx))
        crest = -h + slope * (length_f - toe)
        info_beach = {"beach_toe_x": toe, "beach_slope": slope, "beach_top_y": crest}
    else:
        x_start = length_f - absorber
        if absorber < SHORT_DAMPING_ZONE * wave.wavelength:
            warnings.warn(f"beach.length: the damping zone of {absorber:g} m is {absorber / wave.wavelength:.2f} "
                          f"of the wavelength; under {SHORT_DAMPING_ZONE:g} λ it reflects more than about 5 % "
                          f"(13 % at 0.5 λ); one wavelength (beach.length = 0) reflects about 1–2 %", stacklevel=2)
        sigma_max = beach.strength if beach.strength > 0 else automatic_damping_rate(design.group_speed, absorber)
        driven_extra.append(DampingZone(x_start=x_start, length=absorber, sigma_max=sigma_max, dim=2))
        info_beach = {"damping_x_start": x_start, "damping_length": absorber, "damping_sigma_max": sigma_max}

    particles = Particles.concatenate([fluid, paddle_block] + blocks)
    paddle_indices = np.flatnonzero((particles.kind == MOVING) & (particles.group == 0))
    ramp = Ramp(wave.ramp_periods * period)
    ref = particles.pos[paddle_indices].copy()
    if pad.type == "piston":
        motion = PistonPaddle(indices=paddle_indices, reference_pos=ref, stroke=stroke, omega=omega, ramp=ramp)
    else:
        motion = FlapPaddle(indices=paddle_indices, reference_pos=ref, stroke=stroke, omega=omega, hinge_x=0.0,
                            hinge_y=hinge_y, ramp=ramp)

    x_min = -back * dx - support
    x_max = length_f + layers * dx + support
    # A flap's top swings by (y_top - hinge)/(0 - hinge) times the stroke at the surface.
    swing = 0.5 * stroke * (y_top - hinge_y) / (0.0 - hinge_y) if pad.type == "flap" else 0.5 * stroke
    x_min = min(x_min, -plate_layers * dx - swing - support)
    y_min = -h - layers * dx - support
    try:
        params = SPHParams(dim=2, dx=dx, h_factor=sph.h_factor, kernel=sph.kernel, rho0=WATER_DENSITY, c0=c0, eos="tait",
                           gamma=TAIT_GAMMA, alpha=sph.alpha, nu=sph.nu, delta=sph.delta,
                           shifting=sph.shifting, gravity=(0.0, -GRAVITY),
                           cfl=sph.cfl, domain_min=(x_min, y_min), domain_max=(x_max, y_top + 4 * support),
                           periodic=(False, False), slip="free-slip", threads=sph.threads or None)
    except ValueError as exc:
        raise ConfigError(f"sph: {exc}") from None
    settle_info = {}
    if sph.settle:
        particles, settle_info = settled_start(particles, params, h)

    # Gauges need water above them at all times: not within the paddle's excursion, not over the
    # shallow end of a beach.
    x_first = 0.5 * stroke + 2 * dx
    x_last = length_f - layers * dx
    if beach.type == "slope":
        x_last = min(x_last, length_f - absorber + (h - 3 * amplitude - 2 * support) / beach.slope)
    probes_x = np.asarray(config.output.probes_x, dtype=float)
    for i, x in enumerate(probes_x):
        if not x_first <= x <= x_last:
            raise ConfigError(f"output.probes_x[{i}]: a gauge at x = {x:g} m must lie in the water at all times, "
                              f"between {x_first:.4g} m (the paddle's excursion S/2 plus 2 dx) and {x_last:.4g} m")
    if probes_x.size == 0:
        step = wave.wavelength / 10.0
        probes_x = np.arange(math.ceil(x_first / step) * step, x_last + 1e-9, step)
    nu = sph_effective_viscosity(sph.alpha, sph.h_factor * dx, c0, 2) + sph.nu
    level_end = length_f - absorber
    n_level = max(8, int(round((level_end - x_first) / (2 * dx))))
    info = {
        "scene": "paddle", "paddle": pad.type, "stroke": stroke, "height_to_stroke": design.height_to_stroke,
        "kh": design.k * h, "k": design.k, "hinge_height": design.hinge_height, "c0": c0,
        "nu_effective": float(nu), "group_speed": design.group_speed, "absorber": beach.type,
        "absorber_length": absorber, "tank_length_fluid": length_f, "wall_layers": layers,
        "paddle_layers": plate_layers, "n_fluid": int(np.count_nonzero(particles.kind == FLUID)),
        "n_paddle": int(paddle_indices.size),
        # Linear spatial decay rate of a free wave's amplitude by the scheme's viscosity, 2 ν k² / c_g (1/m).
        "viscous_decay_rate": float(2 * nu * design.k ** 2 / design.group_speed),
    }
    info.update(info_beach)
    info.update(settle_info)
    return Scene(config=config, particles=particles, params=params, driven=(motion, *driven_extra), omega=omega,
                 period=period, t_end=config.run.periods * period, probes_x=probes_x,
                 target_amplitude=wave.amplitude if pad.stroke == 0 else amplitude, theory_amplitude=amplitude,
                 theory=design, probe_z=None, still_level=0.0,
                 level_x=x_first + (np.arange(n_level) + 0.5) * (level_end - x_first) / n_level,
                 bottom_y=-h - layers * dx, info=info)
