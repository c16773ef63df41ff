"""Scene configuration: one frozen dataclass per TOML section, loaded, overridden and validated in one place.

A TOML scene file maps onto :class:`Config` key for key::

    [tank]
    kind = "pedal"
    depth = 0.2

Every key has a default and a one-line description (the ``doc`` metadata of its field, also printed
by :func:`dump_toml`), so an empty file is a valid scene. Unknown sections or keys, values of the
wrong type, non-positive sizes, unknown enum values and inconsistent combinations are rejected with
a :class:`fsiwave.errors.ConfigError` whose message starts with the key, e.g.
``wave.wavelength: must be > 0, got -1``. ``--set section.key=value`` overrides (value parsed as
TOML) are applied after the file. :func:`dump_toml` writes the resolved configuration back as TOML
text; ``load_config(dump_toml(c)) == c`` for every valid ``c``. The list of every rule is in
``docs/tank.md``.

SI units throughout (m, s, kg).
"""

from __future__ import annotations

import dataclasses
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fsiwave.errors import ConfigError
from fsiwave.sph.params import SPHParams

__all__ = [
    "TankConfig", "WaveConfig", "SPHConfig", "RunConfig", "OutputConfig", "PaddleConfig", "BeachConfig",
    "BodyConfig", "SweepConfig", "Config", "load_config", "parse_toml", "apply_overrides", "parse_set",
    "config_from_dict", "config_to_dict", "dump_toml", "validate", "ConfigError",
    "BREAKING_STEEPNESS", "KERNELS", "DOF_NAMES", "DEFAULT_TANK_TOML",
]

BREAKING_STEEPNESS = 0.14
"""Miche's limit: a wave of height H breaks when H/λ > 0.14 tanh(kh)."""
KERNELS = ("wendland", "cubic")
"""Kernel names accepted in ``sph.kernel``."""
DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""Rigid-body degree-of-freedom names accepted in ``body.dofs`` and ``body.spring``."""

DEFAULT_TANK_TOML = """\
# Built-in default: a 2D pedal tank one wavelength long, h/λ = 0.1, deep-water orbit design.
[tank]
kind = "pedal"
dim = 2
depth = 0.2
length = 2.0

[wave]
wavelength = 2.0
amplitude = 0.02
mode = "deep-water"
ramp_periods = 2.0

[sph]
dx = 0.02

[run]
periods = 8.0

