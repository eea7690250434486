import math
import re

import numpy as np
import pytest

import tread


def simulate(pid, setpoint=1.0, ticks=2000, dt=0.01, gain=1.0, tau=1.0, umax=1.2):
    """Closes pid around dy/dt = (gain*u - y)/tau with |u| <= umax; returns the y trace."""
    y = 0.0
    ys = np.empty(ticks)
    decay = math.exp(-dt / tau)
    for k in range(ticks):
        u = max(-umax, min(umax, pid.update(setpoint, y, dt)))
        y = gain * u + (y - gain * u) * decay
        ys[k] = y
    return ys


def overshoot(ys, r=1.0):
    return max(0.0, (ys.max() - r) / r)


# ---- Pid ------------------------------------------------------------------------------------

def test_pid_update_returns_the_output_and_terms():
    pid = tread.Pid(kp=2.0, ki=1.0, kd=0.1, kf=0.5, output_min=-10.0, output_max=10.0)
    out = pid.update(1.0, 0.25, 0.01)
    t = pid.terms
    assert out == t.output
    assert t.p == pytest.approx(1.5)
    assert t.i == pytest.approx(0.0075)
    assert t.d == 0.0
    assert t.f == pytest.approx(0.5)
    assert out == pytest.approx(t.p + t.i + t.d + t.f)
    assert not t.saturated and not t.fault


def test_terms_are_a_snapshot_not_a_live_view():
    pid = tread.Pid(kp=1.0)
    pid.update(1.0, 0.0, 0.01)
    first = pid.terms
    pid.update(5.0, 0.0, 0.01)
    assert first.p == 1.0 and pid.terms.p == 5.0


def test_pid_defaults_to_clamping_and_accepts_enum_or_name():
    assert tread.Pid(kp=1.0).anti_windup == tread.AntiWindup.clamping
    for mode in tread.AntiWindup:
        assert tread.Pid(kp=1.0, anti_windup=mode).anti_windup == mode
        assert tread.Pid(kp=1.0, anti_windup=mode.name).anti_windup == mode


def test_pid_series_form_matches_parallel_with_converted_gains():
    series = tread.Pid.series(k=1.6, ti=0.8, td=0.05, kf=0.2, output_min=-2, output_max=2,
                              anti_windup="back_calculation", derivative_filter_time=0.02)
    gains = tread.to_parallel(tread.SeriesGains(k=1.6, ti=0.8, td=0.05, kf=0.2))
    parallel = tread.Pid(kp=gains.kp, ki=gains.ki, kd=gains.kd, kf=gains.kf, output_min=-2, output_max=2,
                         anti_windup="back_calculation", derivative_filter_time=0.02)
    rng = np.random.default_rng(1)
    for r, y in rng.uniform(-3, 3, size=(500, 2)):
        assert series.update(r, y, 0.01) == parallel.update(r, y, 0.01)
    assert series.gains == gains
    assert tread.to_series(gains).ti == pytest.approx(0.8)


def test_pid_series_without_integral():
    assert tread.Pid.series(k=2.0).gains.ki == 0.0
    assert tread.to_series(tread.PidGains(kp=2.0)).ti == math.inf


def test_anti_windup_cuts_overshoot_on_a_saturating_plant():
    runs = {mode: simulate(tread.Pid(kp=2.0, ki=3.0, output_min=-1.2, output_max=1.2, anti_windup=mode))
            for mode in ("none", "clamping", "back_calculation")}
    assert overshoot(runs["none"]) > 0.10
    assert overshoot(runs["clamping"]) < overshoot(runs["none"]) / 5
    assert overshoot(runs["back_calculation"]) < overshoot(runs["none"]) / 3


def test_derivative_on_measurement_has_no_setpoint_kick():
    on_measurement = tread.Pid(kp=1.0, kd=0.5, derivative_on="measurement")
    on_error = tread.Pid(kp=1.0, kd=0.5, derivative_on=tread.DerivativeOn.error)
    for pid in (on_measurement, on_error):
        pid.update(0.0, 0.0, 0.01)
        pid.update(1.0, 0.0, 0.01)
    assert on_measurement.terms.d == 0.0
    assert on_error.terms.d == pytest.approx(50.0)


def test_continuous_input_wraps_heading_error():
    pid = tread.Pid(kp=1.0, continuous_period=2 * math.pi)
    pid.update(math.pi - 0.1, -math.pi + 0.1, 0.01)
    assert pid.terms.error == pytest.approx(-0.2)


