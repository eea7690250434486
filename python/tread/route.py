"""Route files: versioned JSON holding named paths, their waypoints and builders.

The format is documented in docs/formats.md and checked against the JSON Schema shipped in
``tread/schemas/route.schema.json``. Every error names the file, the path and the field.
"""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib
from typing import Any

from . import _core
from ._checks import loads_json
from .route_routine import RoutineError, RoutineStep, command_names, parse_routine, precheck, walk

FORMAT = "tread-route"
VERSION = 1
_SCHEMA_FILE = pathlib.Path(__file__).with_name("schemas") / "route.schema.json"
_LENGTH_TO_M = {"m": 1.0, "in": 0.0254}

# Limits on a route file (docs/formats.md, "Limits"). Each is checked in one pass over the input
# before anything costlier (the schema, the builders) runs, so a file over a limit fails at once.
MAX_FILE_BYTES = 8 * 2**20
"""Largest route or robot file read, bytes (8 MiB)."""
MAX_DEPTH = 32
"""Deepest nesting of JSON arrays and objects (a route file needs 5)."""
MAX_PATHS = 1000
"""Most paths in one route file."""
MAX_POINTS = 10_000
"""Most waypoints, control points or points in one path."""
MAX_TOTAL_POINTS = 100_000
"""Most waypoints, control points and points in one file, all paths together."""
_POINT_FIELDS = ("waypoints", "control_points", "points")
_ANGLE_TO_RAD = {"rad": 1.0, "deg": math.pi / 180.0}
MARKER_ANCHORS = {"s": _core.MarkerAnchor.distance, "t": _core.MarkerAnchor.time,
                  "before_end_s": _core.MarkerAnchor.distance_before_end,
                  "before_end_t": _core.MarkerAnchor.time_before_end}
"""A route marker's field (docs/formats.md, "Event markers") and the tread.MarkerAnchor it means."""


class RouteError(ValueError):
    """A route file that cannot be read, validated or built. The message names where."""


def short(value: Any, limit: int = 60) -> str:
    """repr(value), cut to about limit characters (saying how long it was) for an error message."""
    text = repr(value)
    if len(text) <= limit:
        return text
    size = f"{len(value)} characters" if isinstance(value, str) else f"{len(text)} characters as text"
    return f"{text[:limit]}... ({size})"


@dataclasses.dataclass(frozen=True)
class PathSpec:
    """One path of a route, converted to SI units (meters, radians)."""

    name: str
    builder: str
    data: dict[str, Any]
    reversed: bool = False
    where: str = ""
    constraints: dict[str, Any] = dataclasses.field(default_factory=dict)
    """Trajectory constraints in SI units: the file's defaults merged with this path's overrides."""
    markers: list[tuple[str, str, float]] = dataclasses.field(default_factory=list)
    """Event markers (name, anchor, value): anchor one of MARKER_ANCHORS' keys, value in m or s."""

    def event_markers(self) -> "list[_core.EventMarker]":
        """The path's markers as tread.EventMarker values (SI), in file order."""
        return [_core.EventMarker(name, MARKER_ANCHORS[anchor], value) for name, anchor, value in self.markers]

    def marker_schedule(self, trajectory: "_core.Trajectory") -> "_core.EventMarkerSchedule":
        """The path's tread.EventMarkerSchedule on trajectory. Raises RouteError naming the path and
        the marker (e.g. one beyond the path's end); the core's message is in meters and seconds."""
        try:
            return _core.EventMarkerSchedule(self.event_markers(), trajectory)
        except (ValueError, TypeError) as error:
            raise RouteError(f"{self.where}.{error} (meters or seconds)") from None

    def build(self) -> "_core.Path":
        """Build the tread.Path this spec describes. Raises RouteError naming the path."""
        try:
            return _BUILDERS[self.builder](self.data, self.reversed)
        except (ValueError, TypeError) as error:  # TypeError: a wrong type the schema let through
            raise RouteError(f"{self.where}: {error}") from None

    def trajectory_constraints(self, track_width: float | None = None) -> "_core.Constraints":
        """The path's tread.Constraints (SI). track_width (m) fills in a missing track_width (the
        route's robot's). Raises RouteError naming the path and field."""
        values = dict(self.constraints)
        if track_width is not None:
            values.setdefault("track_width", track_width)
        missing = [k for k in ("max_velocity", "max_acceleration") if k not in values]
        if missing:
            raise RouteError(f"{self.where}: constraints: {' and '.join(missing)} must be given "
                             "(in the file's constraints or the path's)")
        zones = values.pop("velocity_zones", [])
        values["velocity_zones"] = [_core.VelocityZone(z["start"], z["end"], z["max_velocity"]) for z in zones]
        try:
            return _core.Constraints(**values)
        except (ValueError, TypeError) as error:
            raise RouteError(f"{self.where}: constraints: {error}") from None

    def plan(self, path: "_core.Path | None" = None, track_width: float | None = None) -> "_core.Trajectory":
        """Build the path (unless given) and its time-optimal trajectory. Raises RouteError."""
        path = path if path is not None else self.build()
        constraints = self.trajectory_constraints(track_width)
        try:
            return _core.Trajectory.generate(path, constraints)
        except (ValueError, TypeError) as error:
            raise RouteError(f"{self.where}: {error}") from None


