"""tread's motions against LemLib's and EZ-Template's published methods, in the same simulator.

    PYTHONPATH=build/dev/python .venv/bin/python bench/bench_motions.py [--quick] [--seeds N] [--tune]

Every run drives tread's simulated VEX V5 drive (DrivetrainParams.vex_v5("blue"): 6.8 kg, 3.25 in
wheels at 450 rpm, 0.30 m track) with the sensors of the routine targets (300-tick encoders, IMU
noise 0.002 rad, rate noise 0.01 rad/s, drift 0.0005 rad/s, 10 ms latency), ticking every 10 ms,
over the same noise seeds for every method.

The peers are their documented algorithms, written here from the facts (no code copied):
- LemLib 0.5 `turnToHeading` and `swingToHeading`: a PID on the heading error in degrees (derivative
  per tick, integral reset outside the anti-windup range) whose output is motor power out of 127,
  ended by two exit ranges (small error 1 deg held 100 ms, large error 3 deg held 500 ms) or a
  timeout. The swing holds the locked side with the motor's hold mode (here a stiff position loop
  on that side's encoder, as the V5 motor's own hold is).
- LemLib 0.5 `moveToPose` (boomerang): the carrot point `target - lead * distance * heading`
  (default lead 0.6) until 7.5 in from the target, lateral and angular PIDs, the lateral slew, the
  slip-speed cap from the horizontal drift (2, the template's omni-wheel figure), angular priority,
  and the lateral and angular exit ranges.
- EZ-Template 3 `pid_drive_set` with slew: a PID per side on its encoder's travel in inches plus a
  heading PID on the IMU in degrees, the drive output clamped by the slew (a ramp from 70 to the
  drive speed over the first 3 in), exit on small error (1 in for 90 ms), big error (3 in for
  250 ms) or no velocity (500 ms), per side.

What each gets: the same readings (encoders, IMU) through the same pose estimate (a tread Chassis
with encoder odometry fed the same readings; the peers read its pose, as LemLib reads its
odometry), the same 10 ms loop, and the same battery: their power p out of 127 is p/127 * 12 V,
which is what PROS's motor `move(p)` commands. They use no feedforward or wheel velocity loop
(their published methods have none); tread's motions command wheel speeds through the chassis's
wheel loop with the motor model's feedforward. Gains: each peer runs twice, with the gains of its
own template project ("template") and with gains tuned for this robot in this simulator by a grid
search on other seeds ("tuned": the fastest median exit whose worst true error at rest is within the
peer's own small exit range; `--tune` re-runs the search). tread runs its defaults (heading kp 12,
distance kp 6, wheel kp 2) with the chassis settings of docs/routines.md; to a pose, its
move_to_pose both planned (the default) and as its own boomerang (lead 0.6).

Metrics, against the simulator's truth: exit (s from the start until the motion hands back, what
a routine waits), settled (s until the true error enters the band and stays in it through 1 s after
the exit: 0.5 deg for turns and swings, 1 cm for drives; "never" when it does not), error at rest
(|true error| 1 s after the exit), overshoot (largest true travel past the target). Medians over
the seeds, the worst in brackets; ratios are the peer's median over tread's. The routine is the
same four motions back to back, each started when the last one exits.
"""

from __future__ import annotations

import argparse
import itertools
import math
import statistics
import sys
from dataclasses import dataclass

import tread

DT = 0.01
INCH = 0.0254
POWER_TO_VOLTS = 12.0 / 127.0
TURN_BAND = math.radians(0.5)
DRIVE_BAND = 0.01
AFTER_EXIT = 1.0  # s watched after each exit


def v5_sensors(seed: int) -> tread.SensorParams:
    return tread.SensorParams(encoder_ticks_per_revolution=300, imu_heading_noise=0.002, imu_rate_noise=0.01,
                              imu_drift_rate=0.0005, latency=0.01, seed=seed)


def v5_chassis_config(robot: tread.DrivetrainParams) -> tread.ChassisConfig:
    return tread.ChassisConfig(
        drive=tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                   wheel_pid=tread.PidGains(kp=2.0), battery_voltage=robot.battery_voltage),
        max_wheel_speed=1.4, max_wheel_acceleration=5.0, max_wheel_jerk=60.0, sensor_latency=0.01)


