"""The conftest hook of tests/strict_peers.py: a missing peer skips outside CI and fails in it."""

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

CONFTEST = f"""
import sys
sys.path.insert(0, {str(ROOT / "tests")!r})
from strict_peers import pytest_make_collect_report, pytest_runtest_makereport
"""

# The peer is made unimportable (None in sys.modules makes `import` raise ImportError), so the
# run sees exactly what a machine without robotpy-wpimath or ruckig sees.
IN_A_TEST = """
import sys
import pytest

def test_compares_with_wpilib():
    sys.modules["wpimath"] = None
    pytest.importorskip("wpimath")

def test_other_skip_stays_a_skip():
    pytest.skip("not a peer")
"""

AT_MODULE_LEVEL = """
import sys
import pytest
sys.modules["ruckig"] = None
ruckig = pytest.importorskip("ruckig")

def test_compares_with_ruckig():
    pass
"""


def _run(tmp_path: pathlib.Path, source: str, **env: str) -> subprocess.CompletedProcess:
    (tmp_path / "conftest.py").write_text(CONFTEST)
    (tmp_path / "test_peer.py").write_text(source)
    environment = {k: v for k, v in os.environ.items() if k not in ("CI", "TREAD_STRICT_TESTS")}
    environment.update(env)
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-rfs", "-p", "no:cacheprovider",
                           str(tmp_path)], cwd=tmp_path, env=environment, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("env", [{}, {"CI": "false"}])
def test_outside_ci_a_missing_peer_is_a_skip(tmp_path, env):
    done = _run(tmp_path, IN_A_TEST, **env)
    assert done.returncode == 0, done.stdout
    assert "2 skipped" in done.stdout


@pytest.mark.parametrize("env", [{"CI": "true"}, {"CI": "1"}, {"TREAD_STRICT_TESTS": "1"}])
def test_in_ci_a_missing_peer_fails_and_other_skips_stay(tmp_path, env):
    done = _run(tmp_path, IN_A_TEST, **env)
    assert done.returncode == 1, done.stdout
    assert "1 failed, 1 skipped" in done.stdout
    assert "peer library missing in strict mode" in done.stdout


def test_in_ci_a_module_level_peer_import_fails_collection(tmp_path):
    outside = _run(tmp_path, AT_MODULE_LEVEL)
    assert outside.returncode == 5 and "1 skipped" in outside.stdout  # 5: nothing left to run
    done = _run(tmp_path, AT_MODULE_LEVEL, CI="true")
    assert done.returncode == 2 and "1 error" in done.stdout, done.stdout  # 2: collection error
    assert "peer library missing in strict mode" in done.stdout


def test_a_missing_cpp_twin_fails_when_its_directory_is_given(tmp_path):
    # What `make test` does when build/release/examples lacks a twin: a failure, not a skip.
    import tread  # the child imports this same tread, from any working directory

    package_parent = str(pathlib.Path(tread.__file__).resolve().parents[1])
    environment = {**os.environ, "TREAD_EXAMPLES_BIN": str(tmp_path),
                   "PYTHONPATH": os.pathsep.join([package_parent, os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           str(ROOT / "tests" / "python" / "test_examples.py"), "-k", "twin and 03_pid"],
                          cwd=tmp_path, env=environment, capture_output=True, text=True, timeout=300)
    assert done.returncode == 1, done.stdout
    assert "C++ example 03_pid not built in" in done.stdout and "1 failed" in done.stdout
