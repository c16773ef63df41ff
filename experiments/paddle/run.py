"""The paddle tank, validated: piston and flap against Biésel, absorbers, tow tank and a pedal tank beside it.

Piston and flap against Biésel, the near field, the efficiency curve, the absorbers' reflection, the
smoothing length, the paper's tow tank, and a pedal tank asked for the same wave.

Cases (one module each beside this file; their docstrings give the tanks):

- ``paddle_acceptance``: amplitude 1-2 λ from a piston and a flap against Biésel at kh = 0.7, 1.5, 3 (``--waves``).
- ``paddle_biesel``: kh ≈ 1.5 at ten particles per wave height, the near field (``paddle_near_field.png``).
- ``paddle_efficiency``: ε = H/S against h/λ at three depths (``paddle_efficiency.png``).
- ``paddle_reflection``: reflection of the damping zone and a 1:5 beach against the period (``--absorbers``,
  ``--wavelengths``).
- ``paddle_smoothing_length``: the amplitude along the tank at h = 1.3 and 2 dx (``--h-factors``).
- ``paddle_towtank``: the 520 m tow tank at three spacings, and the spacing of a 10 % loss over 6 λ.
- ``pedal_vs_paddle``: a pedal and a piston tank asked for the same wave.

Usage: ``python experiments/paddle/run.py CASE [CASE ...] | all [--smoke] [--out DIR] [--dx A,B]
[--paddle piston,flap] ...``; writes ``DIR/<case>.json`` (default ``results/`` beside this file;
``<case>_smoke.json`` in smoke mode), each row stamped with its provenance.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import paddle_acceptance
import paddle_biesel
import paddle_efficiency
import paddle_reflection
import paddle_smoothing_length
import paddle_towtank
import pedal_vs_paddle

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
CASES = {"paddle_acceptance": paddle_acceptance.run, "paddle_biesel": paddle_biesel.run,
         "paddle_efficiency": paddle_efficiency.run, "paddle_reflection": paddle_reflection.run,
         "paddle_smoothing_length": paddle_smoothing_length.run, "paddle_towtank": paddle_towtank.run,
         "pedal_vs_paddle": pedal_vs_paddle.run}
IDENTITY = ("paddle", "wave", "h_over_lambda", "absorber", "wavelength", "h_factor", "method", "fit", "dx")
"""What a result row is of, so that a rerun of it replaces it."""


def _names(choices):
    def parse(text: str) -> tuple:
        names = tuple(t for t in text.split(",") if t)
        bad = [n for n in names if n not in choices]
        if bad or not names:
            raise argparse.ArgumentTypeError(f"expected some of {','.join(choices)}, got {text!r}")
        return names
    return parse


parser = runner.parser(__doc__.split("\n")[0], CASES, HERE / "results")
parser.add_argument("--paddle", type=_names(("piston", "flap")), default=("piston", "flap"),
                    help="paddle_acceptance, paddle_biesel, paddle_efficiency: piston,flap")
parser.add_argument("--waves", type=_names(tuple(paddle_acceptance.WAVES)), default=tuple(paddle_acceptance.WAVES),
                    help=f"paddle_acceptance: some of {','.join(paddle_acceptance.WAVES)}")
parser.add_argument("--absorbers", type=_names(tuple(paddle_reflection.ABSORBERS)),
                    default=tuple(paddle_reflection.ABSORBERS),
                    help=f"paddle_reflection: some of {','.join(paddle_reflection.ABSORBERS)}")
parser.add_argument("--wavelengths", type=runner.numbers, default=paddle_reflection.WAVELENGTHS,
                    help="paddle_reflection: wavelengths (m)")
parser.add_argument("--h-factors", type=runner.numbers, default=(1.3, 2.0),
                    help="paddle_smoothing_length: smoothing lengths h / dx")

if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parser.parse_args(sys.argv[1:]), IDENTITY))