[output]
file = "run.h5"
probes_x = [0.25, 0.75, 1.25, 1.75]
fit_periods = 3.0
"""
"""The built-in scene of ``fsiwave tank`` without ``--config`` (about a minute on two cores)."""


def _key(default, doc, choices=None, kind=None):
    """A config field: default value, one-line description, allowed values, and element kind for lists."""
    metadata = {"doc": doc, "choices": choices, "kind": kind}
    if isinstance(default, (list, dict)):
        frozen = tuple(default) if isinstance(default, list) else tuple(sorted(default.items()))
        return field(default=frozen, metadata=metadata)
    return field(default=default, metadata=metadata)


@dataclass(frozen=True)
class TankConfig:
    """``[tank]``: the tank kind and its geometry (m)."""

    kind: str = _key("pedal", "tank kind: pedal (orbiting bottom, periodic) or paddle (piston/flap + beach)",
                     choices=("pedal", "paddle"))
    dim: int = _key(2, "space dimensions: 2 (x, y) or 3 (x, y, z)", choices=(2, 3))
    depth: float = _key(0.2, "still-water depth h (m)")
    length: float = _key(2.0, "tank length along x (m); a pedal tank holds an integer number of wavelengths")
    width: float = _key(0.0, "tank width along z (m); used only when dim = 3, where it must be > 0")
    sides: str = _key("periodic", "side boundaries across z in 3D: periodic or walls", choices=("periodic", "walls"))


@dataclass(frozen=True)
class WaveConfig:
    """``[wave]``: the target wave and the wavemaker drive."""

    wavelength: float = _key(2.0, "target wavelength λ (m)")
    amplitude: float = _key(0.02, "target surface amplitude a (m), half the wave height")
    omega_bar: float = _key(1.0, "forcing frequency ω/√(gk) (paper's ω̄); 0 = the frequency chosen by the design mode")
    mode: str = _key("deep-water", "pedal orbit design: deep-water (Airy orbit at y = -h) or free-wave "
                     "(orbit that gives the target amplitude in the linear pedal theory)",
                     choices=("deep-water", "free-wave"))
    bottom: str = _key("continuous", "pedal bottom: continuous (every wall particle on its own orbit) or "
                       "segments (rigid plates)", choices=("continuous", "segments"))
    segments: int = _key(8, "number of rigid bottom plates per wavelength when bottom = segments")
    bed_lattice: str = _key("fixed", "continuous bottom's particles: fixed (each keeps its mean x and moves "
                            "vertically; the horizontal orbital velocity is the wall's surface velocity) or "
                            "material (each moves on its orbit); segments always translate as rigid plates",
                            choices=("fixed", "material"))
    ramp_periods: float = _key(3.0, "duration of the smooth start-up ramp of the wavemaker (periods)")
    pedal_diameter: float = _key(0.0, "prescribed circular pedal orbit diameter (m); 0 = designed from the "
                                 "amplitude (else the theory predicts the amplitude)")
    start: str = _key("auto", "start: rest (still water, wavemaker ramped up over ramp_periods), steady (pedal "
                      "tank only: fluid and bottom already in the steady linear pedal wave, no ramp) or auto "
                      "(steady in a pedal tank, whose resonant response would otherwise take tens of periods "
                      "to build up; rest in a paddle tank)", choices=("auto", "rest", "steady"))


@dataclass(frozen=True)
class SPHConfig:
    """``[sph]``: discretisation and numerical parameters of the SPH solver."""

    dx: float = _key(0.0, "initial particle spacing (m); 0 = derived from the scene's wavelength, depth and draft "
                     "(fsiwave.scenes.resolution; the run summary says what was chosen)")
    h_factor: float = _key(SPHParams.h_factor, "smoothing length h / dx")
    kernel: str = _key(SPHParams.kernel, "smoothing kernel: wendland (C2) or cubic (B-spline)", choices=KERNELS)
    alpha: float = _key(SPHParams.alpha, "artificial viscosity coefficient α (acts like ν = α h c0 / 8 in 2D, /10 in 3D)")
    nu: float = _key(0.0, "laminar kinematic viscosity (m^2/s), added to the artificial one")
    delta: float = _key(SPHParams.delta, "density diffusion coefficient δ")
    settle: bool = _key(True, "start from the fluid settled into the scheme's own hydrostatic equilibrium (still "
                        "walls, computed once per tank and spacing and cached): still water then stays still")
    shifting: float = _key(SPHParams.shifting, "particle shifting coefficient (0 = off, 1 = the δ+-SPH shifting of Sun et al. 2017)")
    c0: float = _key(0.0, "numerical sound speed (m/s); 0 = automatic from depth and orbital velocity")
    cfl: float = _key(SPHParams.cfl, "time step = cfl · h / c0")
    threads: int = _key(0, "numba threads; 0 = all available cores")


@dataclass(frozen=True)
class RunConfig:
    """``[run]``: duration and checkpointing."""

    periods: float = _key(10.0, "simulated duration (wave periods)")
    checkpoint_every: float = _key(0.0, "write a checkpoint every this many wave periods of simulated time; 0 = never")
    checkpoint_file: str = _key("", "checkpoint path; empty = the output file with suffix .checkpoint.h5")
    restart: str = _key("", "resume from this checkpoint file; empty = start from rest")
    seed: int = _key(0, "random seed (for any randomised initial perturbation)")


@dataclass(frozen=True)
class OutputConfig:
    """``[output]``: the run file, probes and snapshots."""

    file: str = _key("run.h5", "run file (HDF5) written at the end of the run")
    probes_x: list = _key([0.5, 1.0, 1.5], "x positions of the surface-elevation probes (m)", kind=float)
    sample_dt: float = _key(0.0, "probe sampling interval (s); 0 = T/40")
    snapshot_every: float = _key(0.0, "particle snapshot interval (periods); 0 = only the final state")
    fit_periods: float = _key(3.0, "the steady amplitude is fitted over the last fit_periods periods")
    profile_x: float = _key(-1.0, "x of a vertical column of velocity probes (m); negative = no profile")
    profile_points: int = _key(20, "number of velocity probes in the column, from the bottom to the surface")


@dataclass(frozen=True)
class PaddleConfig:
    """``[paddle]``: the paddle wavemaker of a paddle tank (at x = 0)."""

    type: str = _key("flap", "paddle type: flap (hinged) or piston", choices=("flap", "piston"))
    hinge_height: float = _key(0.0, "flap hinge height above the bottom (m); negative = below the bottom")
    stroke: float = _key(0.0, "paddle stroke at the still-water level, peak to peak (m); 0 = from the transfer function")
    thickness_layers: int = _key(3, "particle layers of the paddle plate")


@dataclass(frozen=True)
class BeachConfig:
    """``[beach]``: the absorbing end of a paddle tank."""

    type: str = _key("damping", "absorber: damping (relaxation zone) or slope (sloping beach)",
                     choices=("damping", "slope"))
    slope: float = _key(0.1, "beach slope dy/dx (type = slope)")
    length: float = _key(0.0, "absorber length (m); 0 = one wavelength")
    strength: float = _key(0.0, "damping-zone relaxation rate at the far end (1/s); 0 = automatic")


@dataclass(frozen=True)
class BodyConfig:
    """``[body]``: an optional floating rigid body; none when ``mesh`` is empty."""

    mesh: str = _key("", "hull mesh file (STL/OBJ/...); empty = no body")
    mass: float = _key(0.0, "body mass (kg, per metre of breadth in 2D); 0 = displaced mass at the draft")
    draft: float = _key(0.0, "draft at equilibrium (m)")
    cog: list = _key([], "centre of gravity in body coordinates (m); empty = from the mesh", kind=float)
    x: float = _key(0.0, "mean x position of the body in the tank (m)")
    dofs: list = _key(["heave", "pitch"], "free degrees of freedom", kind=str)
    spring: dict = _key({}, "linear spring stiffness per dof (N/m or N·m/rad), e.g. {surge = 50.0}", kind=float)
    release: float = _key(0.0, "time (s) the body is held at its initial pose before it moves freely "
                          "(the fluid settles around it first)")
    settle: float = _key(0.0, "while the body is held (body.release), every fluid velocity decays at this rate "
                         "(1/s): the fluid carved around the hull settles without pressure pulses; 0 = off")
    heave_offset: float = _key(0.0, "start the body this far above (negative: below) its equilibrium (m), "
                               "e.g. for a heave decay test; the fluid is carved around the offset hull")
    slip: str = _key("free-slip", "wall condition on the hull: free-slip (the inviscid hull of potential flow, "
                     "which the RAO validations use), no-slip, or tank (the tank walls' own: no-slip in a pedal tank, "
                     "free-slip in a paddle tank)", choices=("tank", "no-slip", "free-slip"))
    sampling: str = _key("lattice", "3D hull particles: lattice (Cartesian nodes of spacing dx inside the hull, "
                         "volume dx^3 each) or surface (layers under a dart-thrown surface sample)",
                         choices=("lattice", "surface"))

    @property
    def spring_stiffness(self) -> dict:
        """``spring`` as a ``{dof: stiffness}`` dict (stored as sorted pairs so the config stays hashable)."""
        return dict(self.spring)


@dataclass(frozen=True)
class SweepConfig:
    """``[sweep]``: a series of runs over wave periods or wavelengths (RAO curves)."""

    periods: list = _key([], "wave periods to sweep (s)", kind=float)
    wavelengths: list = _key([], "wavelengths to sweep (m)", kind=float)
    method: str = _key("pedal", "wavemaker of the sweep runs: pedal, paddle or both", choices=("pedal", "paddle", "both"))
    steepness: float = _key(0.0075, "wave steepness H/λ of every sweep run (the default, ka = 0.024, keeps the "
                            "motions in the linear range that the RAO references assume)")
    run_periods: float = _key(24.0, "pedal points: simulated duration (wave periods); a lightly damped pitch "
                              "resonance is still ringing after 12 (paddle points: set by the re-reflection time)")
    fit_periods: float = _key(12.0, "pedal points: the RAO is fitted over the last fit_periods periods")
    calibrate: bool = _key(False, "pedal points: run the body-free tank twice, the second time with the wave "
                                  "amplitude scaled by target / measured at the body, so the incident wave meets "
                                  "its target (a wavemaker calibrated on its own measured wave)")
    relaxation_gap: float = _key(0.5, "pedal points: free water between each end of the hull and the relaxation "
                                      "zone, in wavelengths")


@dataclass(frozen=True)
class Config:
    """A whole scene: one attribute per TOML section."""

    tank: TankConfig = field(default_factory=TankConfig)
    wave: WaveConfig = field(default_factory=WaveConfig)
    sph: SPHConfig = field(default_factory=SPHConfig)
    run: RunConfig = field(default_factory=RunConfig)
    output: OutputConfig = field(default_factory=OutputConfig)
    paddle: PaddleConfig = field(default_factory=PaddleConfig)
    beach: BeachConfig = field(default_factory=BeachConfig)
    body: BodyConfig = field(default_factory=BodyConfig)
    sweep: SweepConfig = field(default_factory=SweepConfig)

    def replace(self, **sections) -> "Config":
        """A copy with whole sections replaced and re-validated (``cfg.replace(sph=...)``)."""
        return validate(dataclasses.replace(self, **sections))

    def with_values(self, values: dict) -> "Config":
        """A copy with ``{"section.key": value}`` overrides applied and re-validated."""
        return apply_overrides(self, [f"{k}={_toml_value(v)}" for k, v in values.items()])

    @property
    def still(self) -> bool:
        """Still water: no wave amplitude and no prescribed pedal orbit (the wavemaker stays at rest)."""
        return self.wave.amplitude == 0.0 and self.wave.pedal_diameter == 0.0

    @property
    def start(self) -> str:
        """The start the scene uses: ``wave.start``, with auto resolved (steady in a pedal tank, rest in a
        paddle tank); still water starts at rest."""
        if self.still:
            return "rest"
        if self.wave.start == "auto":
            return "steady" if self.tank.kind == "pedal" else "rest"
        return self.wave.start

    @property
    def wave_number(self) -> float:
        """k = 2π/λ (rad/m)."""
        return 2 * math.pi / self.wave.wavelength


SECTIONS = {f.name: f.default_factory for f in dataclasses.fields(Config)}


# ----------------------------------------------------------------------------------------------- parsing

def parse_toml(text: str) -> dict:
    """Parse TOML text into a dict, turning syntax errors into ConfigError."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"invalid TOML: {exc}") from None