class Rig:
    """The simulator, its readings, and a tread Chassis: tread's motions run on it; for a peer it is
    only the pose estimate (idle, its voltages unused)."""

    def __init__(self, seed: int):
        self.robot = tread.DrivetrainParams.vex_v5("blue")
        self.sim = tread.DrivetrainSim(self.robot, v5_sensors(seed))
        step = self.sim.step(0.0, 0.0, 0.0)
        self.sensors = step.sensors
        self.truth = step.state
        self.chassis = tread.Chassis(v5_chassis_config(self.robot), left_distance=self.sensors.left_distance,
                                     right_distance=self.sensors.right_distance, heading=self.sensors.heading)
        self.time = 0.0

    def read(self):
        """One tick of the pose estimate from the readings; returns the chassis's record."""
        return self.chassis.tick_from_sensors(self.sensors, DT)

    def drive(self, left_volts: float, right_volts: float) -> None:
        limit = self.robot.battery_voltage
        step = self.sim.step(max(-limit, min(limit, left_volts)), max(-limit, min(limit, right_volts)), DT)
        self.sensors = step.sensors
        self.truth = step.state
        self.time += DT

    def idle(self, seconds: float, trace: list) -> None:
        """0 V (what both tread and the peers command once a motion has ended), tracing the truth."""
        for _ in range(round(seconds / DT)):
            self.read()
            self.drive(0.0, 0.0)
            trace.append(self.truth)


# --- the peers' building blocks ---------------------------------------------------------------

class PeerPid:
    """A PID as LemLib and EZ-Template compute it: derivative and integral per loop tick (no dt)."""

    def __init__(self, kp: float, ki: float = 0.0, kd: float = 0.0, windup: float = 0.0, sign_flip_reset: bool = False):
        self.kp, self.ki, self.kd, self.windup, self.sign_flip_reset = kp, ki, kd, windup, sign_flip_reset
        self.integral = 0.0
        self.previous = 0.0

    def update(self, error: float) -> float:
        self.integral += error
        if self.sign_flip_reset and (error > 0) != (self.previous > 0):
            self.integral = 0.0
        if self.windup != 0.0 and abs(error) > self.windup:
            self.integral = 0.0
        derivative = error - self.previous
        self.previous = error
        return self.kp * error + self.ki * self.integral + self.kd * derivative


class RangeExit:
    """LemLib's ExitCondition: done once |input| has stayed within range for time s."""

    def __init__(self, error_range: float, time: float):
        self.range, self.time = error_range, time
        self.start = None
        self.done = False

    def update(self, value: float, now: float) -> bool:
        if abs(value) > self.range:
            self.start = None
        elif self.start is None:
            self.start = now
        elif now >= self.start + self.time - 1e-9:
            self.done = True
        return self.done


def lemlib_slew(target: float, current: float, max_change: float) -> float:
    if max_change == 0.0:
        return target
    return current + max(-max_change, min(max_change, target - current))


def held_side_volts(travel: float, speed: float) -> float:
    """The V5 motor's brake-hold mode, as a position loop on the held side's wheel travel (m)."""
    return -(400.0 * travel + 10.0 * speed)


@dataclass
class LemLibAngular:
    """LemLib's angular ControllerSettings (kP, kI, kD, anti-windup, exit ranges in deg and s, slew)."""
    kp: float = 2.0
    ki: float = 0.0
    kd: float = 10.0
    windup: float = 3.0
    small_error: float = 1.0
    small_time: float = 0.1
    large_error: float = 3.0
    large_time: float = 0.5
    slew: float = 0.0


@dataclass
class LemLibLateral:
    kp: float = 10.0
    ki: float = 0.0
    kd: float = 3.0
    windup: float = 3.0
    small_error: float = 1.0   # in
    small_time: float = 0.1
    large_error: float = 3.0   # in
    large_time: float = 0.5
    slew: float = 20.0


@dataclass
class EzDrive:
    """EZ-Template 3's example-project drive constants."""
    kp: float = 20.0
    ki: float = 0.0
    kd: float = 100.0
    heading_kp: float = 11.0
    heading_ki: float = 0.0
    heading_kd: float = 20.0
    small_time: float = 0.09
    small_error: float = 1.0   # in
    big_time: float = 0.25
    big_error: float = 3.0     # in
    velocity_time: float = 0.5
    slew_distance: float = 3.0  # in
    slew_min: float = 70.0
    speed: float = 110.0


