"""Python face of the odometry layer: types, shapes, dtypes, faults and ValueError messages."""

import math

import numpy as np
import pytest

import tread

Fault = tread.OdometryFault


# --- EncoderOdometry --------------------------------------------------------------------------

def test_update_returns_the_odometry_output_as_in_cpp():
    odometry = tread.EncoderOdometry(0.3, pose=(1.0, 2.0, 0.5))
    out = odometry.update(0.01, 0.01, 0.01)
    assert isinstance(out, tread.OdometryOutput)
    pose = out.pose
    assert isinstance(pose, tread.Pose2)
    assert pose.x == pytest.approx(1.0 + 0.01 * math.cos(0.5))
    assert out == odometry.output
    assert out.pose == pose == odometry.pose
    assert out.accepted and out.faults == Fault.none and out.consecutive_rejections == 0
    assert isinstance(out.velocity_robot, tread.Vec2)
    assert out.velocity_robot.x > 0.0  # filtered, so below 1 m/s after one tick
    for name in ("velocity_field", "acceleration_robot", "acceleration_field"):
        assert isinstance(getattr(out, name), tread.Vec2)
    assert isinstance(out.angular_velocity, float)
    assert isinstance(out.angular_acceleration, float)


def test_pose_may_be_a_pose2_or_a_tuple_and_the_heading_is_wrapped():
    a = tread.EncoderOdometry(0.3, pose=tread.Pose2(0.5, -1.0, 3 * math.pi / 2))
    b = tread.EncoderOdometry(0.3, pose=(0.5, -1.0, 3 * math.pi / 2))
    c = tread.EncoderOdometry(0.3, pose=[0.5, -1.0, 3 * math.pi / 2])
    assert a.pose == b.pose == c.pose
    assert a.pose.heading == pytest.approx(-math.pi / 2)
    assert tread.EncoderOdometry(0.3).pose == tread.Pose2()


def test_config_is_readable_and_defaults_come_from_cpp():
    odometry = tread.EncoderOdometry(0.42, max_wheel_step=0.1)
    assert odometry.config.track_width == 0.42
    assert odometry.config.max_wheel_step == 0.1
    assert odometry.config.max_heading_step == 1.0
    assert odometry.config.velocity_time_constant == 0.02
    assert odometry.config.acceleration_time_constant == 0.05


def test_unfiltered_velocity_is_the_step_over_dt():
    odometry = tread.EncoderOdometry(0.3, velocity_time_constant=0.0, acceleration_time_constant=0.0)
    odometry.update(0.01, 0.01, 0.02)
    assert odometry.output.velocity_robot.x == pytest.approx(0.5)
    odometry.update(0.03, 0.03, dt=0.02)
    assert odometry.output.velocity_robot.x == pytest.approx(1.0)
    assert odometry.output.acceleration_robot.x == pytest.approx(25.0)


def test_heading_from_imu_is_relative_to_the_reading_at_construction():
    odometry = tread.EncoderOdometry(0.3, pose=(0, 0, 0.5), heading=2.0)
    assert odometry.update(0.0, 0.0, 0.01, 2.3).pose.heading == pytest.approx(0.8)


def test_dt_comes_third_as_in_cpp_and_has_no_default():
    """The C++ order (left, right, dt, heading): a heading is never read as dt, or dt as one."""
    by_position = tread.EncoderOdometry(0.3, heading=0.0)
    by_name = tread.EncoderOdometry(0.3, heading=0.0)
    a = by_position.update(0.01, 0.012, 0.02, 0.005)
    b = by_name.update(0.01, 0.012, heading=0.005, dt=0.02)
    assert a == b and a.accepted and a.pose.heading == pytest.approx(0.005)
    assert a.velocity_robot.x == pytest.approx(b.velocity_robot.x)
    with pytest.raises(TypeError):
        tread.EncoderOdometry(0.3).update(0.01, 0.01)
    with pytest.raises(TypeError):
        tread.EncoderOdometry(0.3).run([0.01], [0.01])
    with pytest.raises(TypeError):
        tread.TrackingWheelOdometry(0.0, 0.1).update(0.01)