def _coerce(section: str, key: str, f: dataclasses.Field, value):
    """Check the type of one raw TOML value and convert it to the field's stored form."""
    name = f"{section}.{key}"
    default = f.default
    kind = f.metadata.get("kind")
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ConfigError(f"{name}: expected true or false, got {value!r}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{name}: expected an integer, got {value!r}")
        return value
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{name}: expected a number, got {value!r}")
        value = float(value)
        if not math.isfinite(value):
            raise ConfigError(f"{name}: must be finite, got {value}")
        return value
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ConfigError(f"{name}: expected a string, got {value!r}")
        return value
    if isinstance(default, tuple) and f.type == "dict":
        if not isinstance(value, dict):
            raise ConfigError(f"{name}: expected a table such as {{heave = 100.0}}, got {value!r}")
        items = []
        for sub, v in value.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ConfigError(f"{name}.{sub}: expected a number, got {v!r}")
            items.append((str(sub), float(v)))
        return tuple(sorted(items))
    if isinstance(default, tuple):
        if not isinstance(value, list):
            raise ConfigError(f"{name}: expected a list, got {value!r}")
        out = []
        for i, v in enumerate(value):
            if kind is float:
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
                    raise ConfigError(f"{name}[{i}]: expected a finite number, got {v!r}")
                out.append(float(v))
            else:
                if not isinstance(v, str):
                    raise ConfigError(f"{name}[{i}]: expected a string, got {v!r}")
                out.append(v)
        return tuple(out)
    raise TypeError(f"unsupported config field type for {name}")  # programming error, not user input