@dataclasses.dataclass(frozen=True)
class Route:
    """A parsed and validated route file."""

    paths: list[PathSpec]
    description: str = ""
    source: str = "<route>"
    raw: dict[str, Any] = dataclasses.field(default_factory=dict, repr=False)
    robot_config: dict[str, Any] | None = None
    """The robot section (inline, or read from the robot file it names), still in file units."""
    robot_units: tuple[float, float] = (1.0, 1.0)
    """Meters per length unit and radians per angle unit of the robot section's file."""
    routine: "tuple[RoutineStep, ...] | None" = None
    """The routine section's steps in SI units (tread.route_routine.RoutineStep), None without one."""
    start: tuple[float, float, float] | None = None
    """The routine's start pose (m, m, rad) if the file gives one (``start``)."""
    declared_commands: tuple[str, ...] | None = None
    """The file's ``commands`` list, None when it has none."""

    @property
    def commands(self) -> list[str]:
        """The named commands the robot code registers for this route: the file's ``commands``
        if given, else the routine's command steps and then the markers' names, each once."""
        if self.declared_commands is not None:
            return list(self.declared_commands)
        return command_names(self.routine, [name for spec in self.paths for name, _, _ in spec.markers])

    def start_pose(self) -> tuple[float, float, float]:
        """Where the routine starts (m, m, rad): ``start``, else the start of the first path it
        follows, else the first path's start. Raises RouteError for a path that does not build."""
        if self.start is not None:
            return self.start
        follows = [s.fields["path"] for s in walk(self.routine or ()) if s.step == "follow"]
        spec = self.path(follows[0]) if follows else self.paths[0]
        first = spec.build().sample_at_distance(0.0)
        heading = first.heading + (math.pi if spec.reversed else 0.0)  # the robot's heading
        return (first.x, first.y, math.atan2(math.sin(heading), math.cos(heading)))

    def robot_track_width(self) -> float | None:
        """The robot section's track width (m), or None without a robot section."""
        return self.robot().track_width if self.robot_config is not None else None

    def robot(self):
        """The route's tread.Robot (the FRC kitbot preset when the file has no robot section).
        Raises RouteError naming the file and the field, also for a wheel_pid, feedforward or
        follower value the follower's configuration rejects."""
        from .robot import Robot, robot_from_config

        if self.robot_config is None:
            return Robot.frc_kitbot()
        where = f"{self.source}: robot"
        try:
            robot = robot_from_config(self.robot_config, *self.robot_units, where=where)
        except (ValueError, TypeError, RuntimeError) as error:
            raise RouteError(_one_line(str(error))) from None
        _check_follower_config(robot, where)
        return robot

    def mirrored(self, field: "_core.FieldSize") -> "Route":
        """This route on the other alliance's side of a mirrored field (about the centre line
        x = field.length / 2, eq. S1 of docs/routines.md): every waypoint, control point, routine
        target, heading and the start mapped by tread.Pose2.mirrored; a swing's side and a turn's
        direction swapped; arc lengths, times, zones and markers kept. Returns a new Route."""
        return self._mapped("mirrored", field)

    def flipped(self, field: "_core.FieldSize") -> "Route":
        """This route on the other alliance's side of a rotationally symmetric field (rotated 180°
        about the field's centre, eq. S2 of docs/routines.md): as mirrored(), by
        tread.Pose2.flipped, sides and directions kept. Returns a new Route."""
        return self._mapped("flipped", field)

    def _mapped(self, kind: str, field) -> "Route":
        from .route_symmetry import mapped_document

        units = self.raw.get("units", {})
        document = mapped_document(self.raw, kind, field, _LENGTH_TO_M[units.get("length", "m")],
                                   _ANGLE_TO_RAD[units.get("angle", "rad")])
        mapped = parse_route(document, self.source)
        return dataclasses.replace(self, **{f.name: getattr(mapped, f.name) for f in dataclasses.fields(Route)})

    def path(self, name: str) -> PathSpec:
        """The path called name. Raises KeyError listing the names there are."""
        for spec in self.paths:
            if spec.name == name:
                return spec
        names = short([p.name for p in self.paths], 200)
        raise KeyError(f"{self.source}: no path named {short(name)}; paths: {names}")

    def build(self) -> "dict[str, _core.Path]":
        """Build every path, by name, in file order."""
        return {spec.name: spec.build() for spec in self.paths}