def test_bad_input_holds_the_output_and_sets_fault():
    pid = tread.Pid(kp=1.0)
    good = pid.update(1.0, 0.0, 0.01)
    assert pid.update(float("nan"), 0.0, 0.01) == good
    assert pid.terms.fault
    assert pid.update(1.0, 0.0, 0.0) == good
    assert pid.update(1.0, 0.0, 0.01) == good
    assert not pid.terms.fault


def test_reset_clears_the_state():
    pid = tread.Pid(kp=1.0, ki=1.0)
    pid.update(1.0, 0.0, 0.1)
    pid.reset()
    assert pid.terms == tread.Pid(kp=1.0).terms
    assert pid.terms.i == 0.0


def test_replay_returns_float64_and_bool_arrays():
    pid = tread.Pid(kp=2.0, ki=1.0, kd=0.05, output_min=-1, output_max=1)
    n = 50
    out = pid.replay(np.ones(n), np.linspace(0, 1.2, n), 0.01)
    assert set(out) == {"p", "i", "d", "f", "output", "error", "saturated", "fault"}
    for key in ("p", "i", "d", "f", "output", "error"):
        assert out[key].dtype == np.float64 and out[key].shape == (n,)
    assert out["saturated"].dtype == np.bool_
    assert out["saturated"][0] and not out["saturated"][-1]
    again = tread.Pid(kp=2.0, ki=1.0, kd=0.05, output_min=-1, output_max=1)
    manual = [again.update(1.0, y, 0.01) for y in np.linspace(0, 1.2, n)]
    np.testing.assert_array_equal(out["output"], manual)


def test_replay_with_dt_array_feedforward_and_schedule():
    schedule = tread.GainSchedule([(0.0, tread.PidGains(kp=1.0)), (1.0, tread.PidGains(kp=3.0))])
    pid = tread.Pid.scheduled(schedule)
    out = pid.replay(np.ones(3), np.zeros(3), np.full(3, 0.01), feedforward=np.array([0.0, 1.0, 2.0]),
                     scheduling_variable=np.array([0.0, 0.5, 1.0]))
    np.testing.assert_allclose(out["p"], [1.0, 2.0, 3.0])
    np.testing.assert_allclose(out["output"], [1.0, 3.0, 5.0])
    with pytest.raises(ValueError, match="setpoints and measurements must have the same length, got 3 and 2"):
        pid.replay(np.ones(3), np.zeros(2), 0.01)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"kp": -1.0}, "kp must be finite and in \\[0, 1e\\+06\\], got -1"),
        ({"ki": math.nan}, "ki must be finite and in \\[0, 1e\\+06\\], got nan"),
        ({"kd": math.inf}, "kd must be finite and in \\[0, 1e\\+06\\], got inf"),
        ({"kf": -0.5}, "kf must be finite and in \\[0, 1e\\+06\\], got -0.5"),
        ({"output_min": 1.0, "output_max": -1.0}, r"output_max must be > output_min \(1\), got -1"),
        ({"anti_windup": "sometimes"},
         "anti_windup must be one of none, clamping, back_calculation, unwind, got 'sometimes'"),
        ({"derivative_on": "setpoint"}, "derivative_on must be one of measurement, error, got 'setpoint'"),
        ({"tracking_time": -1.0}, re.escape("tracking_time must be finite and in [1e-06, 1e+06], got -1")),
        ({"integral_zone": 0.0}, re.escape("integral_zone must be in [1e-06, 1e+06] or inf (none), got 0")),
        ({"derivative_filter_time": -0.1}, re.escape("derivative_filter_time must be finite and in [0, 1e+06], got -0.1")),
        ({"setpoint_weight_p": 2.0}, r"setpoint_weight_p must be finite and in \[0, 1\], got 2"),
        ({"max_output_rate": 0.0}, re.escape("max_output_rate must be in [1e-06, 1e+06] or inf (no limit), got 0")),
        ({"continuous_period": -6.0}, re.escape("continuous_period must be in [1e-06, 1e+06] or 0 (not continuous), got -6")),
    ],
)
def test_pid_rejects_bad_config_naming_parameter_and_value(kwargs, message):
    with pytest.raises(ValueError, match=message):
        tread.Pid(**kwargs)


def test_series_rejects_bad_gains():
    with pytest.raises(ValueError, match=r"ti must be > 0 \(inf for no integral\), got 0"):
        tread.Pid.series(k=1.0, ti=0.0)
    with pytest.raises(ValueError, match="kp must be > 0 to express ki or kd in series form, got 0"):
        tread.to_series(tread.PidGains(ki=1.0))


# ---- GainSchedule ---------------------------------------------------------------------------