def config_from_dict(data: dict, base: Config | None = None, validate_result: bool = True) -> Config:
    """Build a Config from a parsed TOML dict (sections of keys) on top of ``base`` (default: defaults).

    Unknown sections and keys raise ConfigError naming them; each value is type-checked; the result
    is validated with :func:`validate` unless ``validate_result`` is False.
    """
    base = base or Config()
    if not isinstance(data, dict):
        raise ConfigError(f"expected a table of sections, got {data!r}")
    sections = {}
    for section, values in data.items():
        if section not in SECTIONS:
            raise ConfigError(f"{section}: unknown section (known: {', '.join(SECTIONS)})")
        if not isinstance(values, dict):
            raise ConfigError(f"{section}: expected a [{section}] table, got {values!r}")
        current = getattr(base, section)
        fields = {f.name: f for f in dataclasses.fields(current)}
        changes = {}
        for key, value in values.items():
            if key not in fields:
                raise ConfigError(f"{section}.{key}: unknown key (known: {', '.join(fields)})")
            changes[key] = _coerce(section, key, fields[key], value)
        sections[section] = dataclasses.replace(current, **changes)
    config = dataclasses.replace(base, **sections)
    return validate(config) if validate_result else config


_SET_PATTERN = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\.([A-Za-z_][A-Za-z0-9_]*)\s*=(.*)$", re.S)
_BARE_WORD = re.compile(r"^[A-Za-z_][A-Za-z0-9_\-]*$")