def schema() -> dict[str, Any]:
    """The route file's JSON Schema."""
    return json.loads(_SCHEMA_FILE.read_text())


def _one_line(text: str, limit: int = 400) -> str:
    """text on one line, its middle cut beyond limit characters."""
    text = " ".join(text.split())
    if len(text) > limit:
        text = f"{text[: limit // 2]} ... ({len(text) - limit} characters cut) ... {text[-limit // 2:]}"
    return text


def _check_follower_config(robot, where: str) -> None:
    """Build the robot's follower configuration once, so a bad gain or follower override is
    reported here with the file and section instead of when a simulation starts."""
    from .simulate import follower_config

    try:
        follower_config(dataclasses.replace(robot, follower={})).validate()  # wheel_pid, feedforward
    except (ValueError, TypeError, RuntimeError) as error:
        raise RouteError(f"{where}: {_one_line(str(error))}") from None
    for key, value in robot.follower.items():  # then each override alone, to name it
        try:
            follower_config(dataclasses.replace(robot, follower={key: value})).validate()
        except (ValueError, TypeError, RuntimeError) as error:
            raise RouteError(f"{where}.follower.{_one_line(str(key), 60)}: {short(value)} is not accepted: "
                             f"{_one_line(str(error), 200)}") from None


def _field(path_parts) -> str:
    text = ""
    for part in path_parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"


def _leaf_errors(errors):
    """Every error, with those under oneOf/anyOf replaced by their own sub-errors."""
    for error in errors:
        if error.context:
            yield from _leaf_errors(error.context)
        else:
            yield error


def _describe(errors, source: str) -> str:
    """The most specific schema error (the deepest field; a wrong type last), located."""
    leaves = list(_leaf_errors(errors))
    error = max(leaves, key=lambda e: (len(e.absolute_path), e.validator != "type"))
    if error.validator == "additionalProperties" and error.schema.get("additionalProperties") is False:
        allowed = sorted(error.schema.get("properties", {}))
        unknown = sorted(set(error.instance) - set(allowed))
        message = f"unknown field(s) {short(unknown, 200)}; allowed: {allowed}"
    else:
        message = error.message
        echoed = repr(error.instance)
        if len(echoed) > 80:  # jsonschema repeats the value: cut it
            message = message.replace(echoed, short(error.instance))
    return f"{source}: {_one_line(_field(error.absolute_path), 200)}: {_one_line(message)}"


