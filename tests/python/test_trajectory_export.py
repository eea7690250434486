"""tread.trajectory_export: CSV, tread JSON and WPILib's trajectory JSON (read back by wpimath)."""

import io
import json
import math
import pathlib

import numpy as np
import pytest

import tread
from conftest import REAL
from tread import trajectory_export as export

POSES = [(0.0, 0.0, 0.0), (2.0, 1.0, 0.5), (4.0, 0.0, -0.3)]
LIMITS = dict(max_velocity=3.0, max_acceleration=2.5, max_centripetal_acceleration=2.0, track_width=0.6,
              max_wheel_speed=3.0)


@pytest.fixture(scope="module")
def trajectory():
    return tread.Trajectory.generate(tread.Path.quintic(POSES), tread.Constraints(**LIMITS))


def test_sample_times_end_exactly_at_the_duration(trajectory):
    times = export.sample_times(trajectory, 0.02)
    assert times[0] == 0.0 and times[-1] == trajectory.duration
    assert np.all(np.diff(times) > 0) and np.max(np.diff(times)) <= 0.02 + 1e-12
    for bad in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match=r"^dt must be finite and > 0, got "):
            export.sample_times(trajectory, bad)


def test_csv_has_a_header_and_one_exact_row_per_sample(trajectory):
    text = export.to_csv(trajectory, dt=0.05)
    header, *rows = text.splitlines()
    assert header.split(",") == [name for name, _ in export.COLUMNS]
    table = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    times = export.sample_times(trajectory, 0.05)
    assert table.shape == (times.size, len(export.COLUMNS))
    state = trajectory.sample(float(times[7]))
    assert table[7, 0] == state.t and table[7, 2] == state.x and table[7, 5] == state.velocity
    assert table[-1, 1] == pytest.approx(trajectory.length)


def test_json_holds_columns_units_and_figures(trajectory):
    document = json.loads(export.to_json(trajectory, dt=0.1))
    assert document["schema"] == export.JSON_SCHEMA
    assert document["duration"] == trajectory.duration
    assert document["jerk_free_duration"] == trajectory.jerk_free_duration
    assert document["units"]["velocity"] == "m/s"
    n = export.sample_times(trajectory, 0.1).size
    assert {name: len(values) for name, values in document["states"].items()} == {
        name: n for name, _ in export.COLUMNS}


def test_wpilib_json_has_pathweavers_layout(trajectory):
    real = REAL / "pathweaver"
    sample = json.loads(next(real.glob("*.wpilib.json")).read_text())[1]
    ours = json.loads(export.to_wpilib_json(trajectory, dt=0.02))[1]

    def shape(value):
        return {k: shape(v) for k, v in value.items()} if isinstance(value, dict) else type(value).__name__

    assert shape(ours) == shape(sample)


def test_wpimath_reads_back_what_we_write(trajectory):
    wpimath_trajectory = pytest.importorskip("wpimath.trajectory")
    text = export.to_wpilib_json(trajectory, dt=0.02)
    loaded = wpimath_trajectory.TrajectoryUtil.deserializeTrajectory(text)
    times = export.sample_times(trajectory, 0.02)
    states = loaded.states()
    assert len(states) == times.size
    assert loaded.totalTime() == pytest.approx(trajectory.duration, abs=1e-12)
    for i in (0, 10, len(states) // 2, len(states) - 1):
        ours = trajectory.sample(float(times[i]))
        assert states[i].t == pytest.approx(ours.t, abs=1e-12)
        assert states[i].velocity == pytest.approx(ours.velocity, abs=1e-12)
        assert states[i].pose.X() == pytest.approx(ours.x, abs=1e-12)
        assert states[i].pose.rotation().radians() == pytest.approx(ours.heading, abs=1e-12)
        assert states[i].curvature == pytest.approx(ours.curvature, abs=1e-12)
    # Between states WPILib's own interpolation stays on tread's motion: it carries the state's
    # acceleration (the step's mean, so it lands on the next state) over the step, so its speed
    # is off by at most how far tread's acceleration strays from that mean, times the time since
    # the state.
    for t in np.linspace(0.0, trajectory.duration, 37):
        theirs = loaded.sample(float(t))
        ours = trajectory.sample(float(t))
        i = min(int(np.searchsorted(times, t, side="right")) - 1, len(times) - 2)
        start, end = float(times[i]), float(times[i + 1])
        inside = trajectory.sample_many(np.linspace(start, end, 101))
        mean = (inside["velocity"][-1] - inside["velocity"][0]) / (end - start)
        bound = float(np.max(np.abs(inside["acceleration"] - mean))) * (t - start)
        assert abs(theirs.velocity - ours.velocity) <= bound + 1e-9
        assert math.hypot(theirs.pose.X() - ours.x, theirs.pose.Y() - ours.y) < 2e-3


def test_wpilib_json_keeps_reversed_signs():
    wpimath_trajectory = pytest.importorskip("wpimath.trajectory")
    path = tread.Path.quintic([(2.0, 0.0, math.pi), (0.0, 1.0, math.pi)], reversed=True)
    trajectory = tread.Trajectory.generate(path, tread.Constraints(**LIMITS))
    loaded = wpimath_trajectory.TrajectoryUtil.deserializeTrajectory(export.to_wpilib_json(trajectory, 0.02))
    middle = loaded.sample(trajectory.duration / 2)
    assert middle.velocity < 0
    assert middle.pose.rotation().radians() == pytest.approx(trajectory.sample(trajectory.duration / 2).heading,
                                                             abs=1e-2)