# --- one motion of each method ----------------------------------------------------------------

@dataclass
class Outcome:
    exit: float                   # s from the start to the hand-back
    settled: float                # s until the true error stays within the band (inf: never)
    error_at_rest: float          # |true error| AFTER_EXIT s after the exit (deg or cm)
    overshoot: float              # largest true travel past the target (deg or cm, >= 0)
    end_pose: object = None       # the truth at rest


def measure_turn(trace: list, start_time: float, exit_time: float, start_heading: float, sweep: float) -> Outcome:
    unwrapped, last = start_heading, start_heading
    settled_at, overshoot, error = 0.0, 0.0, 0.0
    for s in trace:
        unwrapped += tread.angle_difference(s.pose.heading, last)
        last = s.pose.heading
        error = unwrapped - (start_heading + sweep)
        overshoot = max(overshoot, error if sweep > 0 else -error)
        if abs(error) > TURN_BAND:
            settled_at = s.time - start_time + DT
    return Outcome(exit=exit_time, settled=settled_at if abs(error) <= TURN_BAND else math.inf,
                   error_at_rest=math.degrees(abs(error)), overshoot=math.degrees(overshoot), end_pose=trace[-1].pose)


def measure_drive(trace: list, start_time: float, exit_time: float, start_pose, distance: float) -> Outcome:
    c, s_ = math.cos(start_pose.heading), math.sin(start_pose.heading)
    settled_at, overshoot, error = 0.0, 0.0, 0.0
    for s in trace:
        along = (s.pose.x - start_pose.x) * c + (s.pose.y - start_pose.y) * s_
        error = along - distance
        overshoot = max(overshoot, error if distance > 0 else -error)
        if abs(error) > DRIVE_BAND:
            settled_at = s.time - start_time + DT
    return Outcome(exit=exit_time, settled=settled_at if abs(error) <= DRIVE_BAND else math.inf,
                   error_at_rest=100.0 * abs(error), overshoot=100.0 * overshoot, end_pose=trace[-1].pose)


def run_tread(rig: Rig, start, timeout: float = 10.0) -> tuple[float, list]:
    """Starts a tread motion (start(chassis)) and ticks it to its exit; returns (exit s, truth trace)."""
    t0 = rig.time
    trace = []
    start(rig.chassis)
    while rig.chassis.is_in_motion and rig.time - t0 < timeout:
        record = rig.read()
        rig.drive(record.left_voltage, record.right_voltage)
        trace.append(rig.truth)
    return rig.time - t0, trace


def lemlib_turn(rig: Rig, target: float, gains: LemLibAngular, locked: str | None = None,
                timeout: float = 3.0) -> tuple[float, list]:
    """LemLib turnToHeading (locked None) or swingToHeading (locked 'left'/'right') to target rad."""
    pid = PeerPid(gains.kp, gains.ki, gains.kd, gains.windup)
    small = RangeExit(gains.small_error, gains.small_time)
    large = RangeExit(gains.large_error, gains.large_time)
    t0 = rig.time
    trace = []
    held_from = None
    previous_power = 0.0
    while rig.time - t0 < timeout and not small.done and not large.done:
        rig.read()
        pose = rig.chassis.pose
        now = rig.time - t0
        error = math.degrees(tread.angle_difference(target, pose.heading))  # CCW positive
        power = pid.update(error)
        large.update(error, now)
        small.update(error, now)
        power = max(-127.0, min(127.0, power))
        if abs(error) > 20.0:
            power = lemlib_slew(power, previous_power, gains.slew)
        previous_power = power
        volts = power * POWER_TO_VOLTS
        if locked is None:
            rig.drive(-volts, volts)
        else:
            s = rig.sensors
            side = s.left_distance if locked == "left" else s.right_distance
            speed = s.left_velocity if locked == "left" else s.right_velocity
            if held_from is None:
                held_from = side
            hold = held_side_volts(side - held_from, speed)
            # The free side turns the robot counter-clockwise when the right wheels drive forwards.
            if locked == "left":
                rig.drive(hold, volts)
            else:
                rig.drive(-volts, hold)
        trace.append(rig.truth)
    return rig.time - t0, trace


