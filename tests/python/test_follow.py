"""tread.Follower from Python: configuration errors, tick-by-tick and bulk runs on
tread.DrivetrainSim, telemetry as numpy arrays and CSV, and every tick-time fault injected
between the simulator and the follower."""

import math

import numpy as np
import pytest

import tread

ROBOT = tread.DrivetrainParams.frc_kitbot()
DT = 0.01


def config(**overrides):
    c = tread.FollowerConfig(track_width=ROBOT.track_width, feedforward=tread.model_feedforward(ROBOT),
                             wheel_pid=tread.PidGains(kp=2.0), **overrides)
    c.pursuit.max_wheel_speed = 3.0
    return c


def plan(path):
    return tread.Trajectory.generate(path, tread.Constraints(
        max_velocity=3.0, max_acceleration=2.5, max_centripetal_acceleration=2.0,
        track_width=ROBOT.track_width, max_wheel_speed=3.0))


def s_curve():
    return tread.Path.quintic([(0.0, 0.0, 0.0), (3.0, 2.0, 0.0)])


def rig(path=None, sensors=None, follower_config=None, offset=(0.0, 0.0, 0.0)):
    path = path or s_curve()
    trajectory = plan(path)
    start = trajectory.start_state.pose
    pose = tread.Pose2(start.x + offset[0], start.y + offset[1], start.heading + offset[2])
    sim = tread.DrivetrainSim(ROBOT, sensors or tread.SensorParams(), pose)
    first = sim.step(0.0, 0.0, 0.0).sensors
    follower = tread.Follower(path, trajectory, follower_config or config(), initial_pose=pose,
                              left_distance=first.left_distance, right_distance=first.right_distance,
                              heading=first.heading)
    return path, trajectory, sim, follower, first


def tick_loop(follower, sim, readings, max_time, tamper=None):
    """A Python loop: the follower reads the sensors, optionally tampered with, and drives sim."""
    records, truth = [], []
    for k in range(int(max_time / DT)):
        left, right, heading = readings.left_distance, readings.right_distance, readings.heading
        lv, rv, dt = readings.left_velocity, readings.right_velocity, DT
        if tamper:
            left, right, heading, lv, dt = tamper(k, left, right, heading, lv, dt)
        rec = follower.update(left, right, dt, heading=heading, left_velocity=lv, right_velocity=rv)
        records.append(rec)
        step = sim.step(rec.left_voltage, rec.right_voltage, DT)
        readings = step.sensors
        truth.append(step.state)
        if follower.done and abs(step.state.velocity) < 0.01:
            break
    return records, truth


def assert_safe(voltages):
    v = np.asarray(voltages, dtype=float)
    assert np.all(np.isfinite(v)) and np.all(np.abs(v) <= ROBOT.battery_voltage)


def test_config_errors_name_the_field():
    path = s_curve()
    trajectory = plan(path)
    cases = {
        "track_width must be finite and in [0.01, 10], got 0": dict(track_width=0.0),
        "pursuit.lookahead.distance must be finite and in [1e-06, 1e+06], got 0": dict(
            pursuit=dict(lookahead=tread.LookaheadConfig(distance=0.0))),
        "pursuit.track_width must be 0 (inherit) or track_width (0.56), got 0.5": dict(pursuit=dict(track_width=0.5)),
        "feedforward.kv_linear must be finite and in [0, 1e+06], got -1": dict(
            feedforward=dict(tread.model_feedforward(ROBOT), kv_linear=-1.0)),
        "wheel_pid.kp must be finite and in [0, 1e+06], got nan": dict(wheel_pid=dict(kp=math.nan)),
        "odometry.max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 0": dict(odometry=dict(max_wheel_step=0.0)),
        "battery_voltage must be finite and in [1, 1000], got 0": dict(battery_voltage=0.0),
        "max_rejected_readings must be >= 1, got 0": dict(max_rejected_readings=0),
    }
    for message, fields in cases.items():
        c = config()
        for name, value in fields.items():
            if name == "pursuit":
                for key, v in value.items():
                    setattr(c.pursuit, key, v)
            else:
                setattr(c, name, value)
        with pytest.raises(ValueError) as error:
            tread.Follower(path, trajectory, c)
        assert str(error.value) == message
    with pytest.raises(TypeError, match="unexpected keyword argument 'trackwidth'"):
        tread.FollowerConfig(trackwidth=0.5)
    with pytest.raises(ValueError, match="feedforward has no field 'kv'"):
        tread.FollowerConfig(feedforward=dict(kv=1.0))
    with pytest.raises(ValueError, match=r"^initial_pose.x must be finite, got nan$"):
        tread.Follower(path, trajectory, config(), initial_pose=(math.nan, 0.0, 0.0))
    with pytest.raises(ValueError, match=r"^initial_readings.left_distance must be finite, got inf$"):
        tread.Follower(path, trajectory, config(), left_distance=math.inf)


