"""The SPH scheme on its own, validated: the smoothing length, the hard cases and the dam break.

Cases (one module each beside this file; their docstrings give the tanks):

- ``sph_smoothing_stability``: still water and an orbiting bed against the smoothing length, with and
  without particle shifting.
- ``stability``: the hard cases of docs/stability.md (steep, breaking, resonant, shallow, deep, long pedal
  runs, a steep paddle wave, a body in steep waves, the slamming drop; ``--hard NAME`` for some).
- ``dam_break``: the surge front of a collapsing column against Martin & Moyce (1952) (``dam_break.png``).

Usage: ``python experiments/sph/run.py CASE [CASE ...] | all [--smoke] [--out DIR] [--dx A,B]``; writes
``DIR/<case>.json`` (default ``results/`` beside this file; ``<case>_smoke.json`` in smoke mode), each row
stamped with its provenance.
"""

from __future__ import annotations

import sys
from pathlib import Path

import dam_break
import sph_smoothing_stability
import stability

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
CASES = {"sph_smoothing_stability": sph_smoothing_stability.run, "stability": stability.run, "dam_break": dam_break.run}
IDENTITY = ("case", "h_factor", "shifting", "a_over_dx", "dx")
"""What a result row is of, so that a rerun of it replaces it."""

parser = runner.parser(__doc__.split("\n")[0], CASES, HERE / "results")
parser.add_argument("--hard", action="append", default=[], metavar="NAME",
                    help="stability: only the hard cases whose name contains NAME (repeatable)")

if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parser.parse_args(sys.argv[1:]), IDENTITY))