@pytest.mark.parametrize(
    "reading, dt, fault",
    [
        ((math.nan, 0.0, None), 0.01, Fault.non_finite),
        ((0.0, math.inf, None), 0.01, Fault.non_finite),
        ((0.0, 0.0, math.nan), 0.01, Fault.non_finite),
        ((2.0, 0.0, None), 0.01, Fault.jump),
        ((0.0, 0.0, 0.9), 0.01, Fault.jump),
        ((0.0, 0.0, None), 0.0, Fault.invalid_dt),
        ((0.0, 0.0, None), math.nan, Fault.invalid_dt),
        ((0.0, 0.0, None), 1e4, Fault.invalid_dt),
        ((0.0, 0.0, None), 5e-324, Fault.invalid_dt),
        ((0.0, 0.0, 1e300), 0.01, Fault.out_of_range),
        ((1e300, 0.0, None), 0.01, Fault.out_of_range),
    ],
)
def test_bad_readings_are_rejected_held_and_flagged(reading, dt, fault):
    odometry = tread.EncoderOdometry(0.3, pose=(1, 1, 0), heading=0.0, max_wheel_step=0.5,
                                     max_heading_step=0.5)
    left, right, heading = reading
    pose = odometry.update(left, right, dt, heading).pose
    assert pose == tread.Pose2(1, 1, 0)
    assert odometry.output.faults == fault
    assert fault in odometry.output.faults
    assert not odometry.output.accepted
    assert odometry.output.consecutive_rejections == 1


def test_faults_combine_as_flags():
    odometry = tread.EncoderOdometry(0.3)
    odometry.update(math.nan, 0.0, -1.0)
    faults = odometry.output.faults
    assert faults == Fault.non_finite | Fault.invalid_dt
    assert Fault.jump not in faults
    assert int(faults) == int(Fault.non_finite) + int(Fault.invalid_dt)


def test_set_pose_and_reset():
    odometry = tread.EncoderOdometry(0.3, velocity_time_constant=0.0)
    odometry.update(0.1, 0.1, 0.01)
    odometry.set_pose((5.0, 5.0, 0.0))
    assert odometry.pose == tread.Pose2(5.0, 5.0, 0.0)
    assert odometry.output.velocity_robot.x == pytest.approx(10.0)  # motion is kept
    odometry.reset(tread.Pose2(0.0, 0.0, 0.0))
    assert odometry.output.velocity_robot.x == 0.0  # at rest
    assert odometry.update(0.2, 0.2, 0.01).pose.x == pytest.approx(0.1)  # references kept
    odometry.reset((0.0, 0.0, 0.0), 0.0, 0.0)  # encoders re-zeroed
    assert odometry.update(0.05, 0.05, 0.01).pose.x == pytest.approx(0.05)


def test_run_returns_float64_poses_of_shape_n_by_3_matching_update():
    rng = np.random.default_rng(1)
    left = np.cumsum(rng.uniform(0, 0.02, 50))
    right = np.cumsum(rng.uniform(0, 0.02, 50))
    bulk = tread.EncoderOdometry(0.3).run(left, right, 0.01)
    assert bulk.shape == (50, 3) and bulk.dtype == np.float64
    one_by_one = tread.EncoderOdometry(0.3)
    expected = np.array([tuple(one_by_one.update(l, r, 0.01).pose) for l, r in zip(left, right)])
    np.testing.assert_array_equal(bulk, expected)
    # Lists, integer arrays and a per-tick dt array are accepted too.
    again = tread.EncoderOdometry(0.3).run(list(left), list(right), dt=np.full(50, 0.01))
    np.testing.assert_array_equal(again, bulk)
    assert tread.EncoderOdometry(0.3).run(np.arange(3), np.arange(3), 0.01).dtype == np.float64
    assert tread.EncoderOdometry(0.3).run([], [], 0.01).shape == (0, 3)


def test_run_outputs_returns_every_field_with_its_shape_and_dtype():
    odometry = tread.EncoderOdometry(0.3, heading=0.0)
    out = odometry.run_outputs([0.01, math.nan, 0.02], [0.01, 0.0, 0.02], 0.01,
                               headings=[0.0, 0.0, 0.01])
    shapes = {"pose": (3, 3), "velocity_robot": (3, 2), "velocity_field": (3, 2),
              "acceleration_robot": (3, 2), "acceleration_field": (3, 2),
              "angular_velocity": (3,), "angular_acceleration": (3,)}
    for key, shape in shapes.items():
        assert out[key].shape == shape and out[key].dtype == np.float64, key
    assert out["faults"].dtype == np.uint8 and out["accepted"].dtype == np.bool_
    assert list(out["faults"]) == [0, int(Fault.non_finite), 0]
    assert list(out["accepted"]) == [True, False, True]
    np.testing.assert_array_equal(out["pose"][2], tuple(odometry.pose))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"track_width": 0.0}, "track_width must be finite and in [0.01, 10], got 0"),
        ({"track_width": -1.0}, "track_width must be finite and in [0.01, 10], got -1"),
        ({"track_width": math.nan}, "track_width must be finite and in [0.01, 10], got nan"),
        ({"track_width": 0.3, "max_wheel_step": 0.0},
         "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 0"),
        ({"track_width": 0.3, "max_heading_step": -1.0},
         "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got -1"),
        ({"track_width": 0.3, "velocity_time_constant": -1.0},
         "velocity_time_constant must be finite and in [0, 1e+06], got -1"),
        ({"track_width": 0.3, "acceleration_time_constant": math.inf},
         "acceleration_time_constant must be finite and in [0, 1e+06], got inf"),
        ({"track_width": 0.3, "pose": (math.nan, 0, 0)}, "pose.x must be finite, got nan"),
        ({"track_width": 0.3, "left_distance": math.inf}, "left_distance must be finite, got inf"),
        ({"track_width": 0.3, "heading": math.nan}, "heading must be finite, got nan"),
    ],
)
def test_construction_errors_are_value_errors_with_the_cpp_message(kwargs, message):
    with pytest.raises(ValueError) as error:
        tread.EncoderOdometry(**kwargs)
    assert str(error.value) == message


