"""Choreo differential trajectories that change direction: split at the true sign change of the
velocity, zero speed there, no path driven against its own direction, and the samples followed
exactly by Trajectory.from_samples.

The trajectories are integrated here from a known speed v(t) and turn rate w(t) (x' = v cos h,
y' = v sin h, h' = w), so the true zero crossings of v are known in closed form and lie between
samples. They are written as Choreo version 1 / 3 .traj documents (the layout of the real files in
tests/data/real/choreo).
"""

import json
import math

import numpy as np
import pytest

import tread
from tread import importers

TRACK = 0.55
DT = 0.05  # s between samples, as Choreo's default targetDt


def integrate(v, w, duration, dt=DT, substeps=200):
    """Samples (t, x, y, heading, v, omega) of the motion every dt, integrated with RK4 substeps."""
    def f(t, state):
        return np.array([v(t) * math.cos(state[2]), v(t) * math.sin(state[2]), w(t)])

    times = np.arange(0.0, duration + 1e-12, dt)
    state = np.array([1.0, 2.0, 0.3])
    rows = []
    t = 0.0
    for target in times:
        h = (target - t) / substeps
        for _ in range(substeps if target > t else 0):
            k1 = f(t, state)
            k2 = f(t + h / 2, state + h / 2 * k1)
            k3 = f(t + h / 2, state + h / 2 * k2)
            k4 = f(t + h, state + h * k3)
            state = state + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += h
        t = target
        rows.append((target, *state, v(target), w(target)))
    return np.array(rows)


def traj_document(rows, waypoint_times, version=1, config=None, name="reversing"):
    samples = []
    for t, x, y, h, v, w in rows:
        samples.append({"t": t, "x": x, "y": y, "heading": h, "vl": v - w * TRACK / 2, "vr": v + w * TRACK / 2,
                        "omega": w, "al": 0.0, "ar": 0.0, "fl": 0.0, "fr": 0.0})
    waypoints = []
    for time in waypoint_times:
        i = int(np.argmin(np.abs(rows[:, 0] - time)))
        waypoints.append({"x": rows[i, 1], "y": rows[i, 2], "heading": rows[i, 3], "intervals": 20, "split": False,
                          "fixTranslation": True, "fixHeading": True, "overrideIntervals": False})
    trajectory = {"sampleType": "Differential", "waypoints": [float(rows[int(np.argmin(np.abs(rows[:, 0] - tw))), 0])
                                                              for tw in waypoint_times],
                  "samples": samples, "splits": [0]}
    if config is not None:
        trajectory["config"] = config
    return {"name": name, "version": version, "snapshot": {"waypoints": waypoints, "constraints": [], "targetDt": DT},
            "params": {"waypoints": [], "constraints": [], "targetDt": {"exp": "0.05 s", "val": DT}},
            "trajectory": trajectory, "events": []}


def write(tmp_path, document, name="reversing.traj"):
    file = tmp_path / name
    file.write_text(json.dumps(document))
    return file


# Speed profiles: (v(t), true zero crossings, duration, waypoint times)
BETWEEN_WAYPOINTS = (lambda t: 1.6 * math.sin(math.pi * t / 1.37), [1.37], 2.6, [0.0, 2.6])
AT_A_WAYPOINT = (lambda t: 1.4 * math.sin(math.pi * t / 1.5), [1.5], 2.9, [0.0, 1.5, 2.9])
# From rest to rest, backing up between t = 1.13 s and 1.87 s, all within one segment.
TWICE_IN_ONE_SEGMENT = (lambda t: 1.5 * math.sin(math.pi * t / 3.0) * (t - 1.13) * (t - 1.87) / 0.6, None, 3.0,
                        [0.0, 3.0])
CASES = {"between waypoints": BETWEEN_WAYPOINTS, "at a waypoint": AT_A_WAYPOINT,
         "twice in one segment": TWICE_IN_ONE_SEGMENT}


def zero_crossings(v, duration):
    grid = np.linspace(0.0, duration, 200001)
    values = np.array([v(t) for t in grid])
    index = np.nonzero(values[:-1] * values[1:] < 0)[0]
    return [float(grid[i] - values[i] * (grid[i + 1] - grid[i]) / (values[i + 1] - values[i])) for i in index]


def imported(tmp_path, case, **options):
    v, _, duration, waypoint_times = CASES[case]
    rows = integrate(v, lambda t: 0.8 * math.cos(0.9 * t), duration)
    file = write(tmp_path, traj_document(rows, waypoint_times))
    return rows, file, importers.load(file, **options)


