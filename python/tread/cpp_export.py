"""A route as a C++ header of constant data (``tread export ROUTE --cpp FILE.hpp``).

The header holds every path's builder input (waypoints or control points, in SI units), its
constraints and velocity zones, its event markers and the robot's figures, as
``tread::route::RouteData`` (include/tread/route/route_data.hpp). On the robot,
``tread::route::build_path``, ``plan`` and ``marker_schedule`` turn it into a Path, a Trajectory
and an EventMarkerSchedule, with no file to read. Each path also carries the duration of the plan
made here, so a robot program (and tests/cpp/route/exported_route_test.cpp) can check that it
plans the same trajectory.
"""

from __future__ import annotations

import math
import re

from .route import Route, RouteError

_BUILDERS = {"quintic": "kQuintic", "bezier": "kBezier", "smoothed": "kSmoothed"}
_ANCHORS = {"s": "distance", "t": "time", "before_end_s": "distance_before_end",
            "before_end_t": "time_before_end"}
_CONSTRAINT_ORDER = ("max_velocity", "max_acceleration", "max_deceleration", "max_centripetal_acceleration",
                     "max_angular_velocity", "track_width", "max_wheel_speed", "max_wheel_acceleration",
                     "max_jerk", "start_velocity", "end_velocity")


def _number(value: float) -> str:
    """A C++ double literal that reads back as exactly value (repr is the shortest round trip)."""
    value = float(value)
    if math.isinf(value):
        return "tread::Constraints::kNoLimit" if value > 0 else "-tread::Constraints::kNoLimit"
    if math.isnan(value):
        raise RouteError("cannot export NaN")
    text = repr(value)
    return text if any(c in text for c in ".en") else text + ".0"


def _string(text: str) -> str:
    """A C++ narrow string literal of text's UTF-8 bytes (anything but printable ASCII as octal)."""
    out = []
    for byte in text.encode("utf-8"):
        char = chr(byte)
        if char in '"\\?':
            out.append("\\" + char)
        elif 0x20 <= byte < 0x7F:
            out.append(char)
        else:
            out.append(f"\\{byte:03o}")
    return '"' + "".join(out) + '"'


_KEYWORDS = frozenset(
    "alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t char32_t class "
    "compl concept const consteval constexpr constinit const_cast continue co_await co_return co_yield decltype "
    "default delete do double dynamic_cast else enum explicit export extern false float for friend goto if inline "
    "int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected public "
    "register reinterpret_cast requires return short signed sizeof static static_assert static_cast struct switch "
    "template this thread_local throw true try typedef typeid typename union unsigned using virtual void volatile "
    "wchar_t while xor xor_eq std tread".split())


def identifier(stem: str) -> str:
    """A C++ namespace name from a file stem: letters, digits and underscores, not starting with a
    digit, not a keyword (nor std or tread)."""
    name = re.sub(r"[^0-9A-Za-z_]", "_", stem) or "route"
    if name[0].isdigit() or name in _KEYWORDS:
        name = f"route_{name}"
    return name


def _array(kind: str, name: str, rows: list[str]) -> str:
    body = "".join(f"    {row},\n" for row in rows)
    return f"inline constexpr {kind} {name}[] = {{\n{body}}};\n"