def test_config_round_trips_its_fields():
    gains = tread.model_feedforward(ROBOT)
    c = tread.FollowerConfig(track_width=0.56, feedforward=gains, odometry=dict(max_wheel_step=0.2),
                             pursuit=dict(timing="spatial", max_wheel_speed=2.5), telemetry_capacity=10)
    assert c.feedforward["kv_linear"] == gains["kv_linear"]
    assert c.odometry.max_wheel_step == 0.2
    assert c.pursuit.timing == tread.PursuitTiming.spatial and c.pursuit.max_wheel_speed == 2.5
    assert c.telemetry_capacity == 10
    c.feedforward = tread.DifferentialFeedforward(**gains)
    assert c.feedforward["ka_angular"] == pytest.approx(gains["ka_angular"])
    c.validate()


def test_wheel_pid_config_reaches_the_wheel_loops():
    c = config(wheel_pid_config={"anti_windup": "back_calculation", "integral_zone": 0.5,
                                 "output_min": -4.0, "output_max": 4.0})
    options = c.wheel_pid_config
    assert options["anti_windup"] == "back_calculation" and options["integral_zone"] == 0.5
    assert (options["output_min"], options["output_max"]) == (-4.0, 4.0) and options["tracking_time"] is None
    c.wheel_pid_config = {"derivative_on": tread.DerivativeOn.error, "tracking_time": 0.2}
    assert c.wheel_pid_config["derivative_on"] == "error" and c.wheel_pid_config["tracking_time"] == 0.2
    assert c.wheel_pid_config["integral_zone"] == 0.5  # a partial dict keeps the other options
    # The limits bound the voltage the follower commands (feedforward included): the robot still
    # gets there, never above 4 V, where the default follower uses more.
    path, trajectory, sim, follower, first = rig(follower_config=c)
    records, truth = tick_loop(follower, sim, first, trajectory.duration + 3.0)
    voltages = np.abs([r.left_voltage for r in records] + [r.right_voltage for r in records])
    assert voltages.max() <= 4.0 + 1e-12
    _, free_trajectory, free_sim, free, free_first = rig()
    free_records, _ = tick_loop(free, free_sim, free_first, free_trajectory.duration + 3.0)
    assert max(abs(r.left_voltage) for r in free_records) > 4.0
    with pytest.raises(ValueError, match=r"wheel_pid_config\.anti_windup must be one of 'none', 'clamping', "
                                         r"'back_calculation', 'unwind', got 'nope'"):
        config(wheel_pid_config={"anti_windup": "nope"})
    with pytest.raises(ValueError, match=r"wheel_pid_config has no field 'kp'"):
        config(wheel_pid_config={"kp": 1.0})
    with pytest.raises(ValueError, match=r"wheel_pid_config\.output_max must be > output_min \(5\), got -5"):
        config(wheel_pid_config={"output_min": 5.0, "output_max": -5.0}).validate()


