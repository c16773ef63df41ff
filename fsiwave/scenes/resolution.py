"""The particle spacing a scene needs, when ``sph.dx`` is not given (``sph.dx = 0``).

The spacing is the largest that meets every rule below and divides the tank into whole spacings (the
depth, the width in 3D and a pedal tank's periodic length). Each rule is the resolution the convergence
studies of ``experiments/defaults/`` (``docs/measurements.md``) show the default scheme needs:

- a wave in a tank (``fsiwave tank``): :data:`PER_WAVELENGTH` spacings per wavelength, at which the pedal
  tank's amplitude is within 2.4 % of the viscous theory at h/λ = 0.1 and 0.15 (+1.3 % at 170 per λ,
  +2.4 % at 160), and :data:`PER_DEPTH` over the depth (+2.1 % at 12, h/λ = 0.1). The wave height needs no
  rule of its own there: at two spacings per wave height the amplitude is within 1.6 %.
- an RAO sweep: its incident wave is measured in the same tank, so only :data:`PER_WAVELENGTH_RAO` per
  shortest wavelength (the validated sweeps ran 45-100), :data:`PER_DEPTH` over the depth, and
- a floating body: :data:`PER_DRAFT` spacings over its draft (the rounded-bilge box's heave within 1.4 % at
  5.3, its pitch at resonance −12 %; a hull with three over its draft within 3.4 % in heave).

A user's ``sph.dx`` always wins; the run summary says which spacing was derived and why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

PER_WAVELENGTH = 160
"""Spacings per wavelength of a tank's wave (pedal amplitude within 2.4 % at h/λ = 0.1 and 0.15)."""
PER_WAVELENGTH_RAO = 40
"""Spacings per shortest wavelength of an RAO sweep (its incident wave is measured, not assumed)."""
PER_DEPTH = 12
"""Spacings over the still-water depth."""
PER_DRAFT = 5
"""Spacings over a floating body's draft."""
FINER_SEARCH = 4
"""How much finer than the rules' spacing the search for one that divides the tank may go."""


@dataclass(frozen=True)
class Spacing:
    """A derived spacing ``dx`` (m), the rule that set it (``rule``, text) and the error the studies measured
    at that resolution (``expected``, text)."""

    dx: float
    rule: str
    expected: str

    def describe(self) -> str:
        """One line for the run summary."""
        return f"derived from {self.rule}; expected {self.expected}"


def _shortest_wavelength(config, sweep_base: bool) -> float:
    """The shortest wavelength (m) the scene's wave or sweep holds."""
    sweep = config.sweep
    if not sweep_base or not (sweep.wavelengths or sweep.periods):
        return config.wave.wavelength
    lengths = list(sweep.wavelengths)
    if sweep.periods:
        from fsiwave.theory import dispersion_k

        lengths += [2 * math.pi / float(dispersion_k(2 * math.pi / T, config.tank.depth)) for T in sweep.periods]
    return min(lengths)


def _whole_spacings(config, dx_max: float, sweep_base: bool) -> float:
    """The largest spacing <= ``dx_max`` (m) that divides the depth, the 3D width and (pedal tank, not a sweep's
    base) the periodic length into whole spacings; raises ValueError if none is within FINER_SEARCH."""
    tank = config.tank
    sizes = [tank.depth] + ([tank.width] if tank.dim == 3 else [])
    if tank.kind == "pedal" and not sweep_base:
        sizes.append(tank.length)
    first = math.ceil(tank.depth / dx_max - 1e-9)
    for n in range(first, FINER_SEARCH * first + 1):
        dx = tank.depth / n
        if all(abs(size / dx - round(size / dx)) <= 1e-6 * max(1.0, size / dx) for size in sizes):
            return dx
    raise ValueError(f"no spacing between {dx_max / FINER_SEARCH:.4g} and {dx_max:.4g} m divides "
                     + ", ".join(f"{s:g}" for s in sizes) + " m into whole spacings")


def derived_spacing(config, sweep_base: bool = False) -> Spacing:
    """The spacing a scene (``sweep_base``: the base of an RAO sweep) needs by the module's rules (SI units)."""
    wavelength = _shortest_wavelength(config, sweep_base)
    per_wavelength = PER_WAVELENGTH_RAO if sweep_base else PER_WAVELENGTH
    limits = [(wavelength / per_wavelength, f"{per_wavelength} spacings per wavelength ({wavelength:g} m)"),
              (config.tank.depth / PER_DEPTH, f"{PER_DEPTH} over the depth")]
    if config.body.mesh and config.body.draft > 0:
        limits.append((config.body.draft / PER_DRAFT, f"{PER_DRAFT} over the draft ({config.body.draft:g} m)"))
    dx_max, rule = min(limits)
    dx = _whole_spacings(config, dx_max, sweep_base)
    if config.body.mesh and config.body.draft > 0:
        expected = ("heave within about 2 %, pitch near its resonance within about 12 % of potential flow "
                    "(experiments/defaults: rao, third)")
    elif config.tank.kind == "pedal":
        expected = "the pedal wave within 2.4 % of the viscous theory (experiments/defaults: pedal)"
    else:
        expected = ("the paddle wave within about 6 % of Biésel (experiments/defaults: piston; an error that a finer "
                    "spacing does not remove, docs/roadmap.md)")
    return Spacing(dx=dx, rule=rule, expected=expected)