def _path_block(index: int, spec, trajectory) -> tuple[str, str]:
    """(the arrays of path index, its PathData initializer)."""
    arrays = []
    fields = [f".name = {_string(spec.name)}", f".builder = tread::route::Builder::{_BUILDERS[spec.builder]}",
              f".reversed = {'true' if spec.reversed else 'false'}"]
    data = spec.data
    prefix = f"kPath{index}"
    if spec.builder == "quintic":
        poses = data["poses"]
        if spec.reversed:  # the builder takes headings of travel; the file holds the robot's (route.py)
            poses = [(x, y, h + math.pi) for x, y, h in poses]
        arrays.append(_array("tread::route::PoseData", f"{prefix}Waypoints",
                             [f"{{{_number(x)}, {_number(y)}, {_number(h)}}}" for x, y, h in poses]))
        fields.append(f".waypoints = {prefix}Waypoints")
        for key in ("tangent_scales", "tangent_lengths"):
            if key in data:
                camel = "".join(part.title() for part in key.split("_"))
                arrays.append(_array("double", f"{prefix}{camel}", [_number(v) for v in data[key]]))
                fields.append(f".{key} = {prefix}{camel}")
        if data.get("interior") == "wpilib":
            fields.append(".interior = tread::QuinticInterior::kWpilib")
    else:
        arrays.append(_array("tread::route::PointData", f"{prefix}Points",
                             [f"{{{_number(x)}, {_number(y)}}}" for x, y in data["points"]]))
        fields.append(f".points = {prefix}Points")
    for key in ("spacing", "tolerance", "weight_data", "weight_smooth"):
        if key in data:
            fields.append(f".{key} = {_number(data[key])}")
    if "max_iterations" in data:
        fields.append(f".max_iterations = {int(data['max_iterations'])}")
    constraints = []
    for key in _CONSTRAINT_ORDER:
        if key in spec.resolved_constraints:
            constraints.append(f".{key} = {_number(spec.resolved_constraints[key])}")
    zones = spec.resolved_constraints.get("velocity_zones", [])
    if zones:
        arrays.append(_array("tread::route::ZoneData", f"{prefix}Zones",
                             [f"{{{_number(z['start'])}, {_number(z['end'])}, {_number(z['max_velocity'])}}}"
                              for z in zones]))
        constraints.append(f".velocity_zones = {prefix}Zones")
    fields.append(".constraints = {" + ", ".join(constraints) + "}")
    if spec.markers:
        arrays.append(_array("tread::route::MarkerData", f"{prefix}Markers",
                             [f"{{{_string(name)}, tread::MarkerAnchor::{_ANCHORS[anchor]}, {_number(value)}}}"
                              for name, anchor, value in spec.markers]))
        fields.append(f".markers = {prefix}Markers")
    fields.append(f".planned_duration = {_number(trajectory.duration)}")
    return "".join(arrays), "    {" + ",\n     ".join(fields) + "}"


_STEP_KINDS = {"move_to_point": "kMoveToPoint", "move_to_pose": "kMoveToPose", "turn_to_heading": "kTurnToHeading",
               "turn_to_point": "kTurnToPoint", "swing_to_heading": "kSwingToHeading",
               "drive_distance": "kDriveDistance", "follow": "kFollow", "wait_until": "kWaitUntil",
               "wait_until_done": "kWaitUntilDone", "wait": "kWait", "command": "kCommand", "parallel": "kParallel",
               "cancel_all": "kCancelAll"}
_WAITS = {"distance": "kDistance", "time": "kTime", "fraction": "kFraction", "event": "kEvent"}
_WORDS = {"direction": ("StepDirection", {"shortest": "kShortest", "clockwise": "kClockwise",
                                          "counter_clockwise": "kCounterClockwise"}),
          "side": ("StepSide", {"left": "kLeft", "right": "kRight"}),
          "until": ("StepUntil", {"all": "kAll", "any": "kAny", "first": "kFirst"})}
_NUMBERS = ("x", "y", "heading", "distance", "lead", "timeout", "max_speed", "min_speed", "early_exit_range",
            "settle_error", "settle_heading_error", "settle_time", "stop_speed", "stop_time")


def _flatten(routine) -> tuple[list, list[tuple[int, int]], dict[int, tuple[int, int]]]:
    """(every step, top-level first and each parallel step's branches after; the branches as
    (first step, count); each parallel step's (first branch, count) by its index)."""
    steps = list(routine)
    branches: list[tuple[int, int]] = []
    groups: dict[int, tuple[int, int]] = {}
    index = 0
    while index < len(steps):
        step = steps[index]
        if step.step == "parallel":
            groups[index] = (len(branches), len(step.branches))
            for branch in step.branches:
                branches.append((len(steps), len(branch)))
                steps.extend(branch)
        index += 1
    return steps, branches, groups


def _step_row(index: int, step, groups) -> str:
    """A StepData initializer (designated, in the struct's field order)."""
    fields = step.fields
    out = [f".kind = tread::route::StepKind::{_STEP_KINDS[step.step]}"]
    for key in ("x", "y", "heading", "distance"):
        if key in fields and step.step != "wait_until":  # a wait's distance is its value
            out.append(f".{key} = {_number(fields[key])}")
    if "forwards" in fields:
        out.append(f".forwards = {'true' if fields['forwards'] else 'false'}")
    if "lead" in fields:
        out.append(f".lead = {_number(fields['lead'])}")
    for key in ("direction", "side"):
        if key in fields:
            kind, words = _WORDS[key]
            out.append(f".{key} = tread::route::{kind}::{words[fields[key]]}")
    for key in ("path", "name", "event"):
        if key in fields:
            out.append(f".name = {_string(fields[key])}")
    if step.step == "wait_until":
        condition = next(key for key in _WAITS if key in fields)
        out.append(f".wait = tread::route::WaitKind::{_WAITS[condition]}")
        if condition != "event":
            out.append(f".value = {_number(fields[condition])}")
    if step.step == "wait":
        out.append(f".value = {_number(fields['time'])}")
    if step.step == "parallel":
        out.append(f".until = tread::route::StepUntil::{_WORDS['until'][1][fields.get('until', 'all')]}")
        first, count = groups[index]
        out += [f".first_branch = {first}", f".branch_count = {count}"]
    for key in _NUMBERS[5:]:
        if key in fields:
            out.append(f".{key} = {_number(fields[key])}")
    return "{" + ", ".join(out) + "}"


