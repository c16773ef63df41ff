"""The pedal wavemaker against its linear theory: accuracy over resolution and depth, along the tank, through the
depth, over long runs, in 3D, off resonance, the bed's coupling, the paper's 60 m case, and the SPH free wave's
own dispersion behind them.

Usage: ``python experiments/pedal/run.py CASE [CASE ...] | all [--smoke] [--out DIR] [--dx A,B] [--depths R,S]
[--ten-per-height]``; the cases are the modules beside this file (README.md says what each shows).
Writes ``DIR/<case>.json`` (default ``results/`` beside this file; ``<case>_smoke.json`` in smoke mode), one
row per run, each with its provenance; the two figures go to ``DIR`` as well, raw records to ``DIR/raw/``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pedal_3d
import pedal_a_decay
import pedal_accuracy
import pedal_b_depths
import pedal_bed_coupling
import pedal_c_profiles
import pedal_d_lambda60
import pedal_e_accuracy
import pedal_e_streaming
import pedal_offresonance
import sph_dispersion

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent

CASES = {module.__name__: module.run for module in (
    pedal_accuracy, pedal_e_accuracy, pedal_a_decay, pedal_b_depths, pedal_c_profiles, pedal_e_streaming,
    pedal_bed_coupling, pedal_offresonance, pedal_3d, pedal_d_lambda60, sph_dispersion)}

IDENTITY = ("depth_over_wavelength", "dx", "steepness", "periods", "h_factor", "slip", "variant", "omega_bar", "bottom")
"""What a result row is of, so that a rerun of it replaces it."""

parser = runner.parser(__doc__.split("\n\n")[0].replace("\n", " "), CASES, HERE / "results")
parser.add_argument("--depths", type=runner.numbers,
                    help="the cases that scan depths: only these h/λ (of the case's own; default: all of them)")
parser.add_argument("--ten-per-height", action="store_true",
                    help="pedal_accuracy: the acceptance cases at ten particles per wave height instead of the table")

if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parser.parse_args(sys.argv[1:]), IDENTITY))