def test_tick_by_tick_on_the_simulator():
    path, trajectory, sim, follower, first = rig()
    records, truth = tick_loop(follower, sim, first, trajectory.duration + 3.0)
    assert follower.done and follower.exit_reason == tread.ExitReason.error_within_tolerance
    errors = [path.closest(s.pose.x, s.pose.y).cross_track_error for s in truth]
    assert math.sqrt(np.mean(np.square(errors))) < 0.002
    end = truth[-1].pose
    assert math.hypot(end.x - 3.0, end.y - 2.0) < 0.005
    assert abs(records[-1].time - trajectory.duration) < 0.2
    assert_safe([r.left_voltage for r in records] + [r.right_voltage for r in records])
    rec = records[100]
    assert isinstance(rec.pursuit, tread.PursuitOutput) and isinstance(rec.odometry, tread.OdometryOutput)
    assert rec.left_target_velocity == rec.pursuit.left_velocity
    assert rec.x == rec.odometry.pose.x


def test_update_from_sensors_and_a_trajectory_alone():
    path = s_curve()
    trajectory = plan(path)
    sim = tread.DrivetrainSim(ROBOT, tread.SensorParams(), trajectory.start_state.pose)
    readings = sim.step(0.0, 0.0, 0.0).sensors
    follower = tread.Follower(trajectory, config())
    for _ in range(600):
        rec = follower.update_from_sensors(readings, DT)
        readings = sim.step(rec.left_voltage, rec.right_voltage, DT).sensors
        if follower.done:
            break
    assert follower.exit_reason == tread.ExitReason.error_within_tolerance


def test_telemetry_is_numpy_arrays_and_csv(tmp_path):
    c = config(telemetry_capacity=64)
    path, trajectory, sim, follower, first = rig(follower_config=c)
    records, _ = tick_loop(follower, sim, first, 1.0)
    arrays = follower.telemetry()
    assert list(arrays) == tread.telemetry_columns()
    assert all(len(a) == 64 for a in arrays.values())
    assert follower.telemetry_dropped == len(records) - 64
    assert arrays["time"].dtype == np.float64 and arrays["state"].dtype == np.int64
    assert arrays["done"].dtype == np.bool_
    kept = records[-64:]
    assert np.array_equal(arrays["time"], [r.time for r in kept])
    assert np.array_equal(arrays["left_voltage"], [r.left_voltage for r in kept])
    assert np.array_equal(arrays["cross_track_error"], [r.pursuit.cross_track_error for r in kept])
    target = tmp_path / "run.csv"
    follower.write_telemetry_csv(str(target))
    header = target.read_text().splitlines()[0].split(",")
    assert header == tread.telemetry_columns()
    table = np.genfromtxt(target, delimiter=",", skip_header=1)
    assert table.shape == (64, len(header))
    assert np.array_equal(table[:, header.index("left_voltage")], arrays["left_voltage"])
    assert np.array_equal(table[:, header.index("done")], arrays["done"].astype(float))


def test_run_closed_loop_runs_in_cpp_and_returns_truth():
    path, trajectory, sim, follower, _ = rig()
    out = tread.run_closed_loop(follower, sim, DT, trajectory.duration + 5.0)
    assert set(tread.telemetry_columns()) <= set(out)
    for key in ("true_x", "true_y", "true_heading", "true_cross_track_error", "sim_time"):
        assert out[key].dtype == np.float64 and len(out[key]) == len(out["time"])
    assert follower.done and out["done"][-1]
    rms = math.sqrt(np.mean(out["true_cross_track_error"] ** 2))
    assert rms < 0.002
    assert math.hypot(out["true_x"][-1] - 3.0, out["true_y"][-1] - 2.0) < 0.005
    finish = out["time"][np.argmax(out["done"])]
    assert abs(finish - trajectory.duration) < 0.2
    with pytest.raises(ValueError, match=r"^dt must be within \[1e-6, 1\] s \(kMinDt, kMaxDt\), got 0$"):
        tread.run_closed_loop(follower, sim, 0.0, 1.0)


