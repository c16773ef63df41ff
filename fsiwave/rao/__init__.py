"""RAO studies: one hull's response amplitude operators from SPH tank runs against linear potential flow.

- :mod:`fsiwave.rao.point`: one point (the tank of one swept wave, its body-free and body runs, analysis);
- :mod:`fsiwave.rao.reference`: the linear reference (bem2d in 2D, Capytaine in 3D);
- :mod:`fsiwave.rao.results`: the result files (rao.csv, rao.h5, rao.png);
- :mod:`fsiwave.rao.study`: the whole sweep of a ``[sweep]`` section, resumable, in parallel.
"""

from fsiwave.rao.point import (RELAXATION_MIN_WIDTH, RELAXATION_RATE, RELAXED_MIN_WAVELENGTHS, analyse_point,
                               hull_length, hull_on_cell_faces, point_config, point_probes, relaxation_half_width,
                               relaxed_wavelengths, run_rao_point, warn_if_narrow_zone)
from fsiwave.rao.reference import reference_points
from fsiwave.rao.results import point_summary, reference_errors, window_raos, write_outputs
from fsiwave.rao.study import StudyResult, load_study, reference_inputs, run_points, run_study

__all__ = ["RELAXATION_MIN_WIDTH", "RELAXATION_RATE", "RELAXED_MIN_WAVELENGTHS", "analyse_point", "hull_length",
           "hull_on_cell_faces", "point_config", "relaxed_wavelengths",
           "point_probes", "relaxation_half_width", "run_rao_point", "warn_if_narrow_zone", "reference_points",
           "write_outputs", "reference_errors", "point_summary", "window_raos",
           "StudyResult", "load_study", "reference_inputs", "run_points",
           "run_study"]
