"""Runs every numbered Python example as a user would (a fresh interpreter, the installed package)
and checks that it exits 0 and prints its figures, that the figures say what the example claims,
and that each line the C++ twin prints is printed by the Python twin too. The C++ twins are found
through $TREAD_EXAMPLES_BIN (`make test` passes build/release/examples) or beside a dev build's
package; where the variable is set, or in CI, a missing twin fails instead of skipping."""

import math
import os
import pathlib
import re
import subprocess
import sys

import pytest
from strict_peers import strict  # tests/, on sys.path through conftest.py

import tread

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
NAMES = ["01_path", "02_trajectory", "03_pid", "04_odometry", "05_follow", "06_routine", "07_routine_queue"]
NUMBER = r"([-+]?\d+(?:\.\d+)?)"


def cpp_examples_dir() -> pathlib.Path | None:
    """Where the C++ examples were built: $TREAD_EXAMPLES_BIN, or beside a dev build's package
    (build/<dir>/python/tread -> build/<dir>/examples)."""
    if "TREAD_EXAMPLES_BIN" in os.environ:
        return pathlib.Path(os.environ["TREAD_EXAMPLES_BIN"])
    candidate = pathlib.Path(tread.__file__).resolve().parents[2] / "examples"
    return candidate if candidate.is_dir() else None


def run(command: list[str], cwd: pathlib.Path) -> str:
    # The examples import the same tread this test imported, whatever the working directory.
    package_parent = str(pathlib.Path(tread.__file__).resolve().parents[1])
    paths = [str(pathlib.Path(p).resolve()) for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([package_parent, *paths])}
    done = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"{command} exited {done.returncode}:\n{done.stdout}\n{done.stderr}"
    assert done.stderr == ""
    return done.stdout


@pytest.fixture(scope="module")
def outputs(tmp_path_factory) -> dict[str, str]:
    cwd = tmp_path_factory.mktemp("examples")  # nothing may be written beside the examples
    result = {name: run([sys.executable, str(EXAMPLES / f"{name}.py")], cwd) for name in NAMES}
    assert sorted(cwd.iterdir()) == []
    return result


def figures(pattern: str, text: str) -> list[float]:
    match = re.search(pattern, text)
    assert match, f"no line matches {pattern!r} in:\n{text}"
    return [float(group) for group in match.groups()]


def test_every_example_has_a_python_and_a_cpp_twin():
    for name in NAMES:
        assert (EXAMPLES / f"{name}.py").is_file()
        assert (EXAMPLES / f"{name}.cpp").is_file()
    assert f"set(TREAD_EXAMPLES {' '.join(NAMES)})" in (EXAMPLES / "examples.cmake").read_text()


def test_path_example_reports_length_curvature_closest_point_and_smoothing(outputs):
    text = outputs["01_path"]
    length, samples, curvature = figures(rf"quintic: length {NUMBER} m, {NUMBER} samples, "
                                         rf"max \|curvature\| {NUMBER} 1/m", text)
    assert 3.0 < length < 4.0 and samples > length / 0.1 and curvature > 0
    x, y, s, distance, cross_track = figures(
        rf"closest to \(1, 1\): \({NUMBER}, {NUMBER}\) at s = {NUMBER} m, distance {NUMBER} m, "
        rf"cross-track {NUMBER} m", text)
    assert distance == pytest.approx(((x - 1) ** 2 + (y - 1) ** 2) ** 0.5, abs=2e-4)
    assert cross_track == pytest.approx(distance, abs=1e-4)  # (1, 1) lies left of the path
    assert 0 < s < length
    assert figures(rf"ends at \({NUMBER}, {NUMBER}\)", text) == [3.0, 1.0]
    iterations, = figures(rf"smoothed: {NUMBER} iterations, converged yes", text)
    assert iterations >= 1


def test_trajectory_example_respects_its_limits(outputs):
    text = outputs["02_trajectory"]
    length, duration = figures(rf"trajectory: {NUMBER} m in {NUMBER} s", text)
    assert duration > length / 1.5  # never faster than max_velocity
    assert len(re.findall(r"^  t \d", text, re.MULTILINE)) == 5
    peak_wheel, peak_lateral = figures(rf"peak wheel speed {NUMBER} m/s .* lateral acceleration {NUMBER}", text)
    assert peak_wheel <= 1.6 + 1e-4 and peak_lateral <= 2.0 + 1e-4
    total, accelerate, cruise, decelerate = figures(
        rf"trapezoid: {NUMBER} s \(accelerate {NUMBER}, cruise {NUMBER}, decelerate {NUMBER}\)", text)
    assert total == pytest.approx(accelerate + cruise + decelerate, abs=2e-4)
    halfway, = figures(rf"trapezoid reaches 0.5 m at {NUMBER} s", text)
    assert halfway == pytest.approx(total / 2, abs=2e-4)  # a rest-to-rest move is symmetric
    scurve, = figures(rf"s-curve: {NUMBER} s", text)
    assert scurve > total  # the jerk limit costs time


def test_pid_example_shows_anti_windup_cutting_the_overshoot(outputs):
    text = outputs["03_pid"]
    overshoot = {}
    for label in ("no anti-windup", "clamping", "back-calculation"):
        settled, overshoot[label], error = figures(
            rf"{label}: +error_within_tolerance at {NUMBER} s, overshoot +{NUMBER} rad/s, "
            rf"error after 3 s {NUMBER}", text)
        assert settled < 3.0 and abs(error) < 3.0
    assert overshoot["clamping"] < overshoot["back-calculation"] < overshoot["no anti-windup"]