def _routine_block(route) -> tuple[str, str]:
    """(the arrays of the routine and the commands, the RouteData fields that name them)."""
    arrays, fields = [], []
    if route.routine:
        steps, branches, groups = _flatten(route.routine)
        arrays.append(_array("tread::route::StepData", "kSteps", [_step_row(i, s, groups) for i, s in enumerate(steps)]))
        routine = [f".step_count = {len(route.routine)}", ".steps = kSteps"]
        if branches:
            arrays.append(_array("tread::route::BranchData", "kBranches", [f"{{{a}, {n}}}" for a, n in branches]))
            routine.append(".branches = kBranches")
        x, y, heading = route.start_pose()
        routine.append(f".start = {{{_number(x)}, {_number(y)}, {_number(heading)}}}")
        fields.append("    .routine = {" + ", ".join(routine) + "}")
    commands = route.commands
    if commands:
        arrays.append(_array("std::string_view", "kCommands", [_string(name) for name in commands]))
        fields.append("    .commands = kCommands")
    return "".join(arrays), "".join(f",\n{field}" for field in fields)


class _Resolved:
    """A PathSpec with its constraints as planned (track width filled in from the robot)."""

    def __init__(self, spec, track_width):
        self.__dict__.update(vars(spec))
        values = dict(spec.constraints)
        if track_width is not None:
            values.setdefault("track_width", track_width)
        self.resolved_constraints = values


def export_cpp(route: Route, namespace: str, generator: str = "tread export") -> str:
    """The header text of route in namespace (a C++ identifier). Plans every path first (as
    ``tread plan`` does: the robot section's track width fills in a missing one), so an invalid
    route raises RouteError and nothing is written."""
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", namespace) or namespace in _KEYWORDS:
        raise RouteError(f"namespace must be a C++ identifier (not a keyword, std or tread), got {namespace!r}")
    track_width = route.robot_track_width()
    robot = route.robot()
    arrays, paths = [], []
    for index, spec in enumerate(route.paths):
        trajectory = spec.plan(spec.build(), track_width)
        spec.marker_schedule(trajectory)  # a marker beyond the path's end fails here, naming it
        block, path = _path_block(index, _Resolved(spec, track_width), trajectory)
        arrays.append(block)
        paths.append(path)
    drive = robot.drivetrain
    robot_fields = [f".track_width = {_number(drive.track_width)}", f".wheel_radius = {_number(drive.wheel_radius)}",
                    f".gear_ratio = {_number(drive.gear_ratio)}", f".motors_per_side = {int(drive.motors_per_side)}",
                    f".mass = {_number(drive.mass)}", f".moment_of_inertia = {_number(drive.moment_of_inertia)}",
                    f".battery_voltage = {_number(drive.battery_voltage)}",
                    f".max_wheel_speed = {_number(robot.max_wheel_speed())}",
                    f".wheel_kp = {_number(robot.wheel_kp)}", f".wheel_ki = {_number(robot.wheel_ki)}",
                    f".wheel_kd = {_number(robot.wheel_kd)}"]
    source = route.source.replace("\\", "/").rsplit("/", 1)[-1]
    routine_arrays, routine_fields = _routine_block(route)
    return (
        f"// Generated by {generator} from {source}: do not edit (regenerate instead).\n"
        "// The route as constant data in SI units (meters, radians, seconds); see\n"
        "// include/tread/route/route_data.hpp for build_path, plan and marker_schedule.\n"
        "#pragma once\n\n"
        "#include \"tread/route/route_data.hpp\"\n\n"
        f"namespace {namespace} {{\n\n"
        + "\n".join(arrays)
        + "\ninline constexpr tread::route::PathData kPaths[] = {\n" + ",\n".join(paths) + "};\n\n"
        + (routine_arrays + "\n" if routine_arrays else "")
        + "inline constexpr tread::route::RouteData kRoute{\n"
        f"    .source = {_string(source)},\n"
        "    .paths = kPaths,\n"
        "    .robot = {" + ", ".join(robot_fields) + "}" + routine_fields + "};\n\n"
        f"}}  // namespace {namespace}\n")
