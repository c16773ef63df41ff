"""Validation studies' shared runners: what the studies in ``experiments/`` and the tests both run.

- :mod:`fsiwave.studies.runner`: a study's command line (cases, ``--smoke``, ``--out``, ``--dx``) and its result
  rows, each stamped with version, commit and configuration, written as they come;
- :mod:`fsiwave.studies.pedal_tank`, :mod:`fsiwave.studies.paddle_tank`: the pedal and paddle tank scenes of
  the tank studies, at the library's defaults unless a keyword sets a key;
- :mod:`fsiwave.studies.hard_cases`: a tank scene run to its end (or its failure) with the figures of the
  stability table, and the slamming drop;
- :mod:`fsiwave.studies.radiation`: forced heave or pitch of a 2D section, added mass and damping against bem2d;
- :mod:`fsiwave.studies.heave_decay`: the linear heave free decay of a 2D box (bem2d coefficients);
- :mod:`fsiwave.studies.bodies`: the 3D box scenes of the body studies (released level or tilted, heave decay).

A study here may import the simulation, scenes, analysis, theory, io and rao layers; nothing below imports it.
"""