def ez_drive(rig: Rig, distance: float, gains: EzDrive, timeout: float = 5.0) -> tuple[float, list]:
    """EZ-Template pid_drive_set(distance, speed, slew_on=true), waited with pid_wait()."""
    target_in = distance / INCH
    s = rig.sensors
    left0, right0 = s.left_distance, s.right_distance
    held = rig.chassis.pose.heading
    sides = [PeerPid(gains.kp, gains.ki, gains.kd), PeerPid(gains.kp, gains.ki, gains.kd)]
    heading_pid = PeerPid(gains.heading_kp, gains.heading_ki, gains.heading_kd)
    sign = 1.0 if target_in >= 0 else -1.0
    slope = (sign * gains.slew_min - sign * gains.speed) / (sign * gains.slew_distance)
    slewing = [True, True]
    timers = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]  # small, big, velocity per side
    exited = [False, False]
    last_travels = [0.0, 0.0]
    t0 = rig.time
    trace = []
    while rig.time - t0 < timeout and not all(exited):
        rig.read()
        s = rig.sensors
        travels = [(s.left_distance - left0) / INCH, (s.right_distance - right0) / INCH]
        outputs = []
        for i in range(2):
            error = target_in - travels[i]
            out = sides[i].update(error)
            limit = gains.speed
            if slewing[i]:  # a line from slew_min at the start to speed slew_distance on
                to_go = sign * gains.slew_distance - travels[i]
                if (to_go > 0) != (sign > 0):
                    slewing[i] = False
                else:
                    limit = abs(slope * to_go + sign * gains.speed)
            outputs.append(max(-limit, min(limit, out)))
            derivative = travels[i] - last_travels[i]  # EZ's error - previous error, per tick
            last_travels[i] = travels[i]
            if not exited[i]:
                exited[i] = ez_exit(timers[i], abs(error), abs(derivative), gains)
        heading_error = -math.degrees(tread.angle_difference(held, rig.chassis.pose.heading))  # compass sense
        gyro = heading_pid.update(-heading_error)
        left, right = outputs[0] - gyro, outputs[1] + gyro
        faster = max(abs(left), abs(right))
        if faster > gains.speed:
            left, right = left * gains.speed / faster, right * gains.speed / faster
        rig.drive(left * POWER_TO_VOLTS, right * POWER_TO_VOLTS)
        trace.append(rig.truth)
    return rig.time - t0, trace


def ez_exit(timers: list, error: float, derivative: float, gains: EzDrive) -> bool:
    """EZ-Template's exit_condition for one side: small error, big error, no velocity (10 ms ticks)."""
    if error < gains.small_error:
        timers[0] += DT
        timers[1] = 0.0
        if timers[0] > gains.small_time + 1e-9:
            return True
    else:
        timers[0] = 0.0
    if error < gains.big_error:
        timers[1] += DT
        if timers[1] > gains.big_time + 1e-9:
            return True
    else:
        timers[1] = 0.0
    if derivative <= 0.05:
        timers[2] += DT
        if timers[2] > gains.velocity_time + 1e-9:
            return True
    else:
        timers[2] = 0.0
    return False


