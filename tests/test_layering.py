"""The package layers import only what the design allows (see README, developer section)."""

import ast
import pathlib
import re

import pytest

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "fsiwave"

# layer -> fsiwave sub-packages and third-party modules it must not import
FORBIDDEN = {
    "theory": {"fsiwave.sph", "fsiwave.bodies", "fsiwave.scenes", "fsiwave.io", "fsiwave.analysis",
               "fsiwave.motions", "numba", "h5py", "matplotlib", "trimesh"},
    "sph": {"fsiwave.theory", "fsiwave.bodies", "fsiwave.scenes", "fsiwave.analysis", "fsiwave.motions",
            "matplotlib", "trimesh"},
    "bodies": {"fsiwave.scenes", "fsiwave.analysis", "fsiwave.io", "matplotlib"},
    "io": {"fsiwave.scenes", "fsiwave.analysis", "fsiwave.bodies", "matplotlib", "numba", "trimesh"},
    "analysis": {"fsiwave.scenes", "fsiwave.sph", "fsiwave.bodies", "numba", "trimesh"},
    "scenes": {"fsiwave.analysis", "matplotlib"},
    "rao": {"fsiwave.commands", "fsiwave.cli"},
    "studies": {"fsiwave.commands", "fsiwave.cli"},
}
# the validation studies' runners sit above every layer but the CLI: nothing below may build on them
for _layer in ("theory", "sph", "bodies", "io", "analysis", "scenes", "rao"):
    FORBIDDEN[_layer] = FORBIDDEN[_layer] | {"fsiwave.studies"}


def _module_name(path):
    """Dotted name of a source file under the repository root (``fsiwave/sph/eos.py`` -> ``fsiwave.sph.eos``)."""
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path):
    """Absolute names of the modules ``path`` imports, relative imports resolved (``from .x import y`` in
    ``fsiwave/sph/solver.py`` is ``fsiwave.sph.x``; ``from . import y`` yields ``fsiwave.sph.y``)."""
    tree = ast.parse(path.read_text())
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                yield node.module
                continue
            base = package[:len(package) - (node.level - 1)]
            if node.module:
                yield ".".join(base + [node.module])
            else:
                for alias in node.names:
                    yield ".".join(base + [alias.name])


def test_relative_imports_are_resolved():
    """The scan sees through relative imports, in a module and in a package's ``__init__``."""
    names = set(_imports(PACKAGE / "sph" / "solver.py"))
    assert any(n.startswith("fsiwave.sph.") and n != "fsiwave.sph" for n in names), names
    assert not any(n.startswith(".") for n in names)
    assert "fsiwave.bodies.hydrostatics" in set(_imports(PACKAGE / "bodies" / "__init__.py"))


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layer_imports_only_what_it_may(layer):
    offending = []
    for path in sorted((PACKAGE / layer).rglob("*.py")):
        for name in _imports(path):
            for banned in FORBIDDEN[layer]:
                if name == banned or name.startswith(banned + "."):
                    offending.append(f"{path.relative_to(PACKAGE)} imports {name}")
    assert not offending, "\n".join(offending)


def test_matplotlib_only_in_analysis():
    offending = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if "analysis" in path.relative_to(PACKAGE).parts:
            continue
        for name in _imports(path):
            if name.split(".")[0] == "matplotlib":
                offending.append(str(path.relative_to(PACKAGE)))
    assert not offending, offending


def _sources_outside_commands():
    for root in (PACKAGE, PACKAGE.parent / "tests"):
        for path in sorted(root.rglob("*.py")):
            if "commands" not in path.relative_to(root).parts and path.name != "cli.py":
                yield path


def test_nothing_imports_the_command_layer():
    """The CLI only parses and prints: no module and no test builds on ``fsiwave.commands``."""
    offending = [f"{path.relative_to(PACKAGE.parent)} imports {name}"
                 for path in _sources_outside_commands() for name in _imports(path)
                 if name == "fsiwave.commands" or name.startswith("fsiwave.commands.")]
    assert not offending, "\n".join(offending)


def test_numba_flags_have_one_home():
    """Every kernel is compiled through ``fsiwave.sph.jit.jit``: no other module calls numba's decorators."""
    offending = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path.relative_to(PACKAGE).as_posix() == "sph/jit.py":
            continue
        text = path.read_text()
        for decorator in ("numba.njit", "numba.jit", "from numba import njit", "from numba import jit"):
            if decorator in text:
                offending.append(f"{path.relative_to(PACKAGE)}: {decorator}")
    assert not offending, offending


EXPERIMENTS = PACKAGE.parent / "experiments"


def test_nothing_imports_the_experiments():
    """The studies in ``experiments/`` build on the library, never the other way round: no module and no test
    imports an experiment script or puts ``experiments/`` on ``sys.path``."""
    scripts = {path.stem for path in EXPERIMENTS.rglob("*.py")} - {"run"}
    assert {"stability", "pedal_accuracy", "rao_rounded_box"} <= scripts  # the scan knows the scripts it guards
    offending = []
    for root in (PACKAGE, PACKAGE.parent / "tests"):
        for path in sorted(root.rglob("*.py")):
            if re.search(r"sys\.path\.(insert|append)\([^\n]*experiments", path.read_text()):
                offending.append(f"{path.relative_to(PACKAGE.parent)} puts experiments/ on sys.path")
            offending += [f"{path.relative_to(PACKAGE.parent)} imports {name}" for name in _imports(path)
                          if name.split(".")[0] in scripts or name.split(".")[0] == "experiments"]
    assert not offending, "\n".join(offending)


def test_a_study_imports_only_the_library_and_its_own_modules():
    """Each ``experiments/<study>/`` is a folder of its own: what two studies share lives in the library, so no
    study imports another study's module, and no experiment script sits outside a study folder."""
    studies = sorted(p.parent for p in EXPERIMENTS.glob("*/run.py"))
    assert len(studies) >= 5  # the scan knows the studies it guards
    assert not sorted(p.name for p in EXPERIMENTS.glob("*.py")), "scripts outside a study folder"
    owner = {path.stem: study.name for study in studies for path in study.glob("*.py") if path.stem != "run"}
    offending = []
    for study in studies:
        for path in sorted(study.glob("*.py")):
            tree = ast.parse(path.read_text())
            names = [a.name for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names]
            names += [node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module]
            offending += [f"{path.relative_to(EXPERIMENTS)} imports {name} of {owner[name.split('.')[0]]}/"
                          for name in names if owner.get(name.split(".")[0], study.name) != study.name]
    assert not offending, "\n".join(offending)
