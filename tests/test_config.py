"""Scene configuration: defaults, every rejection path, --set overrides and the TOML round trip."""

import dataclasses
import math

import pytest

from fsiwave.errors import ConfigError
from fsiwave.scenes.config import (Config, SECTIONS, apply_overrides, dump_toml, load_config, parse_set,
                                   validate)


def _defaults_with_derived_spacing() -> Config:
    """The defaults as loading resolves them: the spacing, not given, derived from the scene."""
    from fsiwave.scenes.resolution import derived_spacing

    return dataclasses.replace(Config(), sph=dataclasses.replace(Config().sph, dx=derived_spacing(Config()).dx))


def test_defaults_are_valid_and_documented():
    config = load_config()
    assert Config().sph.dx == 0.0 and config.sph.dx > 0  # not given: derived
    assert config == _defaults_with_derived_spacing()
    assert validate(config) is config
    for section in SECTIONS:
        for f in dataclasses.fields(getattr(config, section)):
            assert f.metadata.get("doc"), f"{section}.{f.name} has no description"


def test_empty_file_gives_defaults(tmp_path):
    path = tmp_path / "empty.toml"
    path.write_text("")
    assert load_config(path) == _defaults_with_derived_spacing()


def test_file_maps_key_for_key(tmp_path):
    path = tmp_path / "scene.toml"
    path.write_text('[tank]\ndepth = 0.1\nlength = 4.0\n[wave]\nbottom = "segments"\nsegments = 4\n'
                    '[output]\nprobes_x = [0.25, 3]\n[body]\nspring = {heave = 10}\n')
    config = load_config(path)
    assert config.tank.depth == 0.1 and config.tank.length == 4.0
    assert config.wave.bottom == "segments" and config.wave.segments == 4
    assert config.output.probes_x == (0.25, 3.0)
    assert config.body.spring_stiffness == {"heave": 10.0}


def test_round_trip_toml_dataclass_toml():
    config = load_config(overrides=["tank.dim=3", "tank.width=0.3", "wave.mode='free-wave'",
                                    "output.probes_x=[0.1, 0.2]", "body.dofs=['heave']",
                                    "body.spring={heave = 12.5, pitch = 0.1}", "sph.nu=1e-6",
                                    "output.file='a \"quoted\" name.h5'"])
    text = dump_toml(config)
    again = load_config(text=text)
    assert again == config
    assert dump_toml(again) == text
    assert load_config(text=dump_toml(config, comments=False)) == config


@pytest.mark.parametrize("text, key", [
    ("[tank]\ncolour = 1\n", "tank.colour: unknown key"),
    ("[tanks]\ndepth = 1\n", "tanks: unknown section"),
    ("depth = 1\n", "depth: unknown section"),
    ("tank = 1\n", "tank: expected a [tank] table"),
])
def test_unknown_keys_and_sections_rejected(text, key):
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]")):
        load_config(text=text)


@pytest.mark.parametrize("assignment, message", [
    ("tank.depth='deep'", "tank.depth: expected a number"),
    ("tank.dim=2.0", "tank.dim: expected an integer"),
    ("tank.dim=true", "tank.dim: expected an integer"),
    ("tank.kind=3", "tank.kind: expected a string"),
    ("output.probes_x=0.5", "output.probes_x: expected a list"),
    ("output.probes_x=[0.5, 'a']", r"output.probes_x\[1\]: expected a finite number"),
    ("body.dofs=[1]", r"body.dofs\[0\]: expected a string"),
    ("body.spring=3", "body.spring: expected a table"),
    ("body.spring={heave='x'}", "body.spring.heave: expected a number"),
    ("sph.dx=nan", "sph.dx: must be finite"),
])
def test_wrong_types_rejected(assignment, message):
    with pytest.raises(ConfigError, match=message):
        load_config(overrides=[assignment])


@pytest.mark.parametrize("assignment, message", [
    ("wave.wavelength=-1", "wave.wavelength: must be > 0, got -1"),
    ("tank.depth=0", "tank.depth: must be > 0, got 0"),
    ("sph.dx=-0.01", "sph.dx: must be > 0"),
    ("sph.alpha=-0.1", "sph.alpha: must be >= 0"),
    ("sph.cfl=1.5", "sph.cfl: must be <= 1"),
    ("sph.h_factor=4", "sph.h_factor: must be <= 3"),
    ("run.periods=0", "run.periods: must be > 0"),
    ("wave.segments=0", "wave.segments: must be > 0"),
    ("tank.kind='wave-pool'", "tank.kind: must be one of 'pedal', 'paddle'"),
    ("tank.dim=1", "tank.dim: must be one of 2, 3"),
    ("wave.mode=shallow", "wave.mode: must be one of"),
    ("sph.kernel=gaussian", "sph.kernel: must be one of"),
    ("tank.sides=open", "tank.sides: must be one of"),
    ("sweep.method=bem", "sweep.method: must be one of"),
    ("output.file='run.txt'", "output.file: must end in .h5"),
])
def test_bad_values_rejected(assignment, message):
    with pytest.raises(ConfigError, match=message):
        load_config(overrides=[assignment])