def test_gain_schedule_interpolates_and_clamps():
    s = tread.GainSchedule([(0.0, tread.PidGains(kp=4.0, kd=0.2)), (2.0, tread.PidGains(kp=1.5, kd=0.1))])
    assert s.gains_at(1.0).kp == pytest.approx(2.75)
    assert s.gains_at(1.0).kd == pytest.approx(0.15)
    assert s.gains_at(-5.0).kp == 4.0
    assert s.gains_at(50.0).kp == 1.5
    assert len(s) == 2 and s.entries[1][0] == 2.0


def test_gain_schedule_rejects_bad_tables():
    with pytest.raises(ValueError, match="schedule size must be >= 1, got 0"):
        tread.GainSchedule([])
    with pytest.raises(ValueError, match=r"schedule\[1\].key must be finite and > 1 \(the previous key\), got 0.5"):
        tread.GainSchedule([(1.0, tread.PidGains()), (0.5, tread.PidGains())])
    with pytest.raises(ValueError, match=r"schedule\[0\].kp must be finite and in \[0, 1e\+06\], got -1"):
        tread.GainSchedule([(0.0, tread.PidGains(kp=-1.0))])


def test_scheduled_pid_uses_the_interpolated_gains():
    s = tread.GainSchedule([(0.0, tread.PidGains(kp=1.0)), (2.0, tread.PidGains(kp=3.0))])
    pid = tread.Pid.scheduled(s, output_min=-12, output_max=12)
    assert pid.update(1.0, 0.0, 0.01, scheduling_variable=1.0) == pytest.approx(2.0)
    assert pid.gains.kp == pytest.approx(2.0)
    assert pid.schedule is not None and tread.Pid(kp=1.0).schedule is None


# ---- Feedforward ----------------------------------------------------------------------------

def test_motor_feedforward_scalar_and_bulk():
    ff = tread.MotorFeedforward(ks=0.5, kv=2.0, ka=0.3)
    assert ff.calculate(1.0, 0.5) == pytest.approx(0.5 + 2.0 + 0.15)
    assert ff.calculate(0.0, -1.0) == pytest.approx(-0.5 - 0.3)  # at rest: sign of a
    assert ff.calculate(0.0) == 0.0
    v = np.linspace(-1.0, 1.0, 5)
    a = np.full(5, 0.2)
    bulk = ff.calculate(v, a)
    assert bulk.dtype == np.float64 and bulk.shape == (5,)
    np.testing.assert_allclose(bulk, [ff.calculate(x, 0.2) for x in v])
    np.testing.assert_allclose(ff.calculate(v), [ff.calculate(x) for x in v])
    assert ff.calculate(ff.max_velocity(12.0, 1.0), 1.0) == pytest.approx(12.0)


def test_motor_feedforward_rejects_bad_gains():
    with pytest.raises(ValueError, match=r"kv must be finite and in \[0, 1e\+06\], got -2"):
        tread.MotorFeedforward(0.5, -2.0, 0.3)
    with pytest.raises(ValueError, match="velocity and acceleration must have the same length, got 3 and 2"):
        tread.MotorFeedforward(0.5, 2.0, 0.3).calculate(np.zeros(3), np.zeros(2))


def test_differential_feedforward_modes():
    ff = tread.DifferentialFeedforward(track_width=0.3, ks=0.6, kv_linear=2.4, ka_linear=0.5,
                                       kv_angular=0.9, ka_angular=0.2)
    straight = ff.calculate(1.0, 0.0, 2.0)
    assert straight.left == straight.right == pytest.approx(0.6 + 2.4 + 1.0)
    spin = ff.calculate(0.0, 2.0)
    assert spin.right == pytest.approx(0.6 + 1.8) and spin.left == pytest.approx(-spin.right)
    left, right = ff.calculate(np.array([1.0, 0.0]), np.array([0.0, 2.0]), np.array([2.0, 0.0]))
    np.testing.assert_allclose(left, [straight.left, spin.left])
    np.testing.assert_allclose(right, [straight.right, spin.right])
    wheel = tread.MotorFeedforward(0.5, 2.0, 0.3)
    per_side = tread.DifferentialFeedforward.from_wheel(wheel, 0.4).calculate_wheels(0.8, 1.4)
    assert tuple(per_side) == pytest.approx((wheel.calculate(0.8), wheel.calculate(1.4)))


def test_differential_feedforward_rejects_bad_config():
    with pytest.raises(ValueError, match=r"track_width must be finite and in \[0.01, 10\], got 0"):
        tread.DifferentialFeedforward(track_width=0.0)
    with pytest.raises(ValueError, match=r"ka_angular must be finite and in \[0, 1e\+06\], got -1"):
        tread.DifferentialFeedforward(track_width=0.3, ka_angular=-1.0)


