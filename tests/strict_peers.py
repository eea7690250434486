"""Peer comparisons cannot quietly vanish: in CI, and whenever `make test` runs, a test skipped
because a peer library is missing fails instead.

The peers (robotpy-wpimath, ruckig) are test dependencies (requirements-dev.txt). A test that
compares with one imports it with ``pytest.importorskip``, so a developer without the peer can
still run the rest; but a CI run or a `make test` run that lacks it would report green with the
comparisons gone. Strict mode (``CI`` set to true/1/yes, as CI services do, or
``TREAD_STRICT_TESTS=1``, which the Makefile's test recipe sets) turns those skips into failures,
at collection (a module-level importorskip) and at run time (one inside a test).
conftest.py registers the two hooks below.
"""

import os
import re

import pytest

PEERS = ("wpimath", "ruckig")
"""Top-level modules of the peer libraries (robotpy-wpimath, ruckig)."""

_COULD_NOT_IMPORT = re.compile(r"could not import '([\w.]+)'")


def strict() -> bool:
    """True in CI (CI=true/1/yes) and under `make test` (TREAD_STRICT_TESTS=1)."""
    return (os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")
            or os.environ.get("TREAD_STRICT_TESTS", "") == "1")


def missing_peer(report) -> str | None:
    """The peer module a skipped report says could not be imported, or None."""
    if not report.skipped:
        return None
    longrepr = report.longrepr
    reason = longrepr[2] if isinstance(longrepr, tuple) and len(longrepr) == 3 else str(longrepr)
    match = _COULD_NOT_IMPORT.search(reason)
    if match and match.group(1).split(".")[0] in PEERS:
        return reason
    return None


def _fail(report, reason: str) -> None:
    report.outcome = "failed"
    report.longrepr = (f"peer library missing in strict mode (CI or make test): {reason}\n"
                       f"install the test dependencies: pip install -r requirements-dev.txt")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    reason = missing_peer(report) if strict() else None
    if reason is not None:
        _fail(report, reason)


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    report = outcome.get_result()
    reason = missing_peer(report) if strict() else None
    if reason is not None:
        _fail(report, reason)