@pytest.mark.parametrize("assignments, message", [
    (["tank.length=3.0"], "tank.length: a pedal tank must hold an integer number of wavelengths"),
    (["tank.length=1.0"], "tank.length: a pedal tank must hold an integer number of wavelengths"),
    (["sph.dx=0.6"], "wave.wavelength: must be >= 4 sph.dx"),
    (["sph.dx=0.07"], "tank.depth: must be >= 4 sph.dx"),
    (["sph.dx=0.003"], "tank.depth: must be an integer number of spacings"),
    (["sph.dx=0.03", "tank.depth=0.21"], "sph.dx: the periodic length"),
    (["sph.dx=0.01", "tank.dim=3", "tank.width=0.105"], "tank.width: must be an integer number of spacings"),
    (["output.probes_x=[0.5, 2.5]"], r"output.probes_x\[1\]: probe at x = 2.5 m is outside the tank"),
    (["output.probes_x=[-0.1]"], r"output.probes_x\[0\]"),
    (["output.probes_x=[]"], "output.probes_x: at least one probe"),
    (["wave.amplitude=0.08"], "wave.amplitude: wave height 2a/λ = 0.08 exceeds the breaking limit"),
    (["wave.amplitude=0.3", "wave.wavelength=20", "tank.length=20"], "wave.amplitude: must be smaller than tank.depth"),
    (["wave.start=\"rest\"", "output.fit_periods=8"], "output.fit_periods: the fit window"),
    (["output.fit_periods=0.5", "run.periods=3.5"], "output.fit_periods: must be >= 1"),
    (["tank.dim=3"], "tank.width: must be >= 4 sph.dx"),
    (["wave.bottom=segments", "wave.segments=150"], "wave.segments: plates of"),
    (["tank.kind=paddle", "tank.length=6.0", "paddle.hinge_height=0.3"], "paddle.hinge_height: must be below the still-water level"),
    (["tank.kind=paddle", "beach.length=2.0"], "beach.length: the absorber"),
    (["body.dofs=['heave', 'bob']"], "body.dofs: unknown degree of freedom 'bob'"),
    (["body.dofs=['heave', 'heave']"], "body.dofs: lists a degree of freedom twice"),
    (["body.spring={bob = 1.0}"], "body.spring.bob: unknown degree of freedom"),
    (["body.spring={heave = -1.0}"], "body.spring.heave: must be >= 0"),
    (["body.cog=[0.0]"], "body.cog: must be empty or hold tank.dim = 2"),
    (["body.mesh='hull.stl'"], "body.draft: must be > 0 when a body mesh"),
    (["body.mesh='hull.stl'", "body.draft=0.05", "body.x=5"], "body.x: body at x = 5 m is outside"),
    (["sweep.periods=[1.0, -2.0]"], r"sweep.periods\[1\]: must be > 0"),
    (["sweep.periods=[1.0]", "sweep.wavelengths=[2.0]"], "sweep.periods: give sweep.periods or sweep.wavelengths"),
    (["sweep.steepness=0.2"], "sweep.steepness: must be <= the deep-water breaking steepness"),
    (["output.profile_x=3.0"], "output.profile_x: column at x = 3 m is outside"),
])
def test_cross_key_rules(assignments, message):
    with pytest.raises(ConfigError, match=message):
        load_config(overrides=assignments)


def test_breaking_limit_is_miche_at_this_depth():
    """H/λ = 0.14 tanh(kh): at h = 0.2, λ = 2 the largest accepted amplitude is 0.07 tanh(0.2π) λ."""
    limit = 0.07 * math.tanh(2 * math.pi / 2.0 * 0.2) * 2.0
    load_config(overrides=[f"wave.amplitude={limit * 0.999}"])
    with pytest.raises(ConfigError, match="wave.amplitude"):
        load_config(overrides=[f"wave.amplitude={limit * 1.001}"])


@pytest.mark.parametrize("assignment", ["depth=0.1", "tank.depth", "tank.depth=", ".depth=1", "tank..depth=1",
                                        "tank.depth=[1,", "tank.depth=0.1 0.2"])
def test_bad_set_syntax_rejected(assignment):
    with pytest.raises(ConfigError, match="--set"):
        parse_set(assignment)


def test_set_parses_toml_and_bare_words():
    assert parse_set("wave.amplitude=0.01") == ("wave", "amplitude", 0.01)
    assert parse_set("tank.kind = paddle") == ("tank", "kind", "paddle")
    assert parse_set("tank.kind='paddle'") == ("tank", "kind", "paddle")
    assert parse_set("output.probes_x=[1, 2.5]") == ("output", "probes_x", [1, 2.5])


def test_set_overrides_the_file_and_applies_last(tmp_path):
    path = tmp_path / "scene.toml"
    path.write_text("[tank]\nlength = 3.0\n")  # invalid on its own: 1.5 wavelengths ...
    config = load_config(path, overrides=["tank.length=4.0", "wave.amplitude=0.01", "wave.amplitude=0.015"])
    assert config.tank.length == 4.0  # ... repaired by --set before validation
    assert config.wave.amplitude == 0.015
    with pytest.raises(ConfigError, match="tank.length"):
        load_config(path)


def test_invalid_toml_and_missing_file(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("[tank\ndepth = 1\n")
    with pytest.raises(ConfigError, match="invalid TOML"):
        load_config(path)
    with pytest.raises(ConfigError, match="not found"):
        load_config(tmp_path / "missing.toml")


def test_config_is_frozen_and_overrides_return_copies():
    config = Config()
    with pytest.raises(dataclasses.FrozenInstanceError):
        config.tank.depth = 1.0
    changed = apply_overrides(config, ["tank.depth=0.1"])
    assert config.tank.depth == 0.2 and changed.tank.depth == 0.1
    assert config.with_values({"tank.depth": 0.15, "tank.kind": "pedal"}).tank.depth == 0.15
