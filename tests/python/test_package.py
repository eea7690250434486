"""The package as other projects see it: a static __all__ that matches the exports, one version
everywhere, the licence and the metadata (issue 9, part 6)."""

import ast
import importlib.metadata
import inspect
import pathlib
import re

import pytest

import tread
from tread import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]
CMAKE_VERSION = re.search(r"project\(tread VERSION ([0-9]+\.[0-9]+\.[0-9]+)",
                          (ROOT / "CMakeLists.txt").read_text()).group(1)


def _static_all(init: pathlib.Path) -> list[str]:
    """__all__ as a type checker reads it: a literal list of string constants, or a failure."""
    for node in ast.parse(init.read_text()).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__" for t in node.targets):
            assert isinstance(node.value, ast.List), "__all__ must be a literal list"
            assert all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.value.elts)
            return [e.value for e in node.value.elts]
    raise AssertionError(f"no __all__ assignment in {init}")


def test_all_is_a_sorted_static_list_of_unique_names():
    names = _static_all(pathlib.Path(tread.__file__))
    assert names == tread.__all__
    assert names == sorted(set(names)), "keep __all__ sorted, one name a line, no repeats"


def test_all_is_exactly_what_the_package_exports():
    core = {name for name in dir(_core) if not name.startswith("_")}
    own = {name for name, value in vars(tread).items()
           if not name.startswith("_") and not inspect.ismodule(value)}
    exported = set(tread.__all__)
    assert core - exported == set(), "a tread._core name is missing from __all__"
    assert exported - (core | own | {"__version__"}) == set(), "__all__ names something tread lacks"
    assert own - exported == set(), "a public name of tread is missing from __all__"
    for name in tread.__all__:
        assert getattr(tread, name) is not None


def test_version_is_one_value_in_cmake_the_cpp_header_and_python():
    # _core.__version__ is tread::kVersion from the generated C++ header (bindings/module.cpp).
    assert _core.__version__ == CMAKE_VERSION
    assert tread.__version__ == CMAKE_VERSION


def test_installed_metadata_has_the_same_version_and_the_licence():
    try:
        dist = importlib.metadata.distribution("tread")
    except importlib.metadata.PackageNotFoundError:
        dist = None
    installed_here = dist is not None and pathlib.Path(
        dist.locate_file("tread/__init__.py")).resolve() == pathlib.Path(tread.__file__).resolve()
    if not installed_here:
        # A build tree on PYTHONPATH (make dev) has no metadata of its own; `make test` and CI
        # test the installed package, where this runs.
        pytest.skip("this tread is not the installed distribution (a build tree on PYTHONPATH)")
    assert dist.version == CMAKE_VERSION
    assert dist.metadata["License-Expression"] == "MIT"
    assert any(path.name == "LICENSE" for path in dist.files or [])


def test_pyproject_classifiers_are_known_and_the_licence_file_is_mit():
    tomllib = pytest.importorskip("tomllib", reason="tomllib is Python 3.11+")
    import trove_classifiers  # a test dependency, in requirements-dev.txt

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    unknown = [c for c in project["classifiers"] if c not in trove_classifiers.classifiers]
    assert unknown == []
    assert not any(c.startswith("License ::") for c in project["classifiers"])  # PEP 639: the expression says it
    licence = (ROOT / "LICENSE").read_text()
    assert licence.startswith("MIT License\n\nCopyright (c) 2026 the tread authors\n")
    assert project["authors"] == [{"name": "the tread authors"}]


def test_changelog_has_a_section_for_this_version():
    text = (ROOT / "CHANGELOG.md").read_text()
    assert re.search(rf"^## \[?{re.escape(CMAKE_VERSION)}\]?", text, re.MULTILINE), \
        f"CHANGELOG.md has no section for {CMAKE_VERSION}"
