"""The physical ranges of Pid's options, the odometry configurations and the exit conditions
(docs/reliability.md) reach Python as ValueError with the C++ message."""
import math

import pytest

import tread

DENORMAL = 5e-324


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"output_min": -1e300}, "output_min must be in [-1e+06, 1e+06] or -inf (no limit), got -1e+300"),
        ({"output_max": 2e6}, "output_max must be in [-1e+06, 1e+06] or inf (no limit), got 2e+06"),
        ({"max_output_rate": DENORMAL}, "max_output_rate must be in [1e-06, 1e+06] or inf (no limit), got 5e-324"),
        ({"tracking_time": 1e7}, "tracking_time must be finite and in [1e-06, 1e+06], got 1e+07"),
        ({"unwind_tolerance": 1e300}, "unwind_tolerance must be finite and in [0, 1e+06], got 1e+300"),
        ({"integral_zone": DENORMAL}, "integral_zone must be in [1e-06, 1e+06] or inf (none), got 5e-324"),
        ({"max_integral": 1e200}, "max_integral must be in [0, 1e+06] or inf (none), got 1e+200"),
        ({"derivative_filter_time": 1e300}, "derivative_filter_time must be finite and in [0, 1e+06], got 1e+300"),
        ({"derivative_filter_n": DENORMAL}, "derivative_filter_n must be in [0.001, 1000] or 0 (unused), got 5e-324"),
        ({"kp": DENORMAL, "kd": 1.0, "derivative_filter_n": 10.0},
         "kp must be >= 1e-06 when derivative_filter_n is set and kd > 0, got 5e-324"),
        ({"setpoint_weight_d": math.nan}, "setpoint_weight_d must be finite and in [0, 1], got nan"),
        ({"continuous_period": 1e300}, "continuous_period must be in [1e-06, 1e+06] or 0 (not continuous), got 1e+300"),
    ],
)
def test_pid_options_out_of_range(kwargs, message):
    with pytest.raises(ValueError) as error:
        tread.Pid(**kwargs)
    assert str(error.value) == message


def test_pid_options_at_the_ends_of_their_ranges_are_accepted():
    pid = tread.Pid(kp=1e6, output_min=-1e6, output_max=1e6, max_output_rate=1e-6, integral_zone=1e6,
                    derivative_filter_n=1e-3, kd=1e6, continuous_period=1e-6)
    assert math.isfinite(pid.update(1e9, -1e9, 1.0))


def test_slew_rate_limiter_rate_out_of_range():
    with pytest.raises(ValueError) as error:
        tread.SlewRateLimiter(DENORMAL)
    assert str(error.value) == "max_rate must be in [1e-06, 1e+06] or inf (no limit), got 5e-324"


def test_gain_schedule_keys_out_of_range():
    with pytest.raises(ValueError) as error:
        tread.GainSchedule([(-1e300, tread.PidGains(kp=1.0)), (0.0, tread.PidGains(kp=2.0))])
    assert str(error.value) == "schedule[0].key must be finite and in [-1e+06, 1e+06], got -1e+300"


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"track_width": 1e300}, "track_width must be finite and in [0.01, 10], got 1e+300"),
        ({"track_width": DENORMAL}, "track_width must be finite and in [0.01, 10], got 5e-324"),
        ({"track_width": 0.3, "max_wheel_step": DENORMAL},
         "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 5e-324"),
        ({"track_width": 0.3, "max_heading_step": 7.0},
         "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got 7"),
        ({"track_width": 0.3, "velocity_time_constant": 1e300},
         "velocity_time_constant must be finite and in [0, 1e+06], got 1e+300"),
    ],
)
def test_encoder_odometry_config_out_of_range(kwargs, message):
    with pytest.raises(ValueError) as error:
        tread.EncoderOdometry(**kwargs)
    assert str(error.value) == message


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"parallel_offset": 1e300}, "parallel_offset must be finite and in [-10, 10], got 1e+300"),
        ({"parallel_offset": 0.1, "second_parallel_offset": -11.0},
         "second_parallel_offset must be finite and in [-10, 10], got -11"),
        ({"parallel_offset": 0.1, "second_parallel_offset": 0.1 + 1e-3},
         "second_parallel_offset must be at least 0.01 m from parallel_offset (0.1), got 0.101"),
        ({"perpendicular_offset": 20.0}, "perpendicular_offset must be finite and in [-10, 10], got 20"),
        ({"max_heading_step": DENORMAL},
         "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got 5e-324"),
        ({"acceleration_time_constant": 1e7}, "acceleration_time_constant must be finite and in [0, 1e+06], got 1e+07"),
    ],
)
def test_tracking_wheel_config_out_of_range(kwargs, message):
    with pytest.raises(ValueError) as error:
        tread.TrackingWheelOdometry(**kwargs)
    assert str(error.value) == message


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: tread.ErrorExit(1e300, 0.0), "tolerance must be finite and in [0, 1e+06], got 1e+300"),
        (lambda: tread.ErrorExit(0.01, 1e7), "duration must be finite and in [0, 1e+06], got 1e+07"),
        (lambda: tread.SpeedExit(1e300, 0.1), "max_speed must be finite and in [0, 1e+06], got 1e+300"),
        (lambda: tread.SpeedExit(0.1, -1.0), "duration must be finite and in [0, 1e+06], got -1"),
        (lambda: tread.TimeoutExit(DENORMAL), "timeout must be finite and in [1e-06, 1e+06], got 5e-324"),
        (lambda: tread.TimeoutExit(1e300), "timeout must be finite and in [1e-06, 1e+06], got 1e+300"),
    ],
)
def test_exit_conditions_out_of_range(build, message):
    with pytest.raises(ValueError) as error:
        build()
    assert str(error.value) == message