def test_a_pose_of_the_wrong_type_is_a_type_error_naming_it():
    with pytest.raises(TypeError) as error:
        tread.EncoderOdometry(track_width=0.3, pose="origin")
    assert str(error.value) == "pose must be a tread.Pose2 or an (x, y, heading) tuple, got 'origin' (str)"
    with pytest.raises(TypeError, match=r"^pose must be a tread.Pose2 or an \(x, y, heading\) tuple, got \(1, 2\)"):
        tread.EncoderOdometry(track_width=0.3, pose=(1, 2))


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda o: o.run([0.0, 1.0], [0.0], 0.01), "right_distances must have length 2 (like left_distances), got 1"),
        (lambda o: o.run([[0.0, 1.0]], [0.0], 0.01), "left_distances must be a 1-D array, got shape (1, 2)"),
        (lambda o: o.run([0.0], [0.0], dt=[0.01, 0.01]), "dt must have length 1 (like left_distances), got 2"),
        (lambda o: o.run([0.0], [0.0], 0.01, headings=[]), "headings must have length 1 (like left_distances), got 0"),
        (lambda o: o.run(["a"], [0.0], 0.01), "left_distances must be an array of numbers"),
        (lambda o: o.set_pose((0, math.inf, 0)), "pose.y must be finite, got inf"),
        (lambda o: o.reset((0, 0, 0), 1.0), "left_distance and right_distance must be given together"),
        (lambda o: o.reset((0, 0, 0), heading=1.0), "heading needs left_distance and right_distance"),
        (lambda o: o.reset((0, 0, 0), 0.0, math.nan), "right_distance must be finite, got nan"),
    ],
)
def test_call_errors_are_value_errors_and_leave_the_state_alone(call, message):
    odometry = tread.EncoderOdometry(0.3)
    odometry.update(0.1, 0.1, 0.01)
    before = odometry.output
    with pytest.raises(ValueError) as error:
        call(odometry)
    assert str(error.value) == message
    assert odometry.output == before


# --- TrackingWheelOdometry --------------------------------------------------------------------

def circle_readings(n, dt, vx, vy, omega, offsets):
    """Exact readings on a constant-twist circle (odometry.md eq. 1-2) and the exact end pose."""
    t = np.arange(1, n + 1) * dt
    forward, lateral, rotation = vx * t, vy * t, omega * t
    o1, o2, f = offsets
    readings = {"parallel": forward - o1 * rotation,
                "second_parallel": forward - o2 * rotation if o2 is not None else None,
                "perpendicular": lateral + f * rotation if f is not None else None}
    T = n * dt
    end = tread.exp(tread.Twist2(vx * T, vy * T, omega * T))
    return readings, rotation, end


def test_tracking_wheels_trace_an_exact_circle_with_two_parallel_wheels():
    readings, _, end = circle_readings(500, 0.01, 1.0, 0.1, 1.4, (0.11, -0.09, -0.05))
    odometry = tread.TrackingWheelOdometry(0.11, -0.09, -0.05)
    assert odometry.has_wheel_heading
    poses = odometry.run(readings["parallel"], 0.01, readings["second_parallel"],
                         readings["perpendicular"])
    assert poses.shape == (500, 3) and poses.dtype == np.float64
    assert poses[-1] == pytest.approx(tuple(end), abs=1e-10)


