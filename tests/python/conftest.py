import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))
from data_dir import DATA, REAL, scenarios as read_scenarios  # noqa: E402,F401
# In CI and under `make test` a missing peer library fails the run instead of skipping tests.
from strict_peers import pytest_make_collect_report, pytest_runtest_makereport  # noqa: E402,F401


@pytest.fixture(scope="session")
def scenarios():
    return read_scenarios()
