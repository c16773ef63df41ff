"""Forced heave and pitch of 2D box sections in still water: the SPH radiation force against bem2d.

The study itself is :func:`fsiwave.studies.radiation.forced_radiation` (added mass and damping against bem2d,
the damping the radiated wave carries, the vorticity at the bilges), at the library's defaults (a no-slip
bed, a free-slip hull, α = 0.002, h = 2 dx), at dx = 20 mm. Three motions:

- ``heave``: the 0.32 x 0.2 m box at draft 0.1 m heaving 5 mm at ω = 6.7 rad/s (ramp 1 period), 3 periods in
  a periodic tank 3 m long and 0.4 m deep;
- ``pitch``: the RAO box (0.3 x 0.16 m, draft 0.08 m, G 0.05 m above the keel, water 0.3 m deep) pitching
  0.03 rad about G at ω = 7.16 rad/s (its pitch resonance), 7 periods in a 6 m tank, fitted over periods 2-7;
- ``pitch_rounded``: the same box with its bilges rounded to half the draft (0.04 m), the reference being bem2d
  of the same rounded section: where the sharp box's excess pitch damping comes from.
"""

from __future__ import annotations

from typing import Iterator

import numpy as np

from fsiwave.scenes.config import tables_toml
from fsiwave.studies import runner

SECTION = {"beam": 0.32, "height": 0.2, "draft": 0.1, "depth": 0.4, "cog_above_keel": None, "bilge_radius": 0.0}
RAO_BOX = {"beam": 0.3, "height": 0.16, "draft": 0.08, "depth": 0.3, "cog_above_keel": 0.05, "bilge_radius": 0.0}
MOTIONS = {"heave": dict(omega=6.7, mode="heave", periods=3.0, length=3.0, section=SECTION),
           "pitch": dict(omega=7.16, mode="pitch", amplitude=0.03, periods=7.0, length=6.0, section=RAO_BOX),
           "pitch_rounded": dict(omega=7.16, mode="pitch", amplitude=0.03, periods=7.0, length=6.0,
                                 section={**RAO_BOX, "bilge_radius": 0.04})}


def radiation(name: str, dx: float, omega: float, mode: str, periods: float, length: float, section: dict,
              amplitude: float | None = None) -> dict:
    """Force the ``section`` in ``mode`` at ``omega`` (rad/s) for ``periods`` in a tank ``length`` m long at
    spacing ``dx`` (m): :func:`fsiwave.studies.radiation.forced_radiation`'s result, its errors against bem2d
    and its provenance."""
    from fsiwave.studies.radiation import forced_radiation

    result = forced_radiation(omega, mode=mode, amplitude=amplitude, periods=periods, length=length, dx=dx,
                              **section)
    tag = "33" if mode == "heave" else "55"
    # NaN (a radiated wave not yet past the gauges in a short run) as None: rows are plain JSON
    result = {k: None if isinstance(v, float) and not np.isfinite(v) else v for k, v in result.items()}
    wave = result[f"wave_B{tag}"]
    row = {"motion": name, **result, **section,
           f"A{tag}_error": result[f"sph_A{tag}"] / result[f"bem_A{tag}"] - 1,
           f"B{tag}_error": result[f"sph_B{tag}"] / result[f"bem_B{tag}"] - 1,
           f"wave_B{tag}_error": None if wave is None else wave / result[f"bem_B{tag}"] - 1}
    config = tables_toml(
        tank={"kind": "periodic still tank (body_tanks.still_tank)", "length": length, "depth": section["depth"]},
        body={"shape": "box", **{k: v for k, v in section.items() if k != "depth"}, "dofs": [mode]},
        motion={"mode": mode, "amplitude": result["amplitude"], "omega": omega, "ramp_periods": 1.0},
        run={"periods": periods},
        sph={k: result[k] for k in ("dx", "h_factor", "alpha", "delta", "shifting", "slip", "body_slip")})
    return runner.stamp(row, config)


def run(args) -> Iterator[dict]:
    """One row per motion and spacing (smoke: forced heave at 50 mm over 3 periods in a 1.5 m tank)."""
    if args.smoke:
        yield radiation("heave", 0.05, **{**MOTIONS["heave"], "length": 1.5})
        return
    for dx in args.dx or (0.02,):
        for name, motion in MOTIONS.items():
            yield radiation(name, dx, **motion)
