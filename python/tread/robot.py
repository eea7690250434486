"""Robot configuration: the drivetrain, its sensors and its wheel-level control.

A robot comes from a preset (``Robot.frc_kitbot()``, ``Robot.vex_v5("blue")``) or from the
``robot`` section of a route file (docs/formats.md), which may also name a separate robot file.
"""

from __future__ import annotations

import dataclasses
import json
import pathlib
from typing import Any

from . import _core
from ._checks import loads_json

# Route-file fields that take the file's length unit; the rest of the robot section is SI.
_LENGTH_FIELDS = {"wheel_radius", "track_width", "slip_speed", "friction_smoothing_speed"}
# Sensor fields that take the file's angle unit (per second where it is a rate).
_ANGLE_FIELDS = {"imu_heading_noise", "imu_rate_noise", "imu_drift_rate", "imu_bias_random_walk"}
_MOTOR_PRESETS = ("cim", "neo", "falcon500", "kraken_x60")


@dataclasses.dataclass
class Robot:
    """A robot to simulate or drive.

    drivetrain: tread.DrivetrainParams. sensors: tread.SensorParams (None: perfect sensors).
    wheel_kp/ki/kd: per-wheel velocity PID gains (volts per m/s of wheel speed error).
    feedforward: keyword arguments of tread.DifferentialFeedforward; None uses the drivetrain's
    exact model feedforward (tread.model_feedforward). use_imu: heading from the IMU (else from
    the wheel encoders). follower: keyword overrides for tread's follower configuration.
    """

    drivetrain: Any
    sensors: Any = None
    wheel_kp: float = 2.0
    wheel_ki: float = 0.0
    wheel_kd: float = 0.0
    feedforward: dict[str, float] | None = None
    use_imu: bool = True
    follower: dict[str, Any] = dataclasses.field(default_factory=dict)

    @classmethod
    def frc_kitbot(cls, **drivetrain_overrides) -> "Robot":
        """The FRC kit-of-parts preset (2 CIMs per side, 10.71:1, 6 in wheels)."""
        return cls(_core.DrivetrainParams.frc_kitbot(**drivetrain_overrides))

    @classmethod
    def vex_v5(cls, cartridge: str = "blue", **drivetrain_overrides) -> "Robot":
        """A VEX V5 six-motor drive with the given cartridge ("red", "green", "blue")."""
        return cls(_core.DrivetrainParams.vex_v5(cartridge, **drivetrain_overrides))

    @property
    def track_width(self) -> float:
        """m."""
        return self.drivetrain.track_width

    def feedforward_gains(self) -> dict[str, float]:
        """Keyword arguments of tread.DifferentialFeedforward for this robot."""
        if self.feedforward is not None:
            return {"track_width": self.track_width, **self.feedforward}
        return _core.model_feedforward(self.drivetrain)

    def max_wheel_speed(self) -> float:
        """The fastest steady wheel speed on a full battery, m/s (from the model)."""
        return _core.model_max_wheel_speed(self.drivetrain)


def _motor(raw: Any, where: str):
    if isinstance(raw, str):
        name, _, cartridge = raw.partition(":")
        if name == "vex_v5":
            return _core.MotorParams.vex_v5(cartridge or "green")
        if name in _MOTOR_PRESETS:
            return getattr(_core.MotorParams, name)()
        raise ValueError(f"{where}.motor: unknown motor {raw!r}; use vex_v5:red|green|blue, "
                         f"{', '.join(_MOTOR_PRESETS)} or an object of motor figures")
    return _core.MotorParams(**raw)


def robot_from_config(raw: dict[str, Any], to_m: float = 1.0, to_rad: float = 1.0,
                      where: str = "robot") -> Robot:
    """A Robot from a route file's robot section (already schema-checked)."""
    drivetrain_raw = dict(raw.get("drivetrain", {}))
    overrides = {}
    for key, value in drivetrain_raw.items():
        if key == "motor":
            overrides[key] = _motor(value, f"{where}.drivetrain")
        elif key in _LENGTH_FIELDS:
            overrides[key] = value * to_m
        else:
            overrides[key] = value
    preset = raw.get("preset", "frc_kitbot")
    try:
        if preset == "vex_v5":
            drivetrain = _core.DrivetrainParams.vex_v5(raw.get("cartridge", "blue"), **overrides)
        else:
            drivetrain = _core.DrivetrainParams.frc_kitbot(**overrides)
        sensors_raw = {k: (v * to_rad if k in _ANGLE_FIELDS else v) for k, v in raw.get("sensors", {}).items()}
        sensors = _core.SensorParams(**sensors_raw) if sensors_raw else None
        if sensors is not None:
            _core.DrivetrainSim(drivetrain, sensors)  # validates both, with the field in the message
        else:
            _core.DrivetrainSim(drivetrain)
    except (ValueError, TypeError) as error:
        raise ValueError(f"{where}: {error}") from None
    pid = raw.get("wheel_pid", {})
    feedforward = raw.get("feedforward")
    if feedforward is not None:
        feedforward = {k: v * (to_m if k == "track_width" else 1.0) for k, v in feedforward.items()}
    return Robot(drivetrain, sensors, pid.get("kp", 2.0), pid.get("ki", 0.0), pid.get("kd", 0.0),
                 feedforward, raw.get("use_imu", True), dict(raw.get("follower", {})))


def load_robot_file(file: str | pathlib.Path) -> dict[str, Any]:
    """Read a robot file (``{"format": "tread-robot", "version": 1, "units": ..., "robot": {...}}``)."""
    file = pathlib.Path(file)
    try:
        return loads_json(file.read_text(), str(file))
    except OSError as error:
        raise ValueError(f"{file}: cannot read: {error.strerror or error}") from None
    except json.JSONDecodeError as error:
        raise ValueError(f"{file}:{error.lineno}:{error.colno}: invalid JSON: {error.msg}") from None