def _check_limits(document: Any, source: str) -> None:
    """The size limits of a route document (MAX_PATHS, MAX_POINTS, MAX_TOTAL_POINTS), checked in
    one pass before the schema, so an oversized file fails at once with the limit named."""
    paths = document.get("paths") if isinstance(document, dict) else None
    if not isinstance(paths, list):
        return
    if len(paths) > MAX_PATHS:
        raise RouteError(f"{source}: paths: {len(paths)} paths; a route file holds at most {MAX_PATHS}")
    total = 0
    for index, raw in enumerate(paths):
        for key in _POINT_FIELDS:
            points = raw.get(key) if isinstance(raw, dict) else None
            if isinstance(points, list):
                if len(points) > MAX_POINTS:
                    raise RouteError(f"{source}: paths[{index}].{key}: {len(points)} points; a path holds at "
                                     f"most {MAX_POINTS}")
                total += len(points)
    if total > MAX_TOTAL_POINTS:
        raise RouteError(f"{source}: paths: {total} points in all; a route file holds at most {MAX_TOTAL_POINTS}")


def _too_deep(document: Any, limit: int) -> bool:
    """True if arrays and objects nest deeper than limit (iterative: no recursion to run out of)."""
    stack = [(document, 1)]
    while stack:
        value, depth = stack.pop()
        if depth > limit:
            return True
        children = value.values() if isinstance(value, dict) else value
        stack.extend((child, depth + 1) for child in children if isinstance(child, (dict, list)))
    return False


def _validate(document: Any, source: str, document_schema: dict[str, Any] | None = None) -> None:
    import jsonschema

    if isinstance(document, (dict, list)) and _too_deep(document, MAX_DEPTH):
        raise RouteError(f"{source}: arrays and objects nested deeper than {MAX_DEPTH} levels")
    validator = jsonschema.Draft202012Validator(document_schema or schema())
    errors = list(validator.iter_errors(document))
    if errors:
        raise RouteError(_describe(errors, source))


def _check_finite(values, where: str) -> None:
    for i, value in enumerate(values):
        if isinstance(value, (list, tuple)):
            _check_finite(value, f"{where}[{i}]")
        elif not math.isfinite(value):
            raise RouteError(f"{where}[{i}]: must be finite, got {value}")


_ANGULAR_FIELDS = {"max_angular_velocity"}


def _constraints_to_si(raw: dict[str, Any], to_m: float, to_rad: float) -> dict[str, Any]:
    converted: dict[str, Any] = {}
    for key, value in raw.items():
        if key == "velocity_zones":
            converted[key] = [{k: v * to_m for k, v in zone.items()} for zone in value]
        else:
            converted[key] = value * (to_rad if key in _ANGULAR_FIELDS else to_m)
    return converted


def _markers_to_si(raw: list[dict[str, Any]], to_m: float, where: str) -> list[tuple[str, str, float]]:
    """(name, anchor, value in m or s) of each marker; the schema has checked there is one anchor."""
    markers = []
    for index, marker in enumerate(raw):
        anchor = next(key for key in MARKER_ANCHORS if key in marker)
        value = marker[anchor]
        if not math.isfinite(value):
            raise RouteError(f"{where}[{index}].{anchor}: must be finite, got {value}")
        markers.append((marker["name"], anchor, value * (to_m if anchor.endswith("s") else 1.0)))
    return markers