def test_tracking_wheels_trace_an_exact_circle_with_one_wheel_and_an_imu():
    readings, rotation, end = circle_readings(500, 0.01, 0.8, -0.05, -1.1, (0.03, None, 0.07))
    imu = 1.0 + rotation  # the IMU's zero is not the field's
    odometry = tread.TrackingWheelOdometry(parallel_offset=0.03, perpendicular_offset=0.07,
                                           reading=tread.TrackingWheelReading(heading=1.0))
    assert not odometry.has_wheel_heading
    for i in range(500):
        pose = odometry.update(readings["parallel"][i], 0.01, perpendicular=readings["perpendicular"][i],
                               heading=imu[i]).pose
    assert tuple(pose) == pytest.approx(tuple(end), abs=1e-10)
    again = tread.TrackingWheelOdometry(parallel_offset=0.03, perpendicular_offset=0.07,
                                        reading=tread.TrackingWheelReading(heading=1.0))
    poses = again.run(readings["parallel"], 0.01, perpendicular=readings["perpendicular"], headings=imu)
    assert poses[-1] == pytest.approx(tuple(pose), abs=1e-15)


def test_tracking_wheels_without_imu_or_pair_report_missing_heading():
    odometry = tread.TrackingWheelOdometry(parallel_offset=0.0)
    assert odometry.update(0.01, 0.01).faults == Fault.missing_heading
    out = odometry.run_outputs([0.01, 0.02], 0.01, headings=[0.0, 0.0])
    assert list(out["accepted"]) == [True, True]


def test_tracking_wheel_config_and_reading_are_exposed():
    odometry = tread.TrackingWheelOdometry(0.1, -0.1, pose=(1, 0, 0),
                                           reading=tread.TrackingWheelReading(2.0, 3.0))
    assert odometry.config.second_parallel_offset == -0.1
    assert odometry.config.perpendicular_offset is None
    assert odometry.update(2.1, 0.01, 3.1).pose.x == pytest.approx(1.1)
    odometry.reset((0, 0, 0), tread.TrackingWheelReading(0.0, 0.0))
    # The C++ form: a TrackingWheelReading, then dt.
    assert odometry.update(tread.TrackingWheelReading(0.05, 0.05), 0.01).pose.x == pytest.approx(0.05)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"parallel_offset": math.nan}, "parallel_offset must be finite and in [-10, 10], got nan"),
        ({"parallel_offset": 0.1, "second_parallel_offset": 0.1},
         "second_parallel_offset must be at least 0.01 m from parallel_offset (0.1), got 0.1"),
        ({"perpendicular_offset": math.inf}, "perpendicular_offset must be finite and in [-10, 10], got inf"),
        ({"max_wheel_step": math.nan}, "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got nan"),
        ({"pose": (0, 0, math.nan)}, "pose.heading must be finite, got nan"),
        # (Built in the test, not at collection: an instance held by pytest until the interpreter
        # exits outlives the extension, and nanobind reports it as leaked.)
        ({"reading": lambda: tread.TrackingWheelReading(parallel=math.nan)},
         "reading.parallel must be finite, got nan"),
    ],
)
def test_tracking_wheel_construction_errors(kwargs, message):
    kwargs = {k: v() if callable(v) else v for k, v in kwargs.items()}
    with pytest.raises(ValueError) as error:
        tread.TrackingWheelOdometry(**kwargs)
    assert str(error.value) == message


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda o: o.update(0.0, 0.01), "second_parallel is required: the odometry has a second parallel wheel"),
        (lambda o: o.update(0.0, 0.01, 0.0), "perpendicular is required: the odometry has a perpendicular wheel"),
        (lambda o: o.run([0.0], 0.01, [0.0]), "perpendicular is required: the odometry has a perpendicular wheel"),
        (lambda o: o.run([0.0], 0.01, [0.0, 1.0], [0.0]),
         "second_parallel must have length 1 (like parallel), got 2"),
        (lambda o: o.reset((0, 0, 0), tread.TrackingWheelReading(perpendicular=math.inf)),
         "reading.perpendicular must be finite, got inf"),
    ],
)
def test_tracking_wheel_call_errors(call, message):
    odometry = tread.TrackingWheelOdometry(0.1, -0.1, 0.0)
    with pytest.raises(ValueError) as error:
        call(odometry)
    assert str(error.value) == message
    assert odometry.pose == tread.Pose2()


def test_tracking_wheel_reading_for_a_missing_wheel_is_an_error():
    odometry = tread.TrackingWheelOdometry(0.0)
    with pytest.raises(ValueError, match=r"^second_parallel given, but the odometry has no second "
                                         r"parallel wheel \(second_parallel_offset is None\)$"):
        odometry.update(0.0, 0.01, 0.0, heading=0.0)
    with pytest.raises(ValueError, match=r"^perpendicular given, but the odometry has no "
                                         r"perpendicular wheel \(perpendicular_offset is None\)$"):
        odometry.run([0.0], 0.01, perpendicular=[0.0], headings=[0.0])
