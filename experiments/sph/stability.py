"""Hard cases for the SPH tank, at the library's defaults: steep, breaking, resonant, very shallow and deep
pedal waves, a steep paddle wave, a 100-period pedal run, a body pitching in steep waves, and a box dropped
onto the water.

Each case runs to its end or stops with the solver's diagnosis (``SimulationError``: NaN, a particle out of
the domain); either way its row says whether every particle stayed inside the solver box, the fitted steady
amplitude against the target and the linear theory, the relative drift of the fluid volume Σm/ρ, the mean
surface level, and the energy budget (fluid energy gained against the work the moving walls did: the
difference is what the scheme dissipated). ``--hard NAME`` runs only the cases whose name contains NAME
(repeatable); each case has its own spacing (``--dx`` is ignored). The reduced sizes of ``tests/test_hard_cases.py`` check the same in the test suite.

Smoke: every case at twice the spacing (or the test's) for two periods (the slamming drop for 0.3 s), unsettled.
"""

from __future__ import annotations

import inspect
import math
from pathlib import Path

from fsiwave.scenes import load_config
from fsiwave.studies import runner
from fsiwave.studies.hard_cases import breaking_diameter, pedal_overrides, run_tank, slamming_drop
from fsiwave.scenes.config import tables_toml

BOX = Path(__file__).resolve().parent.parent / "hulls_rao" / "box_030.stl"


def _tank_cases(smoke: bool):
    """(name, note, overrides) of every hard case that is a tank scene, at full size or smoke size."""
    per = 2.0 if smoke else 8.0

    def pedal(depth, wavelength, steepness, dx, periods, ramp=2.0, fit=2.0, **extra):
        # smoke: short ramp and fit, unsettled; always the library's threads
        timing = dict(ramp=1.0, fit=1.0) if smoke else dict(ramp=ramp, fit=fit)
        extra = {"sph.threads": None, **({"sph.settle": "false"} if smoke else {}), **extra}
        return pedal_overrides(depth, wavelength, steepness, dx, periods, **timing, **extra)

    steep_dx = 0.05 if smoke else 0.025
    steep = pedal(0.5, 1.0, 0.10, steep_dx, per)
    body = [f'body.mesh="{BOX.as_posix()}"', "body.draft=0.08", "body.cog=[0.0, 0.05]", "body.x=0.5"]
    paddle = ['tank.kind="paddle"', "tank.depth=0.5", "tank.length=3.0", "wave.wavelength=1.0", "wave.amplitude=0.05",
              f"wave.ramp_periods={1.0 if smoke else 2.0}", f"sph.dx={0.1 if smoke else 0.025}", f"run.periods={per}",
              f"output.fit_periods={1.0 if smoke else 2.0}", "output.probes_x=[0.75, 1.0, 1.25]",
              'paddle.type="piston"'] + (["sph.settle=false"] if smoke else [])
    return [
        ("pedal steep H/λ=0.10", "deep-water design, h/λ = 0.5", steep),
        ("pedal steep H/λ=0.10, 24 periods",
         "as above, run three times longer: the deep-water response builds up over the viscous time 1/(2νk²)",
         pedal(0.5, 1.0, 0.10, steep_dx, per if smoke else 3 * per, fit=3.0)),
        ("pedal breaking", "prescribed circular orbit for which linear theory predicts H/λ = 0.18 > Miche 0.142",
         pedal(0.5, 1.0, 0.10, steep_dx, per, **{"wave.pedal_diameter": breaking_diameter(steep)})),
        ("pedal at resonance", "ω² = gk tanh kh, free-wave orbit design, h/λ = 0.1",
         pedal(0.1, 1.0, 0.02, 0.025, per, **{"wave.omega_bar": round(math.sqrt(math.tanh(2 * math.pi * 0.1)), 9),
                                               "wave.mode": '"free-wave"'})),
        ("pedal very shallow h/λ=0.025", "h = 0.05 m, λ = 2 m, a/h = 0.1",
         pedal(0.05, 2.0, 0.005, 0.0125, 1.5 if smoke else per)),
        ("pedal deep h/λ=0.5", "H/λ = 0.02", pedal(0.5, 1.0, 0.02, steep_dx, per)),
        ("pedal 100 periods", "coarse: h/dx = 4, λ/dx = 40", pedal(0.1, 1.0, 0.01, 0.025, per if smoke else 100.0, fit=3.0)),
        ("paddle steep H/λ=0.10", "piston, damping beach one wavelength long, h/λ = 0.5", paddle),
        ("body in steep waves", "box 0.3 m x draft 0.08 m, heave + pitch, h = 0.3 m, λ = 1 m, H/λ = 0.08",
         pedal(0.3, 1.0, 0.08, 0.025 if smoke else 0.02, per,
               **{"tank.length": 2.0, "output.probes_x": "[0.25, 1.25, 1.75]"}) + body),
    ]


def _slamming(smoke: bool) -> dict:
    """The slamming drop's stamped row (dx = 20 mm for 1 s; smoke 40 mm for 0.3 s)."""
    dx, t_end = (0.04, 0.3) if smoke else (0.02, 1.0)
    row = slamming_drop(dx=dx, t_end=t_end)
    # the drop builds its tank itself, not from a scene: its stamp is its arguments, defaults included
    given = {k: p.default for k, p in inspect.signature(slamming_drop).parameters.items()} | {"dx": dx, "t_end": t_end}
    config = tables_toml(case={"name": "slamming drop", "t_end": t_end},
                             tank={k: given[k] for k in ("length", "depth")},
                             body={k: given[k] for k in ("breadth", "height", "draft", "drop")}, sph={"dx": dx})
    return runner.stamp({**row, "dx": dx}, config)


def run(args):
    """Every hard case (or those named by ``--hard``), at full size (smoke: reduced, two periods)."""
    def wanted(name):
        return not args.hard or any(w in name for w in args.hard)

    for name, note, overrides in _tank_cases(args.smoke):
        if wanted(name):
            config = load_config(overrides=overrides)
            yield runner.stamp({**run_tank(name, overrides, note), "dx": config.sph.dx}, config)
    if wanted("slamming drop"):
        yield _slamming(args.smoke)