def test_odometry_example_ends_near_the_true_pose(outputs):
    text = outputs["04_odometry"]
    for label in ("encoders", "encoders \\+ IMU", "tracking wheels"):
        position_mm, heading_mrad = figures(rf"{label}: .* error {NUMBER} mm, {NUMBER} mrad", text)
        assert position_mm < 5.0 and heading_mrad < 5.0
    assert figures(rf"rejected readings: {NUMBER};", text) == [1.0]  # the dropped reading


def test_follow_example_tracks_the_path_and_finishes_near_the_plan(outputs):
    text = outputs["05_follow"]
    _, duration = figures(rf"trajectory: {NUMBER} m in {NUMBER} s", text)
    finish, late = figures(rf"finished in {NUMBER} s \({NUMBER} s after the plan\), exit error_within_tolerance",
                           text)
    assert finish == pytest.approx(duration + late, abs=0.01) and 0 <= late < 0.5
    rms_mm, max_mm = figures(rf"cross-track error: RMS {NUMBER} mm, max {NUMBER} mm", text)
    assert 0 < rms_mm <= max_mm < 30
    # The tick-by-tick loop and tread.simulate (the same loop in C++) agree.
    simulate_finish, simulate_rms = figures(rf"tread.simulate: finished in {NUMBER} s, "
                                            rf"RMS cross-track {NUMBER} mm", text)
    assert simulate_finish == finish and simulate_rms == rms_mm


def test_routine_example_settles_each_motion_and_chains_without_stopping(outputs):
    text = outputs["06_routine"]
    line = r"{} {}: (\w+) after {} s \(plan {} s\), speed {} m/s, true pose \({}, {}, {} deg\)"
    rows = re.findall(line.format(r"\d", r"[^:]+", *[NUMBER] * 6), text)
    assert len(rows) == 7
    exits = [row[0] for row in rows]
    assert exits == ["settled", "chained", "settled", "settled", "settled", "settled", "settled"]
    took, plan, speed, _, _, heading = (float(v) for v in rows[1][1:])
    assert speed >= 0.5 and took <= plan  # handed over at min_speed, before its plan ended
    for row, target in ((rows[0], 90.0), (rows[3], 0.0)):
        took, plan = float(row[1]), float(row[2])
        assert took <= plan + 0.25 and abs(float(row[6]) - target) < 0.5
    x, y = float(rows[6][4]), float(rows[6][5])
    assert math.hypot(x - 0.8, y - 0.2) < 0.03  # the followed path's end
    total, = figures(rf"routine: 7 motions in {NUMBER} s", text)
    assert total == pytest.approx(sum(float(row[1]) for row in rows), abs=0.02)


def test_routine_queue_example_runs_its_steps_in_order_and_fires_each_event_once(outputs):
    text = outputs["07_routine_queue"]
    steps = re.findall(rf"^step (\d+) +(\w+): {NUMBER} s to {NUMBER} s ?(\w*)$", text, re.MULTILINE)
    assert [name for _, name, *_ in steps] == [
        "drive_distance", "wait_until", "command", "turn_to_heading", "parallel", "move_to_pose", "wait", "command",
        "follow", "wait_until", "command", "swing_to_heading", "wait_until_done"]
    rows = {int(i): (name, float(start), float(end), exit_name) for i, name, start, end, exit_name in steps}
    assert rows[0][3] == "chained" and rows[3][1] == rows[0][2]  # the turn starts as the drive chains out
    assert rows[5][1] == rows[3][2]  # the parallel's motion waits for the turn
    assert rows[8][1] == rows[4][2] == rows[5][2]  # the follow starts when the group has ended
    assert all(rows[i][3] == "settled" for i in (3, 5, 8, 11))
    events = re.findall(rf"^event (\w+) at {NUMBER} s, motion (\d+), travel {NUMBER}$", text, re.MULTILINE)
    assert [e[0] for e in events] == ["intake_on", "lift_up", "intake_off", "score"]
    assert 0.3 <= float(events[0][3]) < 0.3 + 0.014  # within one tick's travel of 0.3 m
    assert 0.4 <= float(events[2][3]) < 0.4 + 0.014 and events[3][1] == events[2][1]
    total, x, y, heading = figures(rf"routine: 13 steps in {NUMBER} s, true pose \({NUMBER}, {NUMBER}, {NUMBER} deg\)",
                                   text)
    assert total == rows[12][2] and math.hypot(x - 1.4, y - 1.2) < 0.1 and abs(heading) < 1.0
    assert text.rstrip().endswith("commands intake_on lift_up intake_off score")


@pytest.mark.parametrize("name", NAMES)
def test_cpp_twin_prints_the_same_figures(name, outputs, tmp_path):
    directory = cpp_examples_dir()
    if directory is None or not (directory / name).is_file():
        where = f"in {directory}" if directory else "beside this tread package"
        if "TREAD_EXAMPLES_BIN" in os.environ or strict():
            # `make test` and CI pass the build's examples directory: a missing twin there is
            # a broken build, not a reason to skip the comparison.
            pytest.fail(f"C++ example {name} not built {where} (TREAD_EXAMPLES_BIN="
                        f"{os.environ.get('TREAD_EXAMPLES_BIN', 'unset')})")
        pytest.skip(f"C++ examples not built {where} (set TREAD_EXAMPLES_BIN)")
    cpp_lines = run([str(directory / name)], tmp_path).splitlines()
    python_lines = outputs[name].splitlines()
    assert cpp_lines and python_lines[:len(cpp_lines)] == cpp_lines
