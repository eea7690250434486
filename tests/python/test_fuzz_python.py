"""Property and fuzz tests of the Python face: the bindings, the route loader, the importers and
the tread command, each case run in a child process (fuzz_worker.py) so a crash or a hang fails
the case that caused it.

Properties: an accepted input gives finite outputs; a rejected one raises ValueError (or a
subclass: RouteError, ImportFileError) or TypeError for a wrong type, never another type; the
command exits 0, 1 (one ``error:`` line, no traceback) or 2 (usage), and a failed command leaves
its folder as it was. The run is deterministic (derandomized, no example database):
TREAD_FUZZ_EXAMPLES sets the examples per test (default 40 for the pass in ``make test``;
``make fuzz`` runs many more).
"""

from __future__ import annotations

import json
import os
import tempfile

import pytest
from conftest import REAL
from fuzz_worker import Worker
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis.configuration import set_hypothesis_home_dir

# Hypothesis keeps caches in .hypothesis/ under the working folder: keep them out of the repository.
set_hypothesis_home_dir(os.path.join(tempfile.gettempdir(), "tread-hypothesis"))

EXAMPLES = int(os.environ.get("TREAD_FUZZ_EXAMPLES", "40"))
# The short pass (make test) reports the first failing example as found, so a finding costs
# seconds, not minutes of shrinking through crashing children; the long pass shrinks it.
LONG = "TREAD_FUZZ_EXAMPLES" in os.environ
FUZZ = settings(max_examples=EXAMPLES, derandomize=True, database=None, deadline=None,
                suppress_health_check=list(HealthCheck), print_blob=True,
                phases=list(Phase) if LONG else [Phase.explicit, Phase.reuse, Phase.generate])

BINDING_ERRORS = {"ValueError", "TypeError"}


@pytest.fixture(scope="module")
def worker():
    w = Worker()
    yield w
    w.close()


# Numbers a caller could pass: typical, edge (denormal, huge, 0), non-finite, huge integers.
numbers = st.one_of(
    st.floats(-20, 20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 5e-324, 1e-300, 1e300, -1e300, float("inf"), float("nan")]),
    st.integers(-(10**400), 10**400),
)
json_scalars = st.one_of(st.none(), st.booleans(), numbers.filter(lambda v: not isinstance(v, int) or abs(v) < 10**300),
                         st.text(max_size=20))
json_values = st.recursive(json_scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                                 st.dictionaries(st.text(max_size=8), inner,
                                                                                 max_size=4)), max_leaves=12)


def check_binding(outcome):
    if outcome[0] == "ok":
        assert outcome[1]["finite"], f"non-finite output from accepted input: {outcome}"
    else:
        assert outcome[1] in BINDING_ERRORS, f"wrong exception type: {outcome}"


# --- the bindings -------------------------------------------------------------------------------

@FUZZ
@given(builder=st.sampled_from(["quintic", "bezier", "smoothed"]),
       points=st.lists(st.tuples(numbers, numbers, numbers), max_size=8),
       spacing=st.one_of(st.none(), numbers))
def test_fuzz_path_builders(worker, builder, points, spacing):
    pts = points if builder == "quintic" else [p[:2] for p in points]
    kwargs = {} if spacing is None else {"spacing": spacing}
    check_binding(worker.run("path_builder", builder, pts, kwargs))


@FUZZ
@given(kind=st.sampled_from(["bezier", "quintic"]),
       count=st.integers(2, 6), segment=st.integers(-3, 2**64), u=numbers)
def test_fuzz_curve_evaluate_indices(worker, kind, count, segment, u):
    points = [(float(i), float(i % 2)) if kind == "bezier" else (float(i), float(i % 2), 0.0)
              for i in range(3 * count + 1 if kind == "bezier" else count)]
    outcome = worker.run("curve_evaluate", kind, points, segment, u)
    if outcome[0] == "ok":
        in_range = 0 <= segment < outcome[1]["segments"]
        assert in_range, f"an index out of range was accepted: {outcome}"
        if isinstance(u, float) and 0.0 <= u <= 1.0:
            assert outcome[1]["finite"], outcome
    else:
        assert outcome[1] in BINDING_ERRORS, f"wrong exception type: {outcome}"


@FUZZ
@given(end=st.tuples(st.floats(0.3, 5), st.floats(-3, 3), st.floats(-1.5, 1.5)),
       fields=st.dictionaries(st.sampled_from(["max_velocity", "max_acceleration", "max_deceleration",
                                               "max_centripetal_acceleration", "max_angular_velocity",
                                               "track_width", "max_wheel_speed", "max_wheel_acceleration",
                                               "max_jerk", "start_velocity", "end_velocity"]),
                              st.one_of(st.floats(0.05, 10), numbers, st.text(max_size=3), st.none()),
                              max_size=6))