def lemlib_move_to_pose(rig: Rig, target, angular: LemLibAngular, lateral: LemLibLateral, lead: float = 0.6,
                        horizontal_drift: float = 2.0, timeout: float = 4.0) -> tuple[float, list]:
    """LemLib 0.5 moveToPose (boomerang) to target (x m, y m, heading rad), forwards, min speed 0."""
    tx, ty, th = target[0] / INCH, target[1] / INCH, target[2]
    lateral_pid = PeerPid(lateral.kp, lateral.ki, lateral.kd, lateral.windup)
    angular_pid = PeerPid(angular.kp, angular.ki, angular.kd, angular.windup)
    lat_small, lat_large = RangeExit(lateral.small_error, lateral.small_time), RangeExit(lateral.large_error, lateral.large_time)
    ang_small, ang_large = RangeExit(angular.small_error, angular.small_time), RangeExit(angular.large_error, angular.large_time)
    max_speed, close, lateral_settled = 127.0, False, False
    previous_lateral = 0.0
    t0 = rig.time
    trace = []
    while rig.time - t0 < timeout and ((not lateral_settled or (not ang_large.done and not ang_small.done)) or not close):
        rig.read()
        pose = rig.chassis.pose
        now = rig.time - t0
        x, y, theta = pose.x / INCH, pose.y / INCH, pose.heading
        distance = math.hypot(tx - x, ty - y)
        if distance < 7.5 and not close:  # settling: head for the target itself
            close = True
            max_speed = max(abs(previous_lateral), 60.0)
        if lat_large.done and lat_small.done:
            lateral_settled = True
        cx, cy = (tx, ty) if close else (tx - math.cos(th) * lead * distance, ty - math.sin(th) * lead * distance)
        to_carrot = math.atan2(cy - y, cx - x)
        angular_error = tread.angle_difference(theta, th if close else to_carrot)  # robot minus desired
        lateral_error = math.hypot(cx - x, cy - y)
        facing = math.cos(tread.angle_difference(theta, to_carrot))
        lateral_error *= facing if close else (1.0 if facing >= 0 else -1.0)
        lat_small.update(lateral_error, now)
        lat_large.update(lateral_error, now)
        ang_small.update(math.degrees(angular_error), now)
        ang_large.update(math.degrees(angular_error), now)
        lateral_out = lateral_pid.update(lateral_error)
        angular_out = angular_pid.update(math.degrees(angular_error))
        angular_out = max(-max_speed, min(max_speed, angular_out))
        lateral_out = max(-max_speed, min(max_speed, lateral_out))
        if not close:
            lateral_out = lemlib_slew(lateral_out, previous_lateral, lateral.slew)
        chord = math.hypot(cx - x, cy - y)
        curvature = 0.0 if chord == 0.0 else 2.0 * math.sin(tread.angle_difference(to_carrot, theta)) / chord
        if curvature != 0.0:  # the speed it can turn at without slipping (LemLib's units)
            slip = math.sqrt(horizontal_drift * (1.0 / abs(curvature)) * 9.8)
            lateral_out = max(-slip, min(slip, lateral_out))
        overturn = abs(angular_out) + abs(lateral_out) - max_speed
        if overturn > 0.0:
            lateral_out -= overturn if lateral_out > 0 else -overturn
        if not close:
            lateral_out = max(lateral_out, 0.0)
        previous_lateral = lateral_out
        left, right = lateral_out + angular_out, lateral_out - angular_out
        ratio = max(abs(left), abs(right)) / max_speed
        if ratio > 1.0:
            left, right = left / ratio, right / ratio
        rig.drive(left * POWER_TO_VOLTS, right * POWER_TO_VOLTS)
        trace.append(rig.truth)
    return rig.time - t0, trace


# --- the cases ----------------------------------------------------------------------------------

TURN_TARGET = math.radians(90.0)
DRIVE_DISTANCE = 0.6096  # 24 in, EZ-Template's example drive


def settle_rig(seed: int) -> Rig:
    rig = Rig(seed)
    rig.idle(0.1, [])  # the same 0.1 s at rest as the chassis tests
    return rig


def turn_case(method: str, seed: int, gains=None) -> Outcome:
    rig = settle_rig(seed)
    t0, start = rig.time, rig.truth.pose.heading
    if method == "tread":
        exit_time, trace = run_tread(rig, lambda c: c.turn_to_heading(TURN_TARGET))
    else:
        exit_time, trace = lemlib_turn(rig, TURN_TARGET, gains)
    rig.idle(AFTER_EXIT, trace)
    return measure_turn(trace, t0, exit_time, start, TURN_TARGET - start)


def swing_case(method: str, seed: int, gains=None) -> Outcome:
    rig = settle_rig(seed)  # swing to -90 deg holding the left side (ChassisSwing's first case)
    t0, start = rig.time, rig.truth.pose.heading
    if method == "tread":
        exit_time, trace = run_tread(rig, lambda c: c.swing_to_heading(-TURN_TARGET, "left"))
    else:
        exit_time, trace = lemlib_turn(rig, -TURN_TARGET, gains, locked="left")
    rig.idle(AFTER_EXIT, trace)
    return measure_turn(trace, t0, exit_time, start, -TURN_TARGET - start)