@pytest.mark.parametrize("case", list(CASES))
def test_the_split_is_at_the_true_sign_change_of_the_velocity(tmp_path, case):
    v, _, duration, _ = CASES[case]
    rows, _, result = imported(tmp_path, case)
    truth = zero_crossings(v, duration)
    assert len(truth) == (2 if case == "twice in one segment" else 1)
    pieces = result.metadata["pieces"]
    assert len(pieces) == len(truth) + 1
    for piece, crossing in zip(pieces[:-1], truth):
        # Linear interpolation of v between samples 0.05 s apart: within |v''| dt^2 / (8 |v'|).
        assert piece["t_end"] == pytest.approx(crossing, abs=2e-3)
        # ... and not at a sample: the crossing is between two of them (except at a waypoint, where
        # the speed is 0 at the sample itself).
        if case != "at a waypoint":
            assert min(abs(rows[:, 0] - piece["t_end"])) > 1e-3
    directions = [p["reversed"] for p in pieces]
    assert all(a != b for a, b in zip(directions[:-1], directions[1:]))


@pytest.mark.parametrize("case", list(CASES))
def test_no_path_holds_motion_against_its_own_direction(tmp_path, case):
    rows, _, result = imported(tmp_path, case)
    for piece, entry in zip(result.metadata["pieces"], result.raw["paths"]):
        inside = (rows[:, 0] > piece["t_start"]) & (rows[:, 0] < piece["t_end"])
        sign = -1.0 if entry.get("reversed") else 1.0
        assert np.all(sign * rows[inside, 4] > 0), entry["name"]


@pytest.mark.parametrize("case", list(CASES))
def test_every_direction_change_is_a_stop_and_the_route_plans(tmp_path, case):
    _, _, result = imported(tmp_path, case)
    paths = result.raw["paths"]
    for before, after in zip(paths[:-1], paths[1:]):
        assert before["constraints"]["end_velocity"] == 0.0
        assert after["constraints"]["start_velocity"] == 0.0
        assert before["waypoints"][-1] == after["waypoints"][0]
    built = result.build()
    for entry in paths:
        path = built[entry["name"]]
        assert path.reversed is bool(entry.get("reversed"))
        c = entry["constraints"]
        trajectory = tread.Trajectory.generate(
            path, tread.Constraints(max_velocity=2.0, max_acceleration=3.0, start_velocity=c["start_velocity"],
                                    end_velocity=c["end_velocity"]))
        speeds = trajectory.sample_many(np.linspace(0, trajectory.duration, 50))["velocity"]
        assert np.all(speeds * (-1 if path.reversed else 1) >= 0)


@pytest.mark.parametrize("case", list(CASES))
def test_the_short_backup_keeps_its_length(tmp_path, case):
    rows, _, result = imported(tmp_path, case, knot_spacing=0.2)
    built = result.build()
    for piece, entry in zip(result.metadata["pieces"], result.raw["paths"]):
        inside = (rows[:, 0] >= piece["t_start"]) & (rows[:, 0] <= piece["t_end"])
        driven = float(np.sum(np.hypot(np.diff(rows[inside, 1]), np.diff(rows[inside, 2]))))
        # The pieces' ends are interpolated states a fraction of a sample beyond the samples inside.
        assert built[entry["name"]].length >= driven - 0.01
        assert built[entry["name"]].length <= driven + 2 * 1.6 * DT


def test_a_version_3_file_carries_the_robots_limits(tmp_path):
    rows = integrate(BETWEEN_WAYPOINTS[0], lambda t: 0.5, 2.6)
    config = {"gearing": 8.45, "radius": 0.0762, "vmax": 628.3, "tmax": 1.2, "mass": 50.0, "inertia": 5.0,
              "cof": 1.2, "differentialTrackWidth": TRACK, "bumper": {"front": 0.4, "back": 0.4, "side": 0.35},
              "frontLeft": {"x": 0.3, "y": 0.3}, "backLeft": {"x": -0.3, "y": 0.3}}
    result = importers.load(write(tmp_path, traj_document(rows, [0.0, 2.6], version=3, config=config)))
    limits = result.raw["constraints"]
    assert limits["max_wheel_speed"] == pytest.approx(628.3 / 8.45 * 0.0762)
    assert limits["max_velocity"] == limits["max_wheel_speed"]
    assert limits["track_width"] == TRACK
    assert limits["max_acceleration"] == pytest.approx(min(2 * 1.2 * 8.45 / (0.0762 * 50.0), 1.2 * 9.80665))
    assert not any("live in the project" in w or "in the project (.chor)" in w for w in result.warnings)
    assert any("trajectory.config" in w for w in result.warnings)
    assert "Choreo 2026 (version 3)" in result.format


def test_a_version_1_file_says_its_limits_are_in_the_project(tmp_path):
    _, _, result = imported(tmp_path, "between waypoints")
    assert "constraints" not in result.raw
    assert any("(.chor)" in w and "no speed limits carried" in w for w in result.warnings)