def parse_route(document: Any, source: str = "<route>") -> Route:
    """Validate a route document (already parsed JSON) and convert it to SI units. Raises
    RouteError naming the field, also for a document over the limits (MAX_PATHS, MAX_POINTS,
    MAX_TOTAL_POINTS, MAX_DEPTH)."""
    _check_limits(document, source)
    if isinstance(document, dict):
        try:
            precheck(document.get("routine"), source)
        except RoutineError as error:
            raise RouteError(str(error)) from None
    _validate(document, source)
    units = document.get("units", {})
    to_m = _LENGTH_TO_M[units.get("length", "m")]
    to_rad = _ANGLE_TO_RAD[units.get("angle", "rad")]
    defaults = _constraints_to_si(document.get("constraints", {}), to_m, to_rad)
    specs = []
    names = set()
    for index, raw in enumerate(document["paths"]):
        where = f"{source}: paths[{index}] ({short(raw['name'])})"
        if raw["name"] in names:
            raise RouteError(f"{where}.name: duplicate path name {short(raw['name'])}")
        names.add(raw["name"])
        data: dict[str, Any] = {}
        if "spacing" in raw:
            data["spacing"] = raw["spacing"] * to_m
        if "tolerance" in raw and raw["builder"] in ("quintic", "bezier"):
            data["tolerance"] = raw["tolerance"] * to_m  # sampling tolerance (smoothed: convergence)
        if raw["builder"] == "quintic":
            _check_finite(raw["waypoints"], f"{where}.waypoints")
            data["poses"] = [(x * to_m, y * to_m, h * to_rad) for x, y, h in raw["waypoints"]]
            if "tangent_scales" in raw:
                if len(raw["tangent_scales"]) != len(raw["waypoints"]):
                    raise RouteError(
                        f"{where}.tangent_scales: needs one entry per waypoint "
                        f"({len(raw['waypoints'])}), got {len(raw['tangent_scales'])}")
                data["tangent_scales"] = list(raw["tangent_scales"])
            if "interior" in raw:
                data["interior"] = raw["interior"]
            if "tangent_lengths" in raw:
                if len(raw["tangent_lengths"]) != len(raw["waypoints"]):
                    raise RouteError(
                        f"{where}.tangent_lengths: needs one entry per waypoint "
                        f"({len(raw['waypoints'])}), got {len(raw['tangent_lengths'])}")
                if raw.get("interior") != "wpilib" or "tangent_scales" in raw:
                    raise RouteError(f"{where}.tangent_lengths: needs \"interior\": \"wpilib\" and no tangent_scales "
                                     "(they are WPILib's control-vector tangents)")
                data["tangent_lengths"] = [length * to_m for length in raw["tangent_lengths"]]
        elif raw["builder"] == "bezier":
            _check_finite(raw["control_points"], f"{where}.control_points")
            data["points"] = [(x * to_m, y * to_m) for x, y in raw["control_points"]]
        else:
            _check_finite(raw["points"], f"{where}.points")
            data["points"] = [(x * to_m, y * to_m) for x, y in raw["points"]]
            for key in ("weight_data", "weight_smooth", "tolerance", "max_iterations"):
                if key in raw:
                    data[key] = raw[key] * (to_m if key == "tolerance" else 1)
        constraints = {**defaults, **_constraints_to_si(raw.get("constraints", {}), to_m, to_rad)}
        markers = _markers_to_si(raw.get("markers", []), to_m, f"{where}.markers")
        specs.append(PathSpec(raw["name"], raw["builder"], data, raw.get("reversed", False), where,
                              constraints, markers))
    robot_config = document.get("robot")
    robot_units = (to_m, to_rad)
    if isinstance(robot_config, str):
        robot_config, robot_units = _read_robot_file(robot_config, source)
    declared = document.get("commands")
    marker_names = [name for spec in specs for name, _, _ in spec.markers]
    try:
        routine = parse_routine(document.get("routine"), source, to_m, to_rad, [s.name for s in specs],
                                marker_names, declared)
    except RoutineError as error:
        raise RouteError(str(error)) from None
    start = None
    if "start" in document:
        _check_finite(document["start"], f"{source}: start")
        x, y, h = document["start"]
        start = (x * to_m, y * to_m, h * to_rad)
    return Route(specs, document.get("description", ""), source, document, robot_config, robot_units,
                 routine, start, tuple(declared) if declared is not None else None)