def drive_case(method: str, seed: int, gains=None) -> Outcome:
    rig = settle_rig(seed)
    t0, start = rig.time, rig.truth.pose
    if method == "tread":
        exit_time, trace = run_tread(rig, lambda c: c.drive_distance(DRIVE_DISTANCE))
    else:
        exit_time, trace = ez_drive(rig, DRIVE_DISTANCE, gains)
    rig.idle(AFTER_EXIT, trace)
    return measure_drive(trace, t0, exit_time, start, DRIVE_DISTANCE)


POSE_TARGET = (24 * INCH, 24 * INCH, math.radians(90.0))  # ahead and to the left, ending facing +y


def tread_move_to_pose(rig: Rig, target, lead=None) -> tuple[float, list]:
    """tread's move_to_pose: planned (plan_to_pose from the measured pose, tracked with pure
    pursuit, settling onto the heading), or with lead given tread's own boomerang."""
    return run_tread(rig, lambda c: c.move_to_pose(*target, lead=lead))


@dataclass
class PoseOutcome:
    exit: float
    settled: float        # s until within 1 cm and 1 deg for good (inf: never)
    position_error: float  # cm, at rest
    heading_error: float   # deg, at rest


def pose_case(method: str, seed: int, gains=None) -> PoseOutcome:
    rig = settle_rig(seed)
    t0 = rig.time
    if method == "tread":
        exit_time, trace = tread_move_to_pose(rig, POSE_TARGET)
    elif method == "tread boomerang":
        exit_time, trace = tread_move_to_pose(rig, POSE_TARGET, lead=0.6)
    else:
        exit_time, trace = lemlib_move_to_pose(rig, POSE_TARGET, gains["turn"], gains["lateral"])
    rig.idle(AFTER_EXIT, trace)
    settled_at, position, heading = 0.0, 0.0, 0.0
    for s in trace:
        position = math.hypot(s.pose.x - POSE_TARGET[0], s.pose.y - POSE_TARGET[1])
        heading = abs(tread.angle_difference(s.pose.heading, POSE_TARGET[2]))
        if position > DRIVE_BAND or heading > math.radians(1.0):
            settled_at = s.time - t0 + DT
    inside = position <= DRIVE_BAND and heading <= math.radians(1.0)
    return PoseOutcome(exit_time, settled_at if inside else math.inf, 100.0 * position, math.degrees(heading))


def pose_case_for_tuning(method: str, seed: int, lateral: LemLibLateral) -> Outcome:
    """pose_case with the tuned angular gains, as an Outcome for tune() (error at rest in cm)."""
    o = pose_case(method, seed, {"turn": TUNED["turn"], "lateral": lateral})
    return Outcome(exit=o.exit, settled=o.settled, error_at_rest=o.position_error, overshoot=0.0)


def pose_rows(seeds) -> list[str]:
    methods = [("tread move_to_pose (planned)", "tread", None),
               ("tread move_to_pose(lead=0.6) (tread's boomerang)", "tread boomerang", None),
               ("LemLib moveToPose (boomerang, lead 0.6), template gains", "peer",
                {"turn": TEMPLATE["turn"], "lateral": TEMPLATE["lateral"]}),
               ("LemLib moveToPose (boomerang, lead 0.6), tuned gains", "peer",
                {"turn": TUNED["turn"], "lateral": TUNED["lateral"]})]
    results = {name: [pose_case(kind, seed, gains) for seed in seeds] for name, kind, gains in methods}
    ours = results[methods[0][0]]
    rows = []
    for name, _, _ in methods:
        outs = results[name]
        exits, settled = [o.exit for o in outs], [o.settled for o in outs]
        rows.append(f"| {name} | {fmt(exits)} | {fmt(settled)} | {fmt([o.position_error for o in outs])} | "
                    f"{fmt([o.heading_error for o in outs])} | "
                    + ("-" if outs is ours else f"{ratio(exits, [o.exit for o in ours])} / {ratio(settled, [o.settled for o in ours])}")
                    + " |")
    return rows


# The routine: drive 24 in, turn to 90 deg, swing back to 0 deg holding the right side, drive back
# 24 in; each motion starts the tick its predecessor exits. Its end is judged against where the
# four motions put a perfect robot (ideal_routine_end).
def ideal_routine_end(track_width: float) -> tuple[float, float, float]:
    """(x, y, heading) after the routine: the swing about the right wheels (w/2 to the right of the
    centre, facing +y) takes the centre from (d, 0) to (d + w/2, w/2); the drive back to (w/2, w/2)."""
    return track_width / 2.0, track_width / 2.0, 0.0