# ---- Exit conditions ------------------------------------------------------------------------

def test_exit_conditions_report_the_reason():
    exits = tread.ExitConditions(error=tread.ErrorExit(0.01, 0.05), speed=tread.SpeedExit(0.01, 0.2),
                                 timeout=tread.TimeoutExit(1.0))
    reasons = [exits.update(0.0, 0.5, 0.01) for _ in range(6)]
    assert reasons[-2] == tread.ExitReason.none
    assert reasons[-1] == tread.ExitReason.error_within_tolerance
    assert exits.done

    stuck = tread.ExitConditions(speed=tread.SpeedExit(0.01, 0.1), timeout=tread.TimeoutExit(1.0))
    while stuck.update(0.5, 0.0, 0.01) == tread.ExitReason.none:
        pass
    assert stuck.reason == tread.ExitReason.speed_below_threshold

    late = tread.ExitConditions(timeout=tread.TimeoutExit(0.3))
    ticks = 0
    while not late.done:
        late.update(1.0, 1.0, 0.01)
        ticks += 1
    assert ticks == 30 and late.reason == tread.ExitReason.timeout
    assert late.timeout_exit.elapsed == pytest.approx(0.3) and late.error_exit is None
    late.reset()
    assert late.reason == tread.ExitReason.none


def test_exit_conditions_reject_bad_settings():
    with pytest.raises(ValueError, match=re.escape("tolerance must be finite and in [0, 1e+06], got -1")):
        tread.ErrorExit(-1.0, 0.1)
    with pytest.raises(ValueError, match=re.escape("timeout must be finite and in [1e-06, 1e+06], got 0")):
        tread.TimeoutExit(0.0)
    with pytest.raises(ValueError, match="ExitConditions needs at least one of error, speed or timeout"):
        tread.ExitConditions()


def test_slew_rate_limiter():
    ramp = tread.SlewRateLimiter(24.0)
    assert ramp.update(12.0, 0.01) == pytest.approx(0.24)
    with pytest.raises(ValueError, match=re.escape("max_rate must be in [1e-06, 1e+06] or inf (no limit), got 0")):
        tread.SlewRateLimiter(0.0)


# ---- Against WPILib's PIDController --------------------------------------------------------

def test_pid_matches_wpilib_pidcontroller_on_a_random_stream():
    controller = pytest.importorskip("wpimath.controller")
    dt = 0.02
    theirs = controller.PIDController(1.3, 0.7, 0.05, dt)
    theirs.setIntegratorRange(-0.4, 0.4)  # bounds ki * accumulated error
    theirs.setIZone(2.5)
    # Same law: D on the error, no output limits, the integrator range as max_integral.
    ours = tread.Pid(kp=1.3, ki=0.7, kd=0.05, anti_windup="none", derivative_on="error",
                     max_integral=0.4, integral_zone=2.5)
    rng = np.random.default_rng(4)
    stream = rng.uniform(-3.0, 3.0, size=(400, 2))
    for k, (r, y) in enumerate(stream):
        a = theirs.calculate(y, r)
        b = ours.update(r, y, dt)
        if k > 0:  # WPILib differentiates its first error against 0; tread starts with D = 0
            assert b == pytest.approx(a, rel=1e-12, abs=1e-12)


def test_continuous_pid_matches_wpilib_across_the_wrap():
    controller = pytest.importorskip("wpimath.controller")
    theirs = controller.PIDController(2.0, 0.0, 0.1, 0.01)
    theirs.enableContinuousInput(-math.pi, math.pi)
    ours = tread.Pid(kp=2.0, kd=0.1, derivative_on="error", continuous_period=2 * math.pi)
    headings = tread.wrap_angle  # measurement sweeps through +-pi
    for k in range(200):
        y = headings(3.0 + 0.01 * k)
        a = theirs.calculate(y, -3.0)
        b = ours.update(-3.0, y, 0.01)
        if k > 0:
            assert b == pytest.approx(a, rel=1e-9, abs=1e-9)


def test_motor_feedforward_matches_wpilib_at_constant_velocity():
    controller = pytest.importorskip("wpimath.controller")
    theirs = controller.SimpleMotorFeedforwardMeters(0.4, 2.2, 0.3)
    ours = tread.MotorFeedforward(0.4, 2.2, 0.3)
    for v in np.linspace(-3.0, 3.0, 13):
        assert ours.calculate(v, 0.0) == pytest.approx(theirs.calculate(v), abs=1e-12)