def parse_set(assignment: str) -> tuple[str, str, object]:
    """Split one ``section.key=value`` override into (section, key, value); value parsed as TOML.

    A bare word that is not valid TOML (``tank.kind=paddle``) is taken as a string for convenience;
    anything else that does not parse (missing ``=``, no section, malformed value) raises ConfigError.
    """
    match = _SET_PATTERN.match(assignment)
    if not match:
        raise ConfigError(f"--set {assignment!r}: expected section.key=value, e.g. wave.amplitude=0.01")
    section, key, text = match.group(1), match.group(2), match.group(3).strip()
    if not text:
        raise ConfigError(f"--set {assignment!r}: missing value after '='")
    try:
        value = tomllib.loads(f"value = {text}")["value"]
    except tomllib.TOMLDecodeError:
        if _BARE_WORD.match(text) and text not in ("true", "false", "inf", "nan"):
            value = text
        else:
            raise ConfigError(f"--set {section}.{key}: cannot parse value {text!r} as TOML") from None
    return section, key, value


def apply_overrides(config: Config, assignments, validate_result: bool = True) -> Config:
    """Apply ``section.key=value`` overrides in order on top of ``config``; the result is validated
    unless ``validate_result`` is False."""
    data: dict = {}
    for assignment in assignments or ():
        section, key, value = parse_set(assignment)
        data.setdefault(section, {})[key] = value
    return config_from_dict(data, base=config, validate_result=validate_result)


def load_config(source: str | Path | None = None, overrides=(), text: str | None = None,
                sweep_base: bool = False) -> Config:
    """Load a scene from a TOML file path (or TOML ``text``), apply ``--set`` overrides, validate.

    ``source`` None and ``text`` None give the defaults. ``sweep_base``: the file is the base of an RAO
    sweep, validated with :func:`validate`'s ``sweep_base`` (the keys every point sets are checked on each
    point instead). A relative ``body.mesh`` in a file is taken relative to the file's folder (one given by
    ``--set`` stays relative to the working directory). Raises ConfigError for a missing file, invalid TOML,
    unknown keys or bad values.
    """
    if text is None and source is not None:
        path = Path(source)
        try:
            text = path.read_text()
        except FileNotFoundError:
            raise ConfigError(f"config file {str(path)!r} not found") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"config file {str(path)!r}: cannot be read ({exc})") from None
    data = parse_toml(text) if text else {}
    mesh = data.get("body", {}).get("mesh") if isinstance(data.get("body"), dict) else None
    if source is not None and isinstance(mesh, str) and mesh and not Path(mesh).is_absolute():
        # a scene file names its hull relative to itself, so that it runs from any working directory
        data["body"]["mesh"] = (Path(source).parent / mesh).as_posix()
    # Overrides apply to the file before validation so that a --set can repair a file's inconsistency.
    config = config_from_dict(data, validate_result=False)
    return validate(apply_overrides(config, overrides, validate_result=False), sweep_base=sweep_base)


# -------------------------------------------------------------------------------------------- validation

def _need(condition: bool, key: str, message: str):
    if not condition:
        raise ConfigError(f"{key}: {message}")


def _positive(config: Config, *keys: str):
    for key in keys:
        section, name = key.split(".")
        value = getattr(getattr(config, section), name)
        _need(value > 0, key, f"must be > 0, got {value:g}")


def _non_negative(config: Config, *keys: str):
    for key in keys:
        section, name = key.split(".")
        value = getattr(getattr(config, section), name)
        _need(value >= 0, key, f"must be >= 0, got {value:g}")


