"""The linear theory the SPH tanks are held against, validated on its own (no SPH).

The viscous pedal theory's orbits against the paper's figures and claims, and the 2D and 3D panel references.

Cases (one module each beside this file):

- ``theory_orbits``: Fig. 7 orbits and Fig. 6 profiles of the viscous pedal theory, the paper's claims as
  numbers (``theory_fig7.png``, ``theory_fig6_profiles.png``).
- ``bem2d_validation``: bem2d against Ursell's semicircle, its panel convergence and its identities.
- ``bem2d_periodic_tank``: a section's RAOs in a periodic pedal tank against open water.
- ``bem3d_reference``: Capytaine's 3D box and the extruded section against bem2d.

Usage: ``python experiments/theory/run.py CASE [CASE ...] | all [--smoke] [--out DIR]`` (``--dx`` is
ignored: nothing here has a particle spacing); writes ``DIR/<case>.json`` (default ``results/`` beside this
file; ``<case>_smoke.json`` in smoke mode), each row stamped with its provenance and the TOML text of its
parameters.
"""

from __future__ import annotations

import sys
from pathlib import Path

import bem2d_periodic_tank
import bem2d_validation
import bem3d_reference
import theory_orbits

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
CASES = {"theory_orbits": theory_orbits.run, "bem2d_validation": bem2d_validation.run,
         "bem2d_periodic_tank": bem2d_periodic_tank.run, "bem3d_reference": bem3d_reference.run}
IDENTITY = ("table", "point", "claim", "Theta_bar", "lambda_bar", "lambda_over_beam", "width", "wavelength_over_length")
"""What a result row is of, so that a rerun of it replaces it."""

parser = runner.parser(__doc__.split("\n")[0], CASES, HERE / "results")

if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parser.parse_args(sys.argv[1:]), IDENTITY))