@pytest.mark.parametrize("case", list(CASES))
def test_load_trajectory_follows_the_samples_exactly(tmp_path, case):
    v, _, duration, _ = CASES[case]
    rows, file, _ = imported(tmp_path, case)
    trajectory = importers.load_trajectory(file)
    assert trajectory.duration == pytest.approx(rows[-1, 0] - rows[0, 0], abs=1e-12)
    for t, x, y, h, speed, _w in rows:
        state = trajectory.sample(t)
        assert state.pose.x == pytest.approx(x, abs=1e-9)
        assert state.pose.y == pytest.approx(y, abs=1e-9)
        assert abs(math.remainder(state.pose.heading - h, 2 * math.pi)) < 1e-9
        assert state.velocity == pytest.approx(speed, abs=1e-9)
    for crossing in zero_crossings(v, duration):
        # Stopped at the interpolated crossing (within the interpolation error of the crossing time).
        near = trajectory.sample_many(np.linspace(crossing - 3e-3, crossing + 3e-3, 61))["velocity"]
        assert np.min(np.abs(near)) < 1e-9
    assert trajectory.sample(rows[0, 0]).left_velocity == pytest.approx(rows[0, 4], abs=1e-9)


def test_trajectory_from_samples_checks_its_input():
    with pytest.raises(ValueError, match="samples size"):
        tread.Trajectory.from_samples([0.0], [0.0], [0.0], [0.0], [0.0])
    with pytest.raises(ValueError, match=r"samples\[1\]\.t must be > the previous"):
        tread.Trajectory.from_samples([0.0, 0.0], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="never move"):
        tread.Trajectory.from_samples([0.0, 1.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    with pytest.raises(ValueError, match="same length"):
        tread.Trajectory.from_samples([0.0, 1.0], [0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])


def test_an_ungenerated_trajectory_says_so(tmp_path):
    document = traj_document(integrate(BETWEEN_WAYPOINTS[0], lambda t: 0.0, 1.0), [0.0, 1.0])
    document["trajectory"]["samples"] = []
    document["trajectory"]["sampleType"] = None
    with pytest.raises(importers.ImportFileError, match=r"trajectory\.samples: empty: an ungenerated Choreo v2025 "
                                                        r"\(version 1\) trajectory .*press Generate"):
        importers.load(write(tmp_path, document))


def test_a_turn_in_place_ends_one_path_and_starts_the_next(tmp_path):
    def v(t):
        if t < 1.2:
            return 1.2 * math.sin(math.pi * t / 1.2)
        return 0.0 if t < 1.8 else 1.2 * math.sin(math.pi * (t - 1.8) / 1.2)

    rows = integrate(v, lambda t: 1.5 if 1.2 <= t < 1.8 else 0.3, 3.0)
    result = importers.load(write(tmp_path, traj_document(rows, [0.0, 1.2, 1.8, 3.0])))
    first, second = result.raw["paths"]
    assert not first.get("reversed") and not second.get("reversed")
    assert first["constraints"]["end_velocity"] == 0.0 and second["constraints"]["start_velocity"] == 0.0
    i_stop, i_go = int(round(1.2 / DT)), int(round(1.8 / DT))
    assert first["waypoints"][-1][2] == pytest.approx(math.remainder(rows[i_stop, 3], 2 * math.pi), abs=1e-9)
    assert second["waypoints"][0][2] == pytest.approx(math.remainder(rows[i_go, 3], 2 * math.pi), abs=1e-9)
    assert any(w.startswith("the robot turns in place by 52 deg") for w in result.warnings), result.warnings
    result.build()
    # The samples' trajectory holds the stop (a Trajectory follows a path: the turn itself is not kept).
    trajectory = importers.load_trajectory(write(tmp_path, traj_document(rows, [0.0, 1.2, 1.8, 3.0]), "again.traj"))
    assert trajectory.sample(1.5).velocity == 0.0
    assert trajectory.sample(1.5).pose.x == pytest.approx(rows[i_stop, 1], abs=1e-9)


def test_speed_noise_at_a_stop_is_not_a_reversal(tmp_path):
    # At rest at the middle waypoint, the optimizer's speeds jitter around 0 (|v| <= 2e-4 m/s).
    def v(t):
        if 1.2 <= t < 1.5:
            return 2e-4 * math.sin(40 * t)
        return 1.2 * math.sin(math.pi * (t if t < 1.2 else t - 1.5) / 1.2)

    rows = integrate(v, lambda t: 0.0 if 1.2 <= t < 1.5 else 0.3, 2.7)
    result = importers.load(write(tmp_path, traj_document(rows, [0.0, 1.2, 2.7])))
    assert len(result.raw["paths"]) == 1 and not result.raw["paths"][0].get("reversed"), result.warnings
    result.build()