def _choices(config: Config):
    for section in SECTIONS:
        obj = getattr(config, section)
        for f in dataclasses.fields(obj):
            choices = f.metadata.get("choices")
            value = getattr(obj, f.name)
            if choices is not None and value not in choices:
                allowed = ", ".join(repr(c) for c in choices)
                raise ConfigError(f"{section}.{f.name}: must be one of {allowed}, got {value!r}")


def _with_spacing(config: Config, sweep_base: bool) -> Config:
    """``config`` with ``sph.dx`` derived from the scene where it is 0 (not given)."""
    if config.sph.dx != 0.0 or not (config.tank.depth > 0 and config.wave.wavelength > 0):
        return config  # a given spacing, or sizes that the checks below refuse by name
    from fsiwave.scenes.resolution import derived_spacing

    try:
        spacing = derived_spacing(config, sweep_base)
    except ValueError as exc:
        raise ConfigError(f"sph.dx: not given, and {exc}; give sph.dx") from None
    return dataclasses.replace(config, sph=dataclasses.replace(config.sph, dx=spacing.dx))


def validate(config: Config, sweep_base: bool = False) -> Config:
    """Check every value and every cross-key rule of a scene; return it unchanged or raise ConfigError.

    This is the one place where the rules live (they are listed in ``docs/tank.md``). A spacing not given
    (``sph.dx = 0``) is derived first (:func:`fsiwave.scenes.resolution.derived_spacing`): the config
    returned then holds it. ``sweep_base``:
    the scene is the base of an RAO sweep, whose every point sets its own tank kind and length, wave,
    body position, probes and run length (``fsiwave.rao.point.point_config``); the rules that tie
    those keys together are then left to each point's own validation, and the rest are checked here.
    """
    _choices(config)
    config = _with_spacing(config, sweep_base)
    tank, wave, sph, run, out = config.tank, config.wave, config.sph, config.run, config.output
    _positive(config, "tank.depth", "tank.length", "wave.wavelength", "wave.segments",
              "sph.dx", "sph.h_factor", "sph.cfl", "run.periods", "output.fit_periods",
              "output.profile_points", "beach.slope", "paddle.thickness_layers")
    _non_negative(config, "wave.amplitude", "tank.width", "wave.omega_bar", "wave.ramp_periods", "sph.alpha", "sph.nu",
                  "sph.delta", "sph.shifting", "sph.c0", "sph.threads", "run.checkpoint_every", "run.seed",
                  "output.sample_dt", "output.snapshot_every", "paddle.stroke", "wave.pedal_diameter", "beach.length",
                  "beach.strength", "body.mass", "body.draft", "body.release", "body.settle", "sweep.steepness",
                  "sweep.relaxation_gap")
    _need(sph.h_factor <= 3.0, "sph.h_factor", f"must be <= 3 (kernel support grows as h_factor^dim), got {sph.h_factor:g}")
    _need(sph.cfl <= 1.0, "sph.cfl", f"must be <= 1, got {sph.cfl:g}")
    _need(sph.delta <= 1.0, "sph.delta", f"must be <= 1, got {sph.delta:g}")
    _need(sph.alpha <= 1.0, "sph.alpha", f"must be <= 1, got {sph.alpha:g}")

    # Resolution: too few particles per wavelength or over the depth cannot carry a wave at all.
    _need(sweep_base or wave.wavelength >= 4 * sph.dx, "wave.wavelength",
          f"must be >= 4 sph.dx = {4 * sph.dx:g} m to be resolved, got {wave.wavelength:g}")
    _need(tank.depth >= 4 * sph.dx, "tank.depth", f"must be >= 4 sph.dx = {4 * sph.dx:g} m, got {tank.depth:g}")
    _need(tank.length >= 4 * sph.dx, "tank.length", f"must be >= 4 sph.dx = {4 * sph.dx:g} m, got {tank.length:g}")
    _need(sweep_base or wave.amplitude < tank.depth, "wave.amplitude",
          f"must be smaller than tank.depth = {tank.depth:g} m, got {wave.amplitude:g}")
    for key, size in (("tank.depth", tank.depth), ("tank.width", tank.width if tank.dim == 3 else 0.0)):
        n_dx = size / sph.dx
        _need(abs(n_dx - round(n_dx)) <= 1e-6 * max(1.0, n_dx), key,
              f"must be an integer number of spacings sph.dx (the particle lattice fills it exactly), "
              f"{key.split('.')[1]} / dx = {n_dx:.6g}")
    if tank.dim == 3:
        _need(tank.width >= 4 * sph.dx, "tank.width",
              f"must be >= 4 sph.dx = {4 * sph.dx:g} m when tank.dim = 3, got {tank.width:g}")

    # Breaking: linear design is meaningless above Miche's limit H/λ = 0.14 tanh(kh).
    k = 2 * math.pi / wave.wavelength
    limit = BREAKING_STEEPNESS * math.tanh(k * tank.depth)
    steepness = 2 * wave.amplitude / wave.wavelength
    _need(sweep_base or steepness <= limit, "wave.amplitude",
          f"wave height 2a/λ = {steepness:.4g} exceeds the breaking limit 0.14 tanh(kh) = {limit:.4g}")

    if tank.kind == "pedal" and not sweep_base:
        # Periodic tank: the bottom phase k x must be continuous across x = L.
        ratio = tank.length / wave.wavelength
        _need(ratio >= 1 - 1e-9 and abs(ratio - round(ratio)) <= 1e-6 * max(1.0, ratio), "tank.length",
              f"a pedal tank must hold an integer number of wavelengths: length / wavelength = {ratio:.6g}")
        n_dx = tank.length / sph.dx
        _need(abs(n_dx - round(n_dx)) <= 1e-6 * max(1.0, n_dx), "sph.dx",
              f"the periodic length {tank.length:g} m must be an integer number of spacings, "
              f"length / dx = {n_dx:.6g}")
        if wave.bottom == "segments":
            plate = wave.wavelength / wave.segments
            _need(plate >= 2 * sph.dx, "wave.segments",
                  f"plates of λ/segments = {plate:.4g} m must be at least 2 sph.dx = {2 * sph.dx:g} m long")
    if tank.kind == "pedal":
        _need(wave.pedal_diameter < tank.depth, "wave.pedal_diameter",
              f"must be smaller than tank.depth = {tank.depth:g} m, got {wave.pedal_diameter:g}")
    else:
        beach_length = config.beach.length or wave.wavelength
        _need(sweep_base or beach_length < tank.length, "beach.length",
              f"the absorber ({beach_length:g} m) must be shorter than tank.length = {tank.length:g} m")
        _need(config.paddle.hinge_height < tank.depth, "paddle.hinge_height",
              f"must be below the still-water level (< tank.depth = {tank.depth:g} m), got {config.paddle.hinge_height:g}")

    for i, x in enumerate(() if sweep_base else out.probes_x):
        _need(0.0 <= x <= tank.length, f"output.probes_x[{i}]",
              f"probe at x = {x:g} m is outside the tank [0, {tank.length:g}]")
    _need(sweep_base or out.profile_x < 0 or out.profile_x <= tank.length, "output.profile_x",
          f"column at x = {out.profile_x:g} m is outside the tank [0, {tank.length:g}]")
    _need(sweep_base or out.probes_x != () or out.profile_x >= 0 or tank.kind != "pedal", "output.probes_x",
          "at least one probe is needed to measure the wave")
    _need(sweep_base or wave.start != "steady" or tank.kind == "pedal", "wave.start",
          f"'steady' is only defined for the pedal tank, not tank.kind = {tank.kind!r}")
    # A steady pedal start has no ramp (the bottom starts on its orbit), so any window is after it.
    ramp_end = 0.0 if config.start == "steady" else wave.ramp_periods
    _need(sweep_base or run.periods - out.fit_periods >= ramp_end - 1e-9, "output.fit_periods",
          f"the fit window (last {out.fit_periods:g} periods) must start after the ramp "
          f"({wave.ramp_periods:g} periods) within run.periods = {run.periods:g}")
    _need(out.fit_periods >= 1, "output.fit_periods", f"must be >= 1 period, got {out.fit_periods:g}")
    _need(not out.file or out.file.endswith((".h5", ".hdf5")), "output.file",
          f"must end in .h5 or .hdf5, got {out.file!r}")
    _need(not run.restart or run.restart != out.file, "run.restart", "must differ from output.file")

    body = config.body
    for dof in body.dofs:
        _need(dof in DOF_NAMES, "body.dofs", f"unknown degree of freedom {dof!r} (known: {', '.join(DOF_NAMES)})")
    _need(len(set(body.dofs)) == len(body.dofs), "body.dofs", "lists a degree of freedom twice")
    for dof, stiffness in body.spring:
        _need(dof in DOF_NAMES, f"body.spring.{dof}", f"unknown degree of freedom (known: {', '.join(DOF_NAMES)})")
        _need(stiffness >= 0, f"body.spring.{dof}", f"must be >= 0, got {stiffness:g}")
    _need(len(body.cog) in (0, tank.dim), "body.cog",
          f"must be empty or hold tank.dim = {tank.dim} coordinates, got {len(body.cog)}")
    if body.mesh:
        _need(body.draft > 0, "body.draft", "must be > 0 when a body mesh is given")
        _need(sweep_base or 0.0 <= body.x <= tank.length, "body.x", f"body at x = {body.x:g} m is outside the tank [0, {tank.length:g}]")
        _need(abs(body.heave_offset) < tank.depth, "body.heave_offset",
              f"must be smaller than tank.depth = {tank.depth:g} m in size, got {body.heave_offset:g}")
        _need(body.settle == 0 or body.release > 0, "body.settle",
              "damps the fluid while the body is held: it needs body.release > 0")

    sweep = config.sweep
    for i, value in enumerate(sweep.periods):
        _need(value > 0, f"sweep.periods[{i}]", f"must be > 0, got {value:g}")
    for i, value in enumerate(sweep.wavelengths):
        _need(value > 0, f"sweep.wavelengths[{i}]", f"must be > 0, got {value:g}")
    _need(not (sweep.periods and sweep.wavelengths), "sweep.periods", "give sweep.periods or sweep.wavelengths, not both")
    _need(sweep.steepness <= BREAKING_STEEPNESS, "sweep.steepness",
          f"must be <= the deep-water breaking steepness {BREAKING_STEEPNESS}, got {sweep.steepness:g}")
    _need(sweep.run_periods > 0, "sweep.run_periods", f"must be > 0, got {sweep.run_periods:g}")
    _need(0 < sweep.fit_periods <= sweep.run_periods, "sweep.fit_periods",
          f"must be > 0 and <= sweep.run_periods = {sweep.run_periods:g}, got {sweep.fit_periods:g}")
    return config