def test_fuzz_trajectory_generation(worker, end, fields):
    constraints = {"max_velocity": 2.0, "max_acceleration": 2.0, **fields}
    check_binding(worker.run("trajectory", [(0.0, 0.0, 0.0), end], constraints))


# --- the route loader ---------------------------------------------------------------------------

BASE_ROUTE = {
    "format": "tread-route", "version": 1, "units": {"length": "m", "angle": "rad"},
    "constraints": {"max_velocity": 2.0, "max_acceleration": 2.0, "track_width": 0.5, "max_wheel_speed": 2.5},
    "robot": {"preset": "frc_kitbot", "drivetrain": {"mass": 50.0}, "wheel_pid": {"kp": 2.0},
              "follower": {"along_track_gain": 5.0}},
    "paths": [{"name": "a", "builder": "quintic", "waypoints": [[0, 0, 0], [2, 1, 0]]},
              {"name": "b", "builder": "bezier", "control_points": [[0, 0], [1, 0], [1, 1], [2, 1]]},
              {"name": "c", "builder": "smoothed", "points": [[0, 0], [1, 0], [2, 1]], "spacing": 0.2}],
}


@st.composite
def mutated(draw, document):
    """document with one value somewhere replaced by any JSON value (or a key added or removed)."""
    doc = json.loads(json.dumps(document))
    node = doc
    while True:
        keys = list(node) if isinstance(node, dict) else list(range(len(node)))
        if not keys:
            return doc
        key = draw(st.sampled_from(keys))
        child = node[key]
        if isinstance(child, (dict, list)) and child and draw(st.booleans()):
            node = child
            continue
        action = draw(st.sampled_from(["replace", "replace", "remove", "add"]))
        if action == "remove" and isinstance(node, dict):
            del node[key]
        elif action == "add" and isinstance(node, dict):
            node[draw(st.text(max_size=12))] = draw(json_values)
        else:
            node[key] = draw(json_values)
        return doc


@FUZZ
@given(document=mutated(BASE_ROUTE))
def test_fuzz_route_loader(worker, document):
    outcome = worker.run("route", document)
    if outcome[0] != "ok":
        assert outcome[1] == "RouteError", f"wrong exception type: {outcome}"


# --- the importers ------------------------------------------------------------------------------

REAL_FILES = sorted(p for p in REAL.rglob("*") if p.is_file() and p.suffix in (".path", ".traj", ".txt"))


@st.composite
def mutated_file(draw):
    file = draw(st.sampled_from(REAL_FILES))
    data = file.read_bytes()
    if data.lstrip().startswith(b"{") and draw(st.booleans()):  # JSON formats: mutate a field
        return file.name, json.dumps(draw(mutated(json.loads(data)))).encode()
    start = draw(st.integers(0, max(0, len(data) - 1)))
    length = draw(st.integers(0, 64))
    return file.name, data[:start] + draw(st.binary(max_size=64)) + data[start + length:]


@FUZZ
@given(case=mutated_file())
def test_fuzz_importers(worker, case):
    outcome = worker.run("importer", *case)
    if outcome[0] != "ok":
        assert outcome[1] in {"ImportFileError", "RouteError"}, f"wrong exception type: {outcome}"


# --- the tread command --------------------------------------------------------------------------

@FUZZ
@given(command=st.sampled_from(["path", "plan", "sim"]), document=mutated(BASE_ROUTE),
       dt=st.one_of(st.none(), st.sampled_from(["0.01", "1e-9", "1e10", "nan", "-1", "x", "1e400"])))
def test_fuzz_cli(worker, command, document, dt):
    args = [command, "{dir}/r.json", "--out", "{dir}/out", "--no-plot"]
    if dt is not None and command != "path":
        args.append(f"--dt={dt}")
    if command == "sim":
        args += ["--path", "a"]  # one path keeps a case short
    outcome = worker.run("cli", args, {"r.json": json.dumps(document).encode()})
    assert outcome[0] == "ok", f"main() raised: {outcome}"
    result = outcome[1]
    assert result["status"] in (0, 1, 2), result
    assert "Traceback" not in result["stderr"], result
    if result["status"] == 1:
        lines = result["stderr"].splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), result
        assert result["files"] == ["r.json"], f"a failed command left files: {result}"
