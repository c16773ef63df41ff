"""The package layers import only what the design allows (see README, developer section)."""

import ast
import pathlib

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
}


def _imports(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module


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