# ------------------------------------------------------------------------------------------------ output

def config_to_dict(config: Config) -> dict:
    """The configuration as a dict of sections of plain TOML values (lists, tables, numbers, strings)."""
    out = {}
    for section in SECTIONS:
        obj = getattr(config, section)
        values = {}
        for f in dataclasses.fields(obj):
            value = getattr(obj, f.name)
            if f.type == "dict":
                value = dict(value)
            elif isinstance(value, tuple):
                value = list(value)
            values[f.name] = value
        out[section] = values
    return out


def _toml_value(value) -> str:
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        value = float(value)
        if not math.isfinite(value):
            return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
        return repr(value)  # shortest round-tripping representation
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {value!r} as TOML")


def tables_toml(**tables) -> str:
    """TOML text with one ``[name]`` table per keyword: a dict of key -> number, string, bool or
    list, or a dataclass instance (e.g. an :class:`~fsiwave.sph.SPHParams`), whose fields are written; keys
    whose value is None are left out (TOML has no null). What a study that builds no scene is stamped with."""
    lines = []
    for name, table in tables.items():
        if dataclasses.is_dataclass(table) and not isinstance(table, type):
            table = {f.name: getattr(table, f.name) for f in dataclasses.fields(table)}
        lines.append(f"[{name}]")
        lines += [f"{key} = {_toml_value(value)}" for key, value in table.items() if value is not None]
        lines.append("")
    return "\n".join(lines)


def dump_toml(config: Config, comments: bool = True) -> str:
    """The resolved configuration as TOML text, one commented line per key (round-trips exactly)."""
    lines = []
    for section, values in config_to_dict(config).items():
        obj = getattr(config, section)
        docs = {f.name: f.metadata.get("doc", "") for f in dataclasses.fields(obj)}
        lines.append(f"[{section}]")
        for key, value in values.items():
            line = f"{key} = {_toml_value(value)}"
            if comments and docs[key]:
                line = f"{line:<34} # {docs[key]}"
            lines.append(line)
        lines.append("")
    return "\n".join(lines)