def routine_case(method: str, seed: int, gains: dict | None = None) -> tuple[float, float, float]:
    """Total time (s) and the true end's position (cm) and heading (deg) error."""
    rig = settle_rig(seed)
    t0 = rig.time
    if method == "tread":
        run_tread(rig, lambda c: c.drive_distance(DRIVE_DISTANCE))
        run_tread(rig, lambda c: c.turn_to_heading(TURN_TARGET))
        run_tread(rig, lambda c: c.swing_to_heading(0.0, "right"))
        run_tread(rig, lambda c: c.drive_distance(-DRIVE_DISTANCE))
    else:
        ez_drive(rig, DRIVE_DISTANCE, gains["drive"])
        lemlib_turn(rig, TURN_TARGET, gains["turn"])
        lemlib_turn(rig, 0.0, gains["swing"], locked="right")
        ez_drive(rig, -DRIVE_DISTANCE, gains["drive"])
    total = rig.time - t0
    rig.idle(AFTER_EXIT, [])
    x, y, h = ideal_routine_end(rig.robot.track_width)
    p = rig.truth.pose
    return total, 100.0 * math.hypot(p.x - x, p.y - y), math.degrees(abs(tread.angle_difference(p.heading, h)))


# --- the peers' gains: as published, and tuned here ----------------------------------------------

TEMPLATE = {"turn": LemLibAngular(), "lateral": LemLibLateral(), "drive": EzDrive()}
# Found by `--tune` (a grid on seeds 101-105, none of them reported; each inside its grid): see tune().
TUNED = {"turn": LemLibAngular(kp=10.0, kd=80.0), "swing": LemLibAngular(kp=8.0, kd=60.0),
         "lateral": LemLibLateral(kp=15.0, kd=0.0), "drive": EzDrive(kp=30.0, kd=150.0)}


def tune(case, make, grid: dict, band: float, seeds=range(101, 106)):
    """The grid point with the fastest median exit whose worst error at rest is within band."""
    best = None
    for values in itertools.product(*grid.values()):
        gains = make(**dict(zip(grid, values)))
        outcomes = [case("peer", seed, gains) for seed in seeds]
        if max(o.error_at_rest for o in outcomes) > band:
            continue
        score = statistics.median(o.exit for o in outcomes)
        if best is None or score < best[0]:
            best = (score, gains)
    return best


# --- the report ---------------------------------------------------------------------------------

def summary(values: list[float]) -> tuple[float, float]:
    return statistics.median(values), max(values)


def fmt(values: list[float], digits: int = 2) -> str:
    if any(math.isinf(v) for v in values):
        finite = [v for v in values if not math.isinf(v)]
        never = len(values) - len(finite)
        med = statistics.median(values)
        return (f"{med:.{digits}f}" if not math.isinf(med) else "never") + f" ({never} never)"
    m, w = summary(values)
    return f"{m:.{digits}f} ({w:.{digits}f})"


def ratio(peer: list[float], ours: list[float]) -> str:
    a, b = statistics.median(peer), statistics.median(ours)
    if math.isinf(a) or math.isinf(b) or b == 0:
        return "-"
    return f"{a / b:.2f}x"