def test_faults_non_finite_and_jumping_readings_are_flagged_and_ridden_out():
    path, trajectory, sim, follower, first = rig()

    def tamper(k, left, right, heading, lv, dt):
        if 80 <= k < 83:
            left = math.nan
        if k == 120:
            right += 2.0  # a 2 m glitch
        if k == 140:
            heading = math.inf
        if k == 150:
            lv = math.nan
        return left, right, heading, lv, dt

    records, truth = tick_loop(follower, sim, first, trajectory.duration + 3.0, tamper)
    nonfinite, jump = int(tread.OdometryFault.non_finite), int(tread.OdometryFault.jump)
    assert records[80].odometry_faults & nonfinite
    assert records[120].odometry_faults & jump
    assert records[140].odometry_faults & nonfinite
    assert math.isfinite(records[150].left_measured_velocity)
    assert follower.exit_reason == tread.ExitReason.error_within_tolerance
    assert math.hypot(truth[-1].pose.x - 3.0, truth[-1].pose.y - 2.0) < 0.006
    assert_safe([r.left_voltage for r in records] + [r.right_voltage for r in records])


def test_faults_bad_dt_is_rejected_and_lost_sensors_stop_the_robot():
    path, trajectory, sim, follower, first = rig(follower_config=config(max_rejected_readings=5))

    def tamper(k, left, right, heading, lv, dt):
        if k == 50:
            dt = 0.0
        if k == 51:
            dt = -0.01
        if k >= 100:
            right = math.nan  # the cable came out
        return left, right, heading, lv, dt

    records, _ = tick_loop(follower, sim, first, trajectory.duration + 3.0, tamper)
    assert records[50].input_rejected and records[51].input_rejected
    assert follower.state == tread.PursuitState.fault and follower.fault == tread.PursuitFault.sensor_lost
    assert records[-1].left_voltage == 0.0 and records[-1].right_voltage == 0.0
    assert_safe([r.left_voltage for r in records])


def test_faults_pushed_off_the_path_stops_with_a_clear_status():
    path, trajectory, sim, follower, first = rig(path=tread.Path.quintic([(0, 0, 0), (6, 0, 0)]))
    offsets = [0.0, 0.0]

    def tamper(k, left, right, heading, lv, dt):
        if k == 80:
            pose = sim.pose
            offsets[0], offsets[1] = left, right  # reset() zeroes the encoders
            sim.reset(tread.Pose2(pose.x, pose.y + 1.5, pose.heading))
            estimate = follower.pose  # the fix moves the estimate by the same shove
            follower.set_pose(tread.Pose2(estimate.x, estimate.y + 1.5, estimate.heading))
        return left + (offsets[0] if k > 80 else 0.0), right + (offsets[1] if k > 80 else 0.0), heading, lv, dt

    records, _ = tick_loop(follower, sim, first, trajectory.duration + 3.0, tamper)
    assert follower.fault == tread.PursuitFault.off_path
    assert follower.state == tread.PursuitState.fault and follower.done
    assert records[-1].left_voltage == 0.0


def test_faults_garbage_in_never_gives_a_non_finite_voltage():
    rng = np.random.default_rng(4)
    c = config(max_rejected_readings=10_000)
    c.pursuit.max_rejected_ticks = 10_000
    c.pursuit.max_deviation = math.inf
    path, trajectory, sim, follower, first = rig(follower_config=c)
    specials = [math.nan, math.inf, -math.inf, 1e300, 0.0]

    def tamper(k, left, right, heading, lv, dt):
        which = rng.integers(0, 8)
        value = specials[k % len(specials)]
        if which == 0:
            left = value
        elif which == 1:
            right = value
        elif which == 2:
            heading = value
        elif which == 3:
            lv = value
        elif which == 4:
            dt = value
        return left, right, heading, lv, dt

    records, _ = tick_loop(follower, sim, first, 5.0, tamper)
    assert_safe([r.left_voltage for r in records] + [r.right_voltage for r in records])
