"""The 2D paddle tank of the paddle studies: its TOML text, a depth of whole spacings, and one run in memory.

:func:`paddle_tank_toml` writes only the keys a study sets; every other setting (smoothing length,
artificial viscosity, ramp, absorber strength, threads, ...) stays at the library's default, so that a
study measures the defaults unless it names what it varies.
"""

from __future__ import annotations

import math
import time

__all__ = ["paddle_tank_toml", "whole_spacing_depth", "run_in_memory"]


def _toml_number(value) -> str:
    return repr(float(value))


def paddle_tank_toml(paddle: str = "piston", depth: float = 0.24, wavelength: float = 1.0, amplitude: float = 0.02,
                     length: float = 3.0, probes=(), periods: float = 7.0, fit: float = 2.0, dx: float | None = None,
                     ramp: float | None = None, beach: str | None = None, beach_length: float | None = None,
                     slope: float | None = None, strength: float | None = None, hinge: float | None = None,
                     h_factor: float | None = None, settle: bool | None = None) -> str:
    """TOML text of a 2D paddle tank (SI units; see docs/paddle.md for the keys): ``paddle`` (piston or
    flap) at x = 0 making a wave of ``wavelength`` and ``amplitude`` (m) in water ``depth`` (m) deep, fluid
    ``length`` (m) long, gauges at ``probes`` (m), ``periods`` run, the amplitude fitted over the last
    ``fit`` periods. Each argument left None keeps the library's default: ``dx`` (m; derived from the
    scene), ``ramp`` (periods), ``beach`` (damping or slope), ``beach_length`` (m), ``slope``,
    ``strength`` (1/s), ``hinge`` (m above the bottom), ``h_factor`` (h / dx) and ``settle``."""
    sph = {"dx": dx, "h_factor": h_factor}
    lines = ["[tank]", 'kind = "paddle"', "dim = 2", f"depth = {_toml_number(depth)}", f"length = {_toml_number(length)}",
             "[wave]", f"wavelength = {_toml_number(wavelength)}", f"amplitude = {_toml_number(amplitude)}"]
    if ramp is not None:
        lines.append(f"ramp_periods = {_toml_number(ramp)}")
    lines.append("[sph]")
    lines += [f"{key} = {_toml_number(value)}" for key, value in sph.items() if value is not None]
    if settle is not None:
        lines.append(f"settle = {'true' if settle else 'false'}")
    lines += ["[paddle]", f'type = "{paddle}"']
    if hinge is not None:
        lines.append(f"hinge_height = {_toml_number(hinge)}")
    lines.append("[beach]")
    if beach is not None:
        lines.append(f'type = "{beach}"')
    lines += [f"{key} = {_toml_number(value)}" for key, value in
              (("length", beach_length), ("slope", slope), ("strength", strength)) if value is not None]
    lines += ["[run]", f"periods = {_toml_number(periods)}", "[output]",
              "probes_x = [" + ", ".join(f"{float(x):.6g}" for x in probes) + "]", f"fit_periods = {_toml_number(fit)}"]
    return "\n".join(lines) + "\n"


def whole_spacing_depth(kh: float, wavelength: float, dx: float) -> float:
    """The depth (m) nearest to kh / k (k = 2π / ``wavelength``, m) that is a whole number of spacings
    ``dx`` (m), and at least four of them."""
    return max(4, round(kh * wavelength / (2 * math.pi) / dx)) * dx


def run_in_memory(text: str):
    """Build and run the scene of TOML ``text`` without writing a run file; return (scene, result, wall s)."""
    from fsiwave.scenes import build_scene, load_config
    from fsiwave.simulation import Simulation

    scene = build_scene(load_config(text=text))
    start = time.perf_counter()
    result = Simulation(scene, write=False, progress=False).run()
    return scene, result, time.perf_counter() - start
