import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))
from data_dir import DATA, REAL, scenarios as read_scenarios  # noqa: E402,F401


@pytest.fixture(scope="session")
def scenarios():
    return read_scenarios()