def table_rows(label: str, unit: str, case, seeds, methods) -> list[str]:
    results = {name: [case(kind, seed, gains) for seed in seeds] for name, kind, gains in methods}
    ours = results[methods[0][0]]
    rows = []
    for name, _, _ in methods:
        outs = results[name]
        exits = [o.exit for o in outs]
        settled = [o.settled for o in outs]
        rows.append(f"| {label} | {name} | {fmt(exits)} | {fmt(settled)} | {fmt([o.error_at_rest for o in outs], 3)} "
                    f"| {fmt([o.overshoot for o in outs], 3)} | "
                    + ("-" if outs is ours else f"{ratio(exits, [o.exit for o in ours])} / {ratio(settled, [o.settled for o in ours])}")
                    + " |")
    return rows


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20, help="noise seeds (default 20; --quick: 5)")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--tune", action="store_true", help="re-run the peers' gain search and print it")
    args = parser.parse_args(argv)
    n = 5 if args.quick else args.seeds
    seeds = range(1, n + 1)

    if args.tune:
        print("turn:", tune(turn_case, LemLibAngular, {"kp": [2.0, 4.0, 6.0, 8.0, 10.0, 12.0], "kd": [10.0, 30.0, 60.0, 80.0, 100.0, 130.0]}, 1.0))
        print("swing:", tune(swing_case, LemLibAngular, {"kp": [4.0, 6.0, 8.0, 10.0, 12.0, 16.0], "kd": [30.0, 45.0, 60.0, 80.0, 100.0, 130.0]}, 1.0))
        print("drive:", tune(drive_case, EzDrive, {"kp": [10.0, 20.0, 30.0, 40.0, 60.0], "kd": [50.0, 100.0, 150.0, 200.0, 300.0, 400.0]}, 2.54))
        print("move_to_pose lateral:", tune(pose_case_for_tuning, LemLibLateral,
                                            {"kp": [5.0, 10.0, 15.0, 20.0, 30.0], "kd": [0.0, 1.0, 3.0, 10.0, 20.0]}, 2.54))
        return 0

    print("## Motions: tread against LemLib's and EZ-Template's methods\n")
    print(f"Simulated VEX V5 drive with sensor noise and 10 ms latency, {n} noise seeds; median (worst). "
          "exit: s from the start until the motion hands back; settled: s until the true error stays within "
          "0.5 deg (turns) or 1 cm (drives); error and overshoot against the simulator's truth, deg or cm; "
          "ratio: the peer's median exit / settled over tread's. "
          "`PYTHONPATH=build/dev/python .venv/bin/python bench/bench_motions.py` (bench/bench_motions.py "
          "says what each method gets).\n")
    print("| motion | method | exit, s | settled, s | error at rest | overshoot | ratio exit / settled |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    rows += table_rows("turn_to_heading 90 deg", "deg", turn_case, seeds,
                       [("tread", "tread", None), ("LemLib turnToHeading, template gains", "peer", TEMPLATE["turn"]),
                        ("LemLib turnToHeading, tuned gains", "peer", TUNED["turn"])])
    rows += table_rows("swing_to_heading -90 deg, left held", "deg", swing_case, seeds,
                       [("tread", "tread", None), ("LemLib swingToHeading, template gains", "peer", TEMPLATE["turn"]),
                        ("LemLib swingToHeading, tuned gains", "peer", TUNED["swing"])])
    rows += table_rows("drive_distance 24 in", "cm", drive_case, seeds,
                       [("tread", "tread", None), ("EZ-Template pid_drive_set + slew, template gains", "peer", TEMPLATE["drive"]),
                        ("EZ-Template pid_drive_set + slew, tuned gains", "peer", TUNED["drive"])])
    print("\n".join(rows))

    print("\nThe routine: drive 24 in, turn to 90 deg, swing to 0 deg holding the right side, drive back 24 in, "
          "each motion started when the last one exits (the peers: EZ-Template's drive, LemLib's turn and swing).\n")
    print("| method | total time, s | end position error, cm | end heading error, deg | time ratio |")
    print("|---|---|---|---|---|")
    routine = {
        "tread": [routine_case("tread", seed) for seed in seeds],
        "peers, template gains": [routine_case("peer", seed, {"drive": TEMPLATE["drive"], "turn": TEMPLATE["turn"], "swing": TEMPLATE["turn"]}) for seed in seeds],
        "peers, tuned gains": [routine_case("peer", seed, TUNED) for seed in seeds],
    }
    ours = [r[0] for r in routine["tread"]]
    for name, runs in routine.items():
        times = [r[0] for r in runs]
        print(f"| {name} | {fmt(times)} | {fmt([r[1] for r in runs])} | {fmt([r[2] for r in runs])} | "
              + ("-" if name == "tread" else ratio(times, ours)) + " |")

    print("\nTo a pose: from rest at the origin facing +x to (24 in, 24 in) facing +y; settled: within 1 cm "
          "and 1 deg for good. The peer's angular gains are its turn's (LemLib shares one angular controller).\n")
    print("| method | exit, s | settled, s | position error at rest, cm | heading error at rest, deg | ratio exit / settled |")
    print("|---|---|---|---|---|---|")
    print("\n".join(pose_rows(seeds)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
