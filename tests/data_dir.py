"""Where the test and benchmark data live: `tests/data/` in this repository, and nowhere else.

The tests (through conftest.py) and the benchmarks (through bench/) import this one module, so a
clone of the repository alone has everything they read.
"""

import json
import pathlib

DATA = pathlib.Path(__file__).resolve().parent / "data"
"""tests/data: scenarios.json (reference cases) and real/ (team files, see real/SOURCES.md)."""

REAL = DATA / "real"
"""Real path files from teams' public repositories, by tool (choreo, jerryio, pathplanner, pathweaver)."""


def scenarios() -> dict:
    """The reference cases of tests/data/scenarios.json (SI units)."""
    return json.loads((DATA / "scenarios.json").read_text())


def scurve_ruckig_divergences() -> dict:
    """S-curve problems where tread and Ruckig differ (tests/data/scurve_ruckig_divergences.json)."""
    return json.loads((DATA / "scurve_ruckig_divergences.json").read_text())
