"""Rigid bodies in still water: buoyancy, hydrostatic stiffness, equilibrium, free decay and forced motion.

Cases (2D unless marked 3D; the code-built tanks of ``fsiwave.scenes.body_tanks`` and the 3D box scenes of
``fsiwave.studies.bodies``, at the library's defaults unless a case says which setting it studies):

- ``body_archimedes``: a fixed submerged box's mean vertical fluid force against ρ g V.
- ``body_static_stiffness``: a box held tilted 2° or 20 mm deep, force and moment against exact hydrostatics.
- ``body_equilibrium``: a box released at its equilibrium (level, trimmed, trimmed and held 1 s) for 20 s.
- ``body_equilibrium_3d``: 3D: the box released level, heeled and trimmed (held 1 s, the fluid damped), and its
  heave decay in a walled basin against the linear natural period.
- ``body_tilted_onset``: 3D: the tilted box's failure onset at dx = 10 mm while it is held, with and without
  ``body.settle``.
- ``body_heave_decay``: a box released 20 % too deep against bem2d's damped period and the Cummins equation.
- ``body_radiation``: forced heave and pitch (sharp and rounded bilges) against bem2d's added mass and damping.
- ``body_spin``: a half-submerged circle spun about its centre: the moment a free-slip and a no-slip hull feel.

Usage: ``python experiments/bodies/run.py CASE [CASE ...] | all [--smoke] [--out DIR] [--dx A,B]``; writes
``DIR/<case>.json`` (default ``results/`` beside this file), one row per spacing and variant, each with its
provenance.
"""

from __future__ import annotations

import sys
from pathlib import Path

import body_archimedes
import body_equilibrium
import body_equilibrium_3d
import body_heave_decay
import body_radiation
import body_spin
import body_static_stiffness
import body_tilted_onset

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
CASES = {"body_archimedes": body_archimedes.run, "body_static_stiffness": body_static_stiffness.run,
         "body_equilibrium": body_equilibrium.run, "body_equilibrium_3d": body_equilibrium_3d.run,
         "body_tilted_onset": body_tilted_onset.run, "body_heave_decay": body_heave_decay.run,
         "body_radiation": body_radiation.run, "body_spin": body_spin.run}
IDENTITY = ("dx", "box", "run", "pose", "motion", "slip", "settle")
"""What a result row is of, so that a rerun of it replaces it."""

parser = runner.parser(__doc__.split("\n")[0], CASES, HERE / "results")

if __name__ == "__main__":
    raise SystemExit(runner.main(CASES, parser.parse_args(sys.argv[1:]), IDENTITY))
