"""fsiwave.scenes.config.tables_toml: the TOML stamp of a study that builds no scene reads back what was given."""

import math
import tomllib

import numpy as np
import pytest

from fsiwave.sph import SPHParams
from fsiwave.scenes.config import tables_toml


def test_tables_toml_round_trips_tables_and_an_sph_params():
    params = SPHParams(dim=2, dx=0.02, h_factor=1.3, c0=15.0, domain_min=(0.0, -0.5), domain_max=(0.8, 0.5))
    text = tables_toml(case={"name": 'orbit "fast"', "t_end": np.float64(0.3), "steps": np.int64(7),
                                 "periodic": True, "skipped": None, "radii": np.array([0.01, 0.02])}, sph=params)
    back = tomllib.loads(text)
    assert back["case"] == {"name": 'orbit "fast"', "t_end": 0.3, "steps": 7, "periodic": True, "radii": [0.01, 0.02]}
    sph = back["sph"]
    assert sph["dx"] == 0.02 and sph["h_factor"] == 1.3 and sph["alpha"] == SPHParams.alpha
    assert sph["domain_max"] == [0.8, 0.5] and sph["periodic"] == [True, False]
    assert "threads" not in sph and "body_slip" not in sph  # None: the solver's own choice, no TOML null
    assert sph["gravity"][1] == pytest.approx(-9.81, rel=1e-3)


def test_tables_toml_writes_non_finite_numbers_and_refuses_what_toml_cannot_hold():
    back = tomllib.loads(tables_toml(fit={"rate": math.nan, "limit": -math.inf}))
    assert math.isnan(back["fit"]["rate"]) and back["fit"]["limit"] == -math.inf
    with pytest.raises(TypeError, match="TOML"):
        tables_toml(case={"callback": print})
