"""RAOs of 2D and 3D box barges in the pedal and paddle tanks against linear potential flow, and what limits them.

Cases (the scene ``rao_box.toml``, or ``rao_box_3d.toml``, at the default RAO protocol unless a case says which
setting it studies; the hulls in ``experiments/hulls_rao/``):

- ``rao_box_sweep``: the 2D box's heave and pitch RAOs, pedal λ/L = 2 ... 6 and paddle λ/L = 3, 4, against bem2d
  (``--variant calibrated|ka012`` adds a sweep at that setting); figure ``rao_box_sweep.png``.
- ``rao_rounded_box``: the same box with rounded bilges, pedal and paddle, λ/L = 2.5 ... 5 at dx = 10 mm.
- ``rao_speed_error``: the 2D box's error against cost at dx = 30, 20, 10 mm; figure ``rao_speed_error.png``.
- ``rao_box_excitation``: the fixed box's wave exciting force and moment against bem2d.
- ``rao_pitch_damping``: the pitch RAO the forced-pitch SPH added inertia and damping predict.
- ``rao_pitch_buildup``: how much of a lightly damped resonance a run's fit window catches (linear theory).
- ``rao_gap_wave``: the body-free pedal wave along the whole tank, with and without the relaxation zone.
- ``rao_box_3d``: the 3D box in head seas, six DOFs, against Capytaine.

Usage: ``python experiments/rao/run.py CASE [CASE ...] | all [--smoke] [--out DIR] [--dx A,B]
[--variant NAME]``; writes ``DIR/<case>.json`` (default ``results/`` beside this file), one row per point, each
with its provenance; the sweeps' points and records go under ``DIR/raw/`` (a rerun resumes them).
"""

from __future__ import annotations

import sys
from pathlib import Path

import rao_box_3d
import rao_box_excitation
import rao_box_sweep
import rao_gap_wave
import rao_pitch_buildup
import rao_pitch_damping
import rao_rounded_box
import rao_speed_error

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
CASES = {"rao_box_sweep": rao_box_sweep.run, "rao_rounded_box": rao_rounded_box.run,
         "rao_speed_error": rao_speed_error.run, "rao_box_excitation": rao_box_excitation.run,
         "rao_pitch_damping": rao_pitch_damping.run, "rao_pitch_buildup": rao_pitch_buildup.run,
         "rao_gap_wave": rao_gap_wave.run, "rao_box_3d": rao_box_3d.run}
IDENTITY = ("dx", "variant", "method", "wavelength", "hull", "lambda_over_L", "tank")
"""What a result row is of, so that a rerun of it replaces it."""

parser = runner.parser(__doc__.split("\n")[0], CASES, HERE / "results")
parser.add_argument("--variant", action="append", choices=list(rao_box_sweep.VARIANTS), default=[],
                    help="rao_box_sweep: also the sweep at this setting (repeatable): calibrated "
                         "(sweep.calibrate = true), ka012 (sweep.steepness = 0.00375)")

if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parser.parse_args(sys.argv[1:]), IDENTITY))