def robot_file_schema() -> dict[str, Any]:
    """JSON Schema of a robot file: format tread-robot, version 1, optional units, robot."""
    route_schema = schema()
    return {
        "$schema": route_schema["$schema"],
        "type": "object",
        "required": ["format", "version", "robot"],
        "additionalProperties": False,
        "properties": {
            "format": {"const": "tread-robot"},
            "version": {"const": 1},
            "description": {"type": "string"},
            "units": route_schema["properties"]["units"],
            "robot": {"$ref": "#/$defs/robot"},
        },
        "$defs": route_schema["$defs"],
    }


def _read_robot_file(name: str, source: str) -> tuple[dict[str, Any], tuple[float, float]]:
    base = pathlib.Path(source).parent if source != "<route>" else pathlib.Path.cwd()
    file = base / name
    try:
        document = read_json(file)
    except OSError as error:
        raise RouteError(f"{source}: robot: cannot read robot file {short(str(file), 200)}: "
                         f"{error.strerror or error}") from None
    _validate(document, str(file), robot_file_schema())
    units = document.get("units", {})
    return document["robot"], (_LENGTH_TO_M[units.get("length", "m")], _ANGLE_TO_RAD[units.get("angle", "rad")])


def read_json(file: str | pathlib.Path) -> Any:
    """Parse a JSON file of at most MAX_FILE_BYTES of UTF-8. Raises OSError when it cannot be
    read, RouteError naming the file (and the line and column) for anything else."""
    file = pathlib.Path(file)
    with open(file, "rb") as handle:
        data = handle.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise RouteError(f"{file}: larger than {MAX_FILE_BYTES} bytes (the limit for a route or robot file)")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise RouteError(f"{file}: not UTF-8 text (byte {error.start} is 0x{data[error.start]:02x}); "
                         "route files are UTF-8 JSON") from None
    try:
        return loads_json(text, str(file))  # bounded nesting; long integers read as floats
    except json.JSONDecodeError as error:
        raise RouteError(f"{file}:{error.lineno}:{error.colno}: invalid JSON: {error.msg}") from None
    except ValueError as error:
        raise RouteError(str(error)) from None


def load_route(file: str | pathlib.Path) -> Route:
    """Read, validate and convert a route file. Raises RouteError with the file and field."""
    file = pathlib.Path(file)
    try:
        document = read_json(file)
    except OSError as error:
        raise RouteError(f"{short(str(file), 200)}: cannot read: {error.strerror or error}") from None
    return parse_route(document, str(file))


def _build_quintic(data: dict[str, Any], reversed_: bool) -> "_core.Path":
    kwargs = {k: data[k] for k in ("spacing", "tolerance", "tangent_scales", "interior", "tangent_lengths") if k in data}
    poses = data["poses"]
    if reversed_:
        # Waypoint headings are the robot's (as in WPILib); a reversed robot travels the other way.
        poses = [(x, y, h + math.pi) for x, y, h in poses]
    return _core.Path.quintic(poses, reversed=reversed_, **kwargs)


def _build_bezier(data: dict[str, Any], reversed_: bool) -> "_core.Path":
    kwargs = {k: data[k] for k in ("spacing", "tolerance") if k in data}
    return _core.Path.bezier(data["points"], reversed=reversed_, **kwargs)


def _build_smoothed(data: dict[str, Any], reversed_: bool) -> "_core.Path":
    keys = ("spacing", "weight_data", "weight_smooth", "tolerance", "max_iterations")
    return _core.Path.smoothed(data["points"], **{k: data[k] for k in keys if k in data}).with_reversed(reversed_)


_BUILDERS = {"quintic": _build_quintic, "bezier": _build_bezier, "smoothed": _build_smoothed}


def builtin_routes() -> dict[str, pathlib.Path]:
    """The route files that ship with tread (used by ``tread demo``), by name."""
    folder = pathlib.Path(__file__).with_name("routes")
    return {p.stem: p for p in sorted(folder.glob("*.json"))}
