"""What the editor's JSON API does, as plain functions on route documents (no web framework here).

Every function takes already-parsed JSON and returns JSON-ready dicts. Bad input raises
:class:`ApiError` naming the field (the server answers 400, or 409 for a save conflict). The work
is tread's own: :func:`tread.route.parse_route` validates and converts, the core builds and plans,
:func:`tread.simulate` runs the follower on the drivetrain simulator, :mod:`tread.importers`
converts other tools' files. Values go back to the page in the route's own units (the file's
length unit; time in s; curvature in 1/length unit).
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import math
import pathlib
import re
import tempfile
from typing import Any

import numpy as np

from .. import route as routes
from .. import route_run

PLAN_SAMPLES = 240
"""Samples of each plan sent to the page (uniform in time)."""
GEOMETRY_SAMPLES = 400
"""Most path samples sent to the page to draw a path."""
SIM_SAMPLES = 600
"""Most telemetry ticks sent to the page to animate a simulated run."""
SIM_DT = 0.01
"""Controller period of a simulated run, s (tread sim's default)."""
SIM_SETTLE_TIME = 3.0
"""Time simulated after the plan's end, s (tread sim's default)."""
MAX_SIM_TIME = 600.0
"""Longest plan the editor simulates, s (60,000 ticks at SIM_DT)."""
ROUTINE_TIMEOUT = 120.0
"""Simulated time after which a routine's run stops, s (tread sim's default --timeout)."""
BINDING_FRACTION = 0.98
"""A limit "binds" at a sample where the plan uses at least this fraction of it."""
MAX_IMPORT_BYTES = routes.MAX_FILE_BYTES
"""Largest file the import call accepts, bytes."""


class ApiError(ValueError):
    """A request the API refuses: the field it names, the message, the HTTP status."""

    def __init__(self, field: str, message: str, status: int = 400, **extra: Any):
        super().__init__(message)
        self.field = field
        self.status = status
        self.extra = extra

    def body(self) -> dict[str, Any]:
        return {"error": str(self), "field": self.field, **self.extra}


def version_of(data: bytes | None) -> str | None:
    """The version token of a file's bytes (SHA-256, hex), None for a file that does not exist."""
    return None if data is None else hashlib.sha256(data).hexdigest()


def document_of(body: Any) -> dict[str, Any]:
    """body["document"], or ApiError naming what is wrong with the body or the field."""
    if not isinstance(body, dict):
        raise ApiError("(body)", f"the request body must be a JSON object, got {type(body).__name__}")
    document = body.get("document")
    if not isinstance(document, dict):
        raise ApiError("document", "document must be a tread-route JSON object"
                       + ("" if "document" in body else " (missing)"))
    return document


def _parse(document: dict[str, Any]) -> routes.Route:
    try:
        return routes.parse_route(document, "route")
    except routes.RouteError as error:
        message = str(error)
        raise ApiError(field_of(message), message, waypoint=_waypoint_index(message),
                       path=_path_index(message), step=_step_index(message)) from None


def field_of(message: str) -> str:
    """The document field a route error names ("route: paths[0].waypoints[1]: ..." gives
    "document.paths[0].waypoints[1]"); "document" when it names none."""
    match = re.match(r"route: ([^:]*?)(?: \([^)]*\))?(\.[A-Za-z_\[\]0-9.]+)?: ", message)
    if not match or match.group(1) == "(top level)":
        return "document"
    return "document." + match.group(1) + (match.group(2) or "")


_WAYPOINT_PATTERNS = (re.compile(r"(?:waypoints|control_points|points|poses)\[(\d+)\]"),
                      re.compile(r"\bwaypoints? (\d+)\b"), re.compile(r"\bpoints? (\d+)\b"))


def _waypoint_index(message: str) -> int | None:
    """The waypoint (or control point) index an error message points at, if it names one."""
    for pattern in _WAYPOINT_PATTERNS:
        match = pattern.search(message)
        if match:
            return int(match.group(1))
    return None


def _step_index(message: str) -> int | None:
    """The top-level routine step an error message points at ("routine[3].heading: ..." gives 3)."""
    match = re.search(r"\broutine\[(\d+)\]", message)
    return int(match.group(1)) if match else None


def _path_index(message: str) -> int | None:
    match = re.search(r"paths\[(\d+)\]", message)
    return int(match.group(1)) if match else None


def _units(document: dict[str, Any]) -> tuple[str, float, str]:
    units = document.get("units", {})
    length = units.get("length", "m")
    return length, routes._LENGTH_TO_M[length], units.get("angle", "rad")


def _binding(samples: dict[str, np.ndarray], constraints: dict[str, Any], track_width: float) -> list[str]:
    """Per sample, the limit the plan uses at least BINDING_FRACTION of ("" where none is): a
    comparison of the core's samples with the route's limits, not a re-plan."""
    v = np.abs(samples["velocity"])
    a = samples["acceleration"]
    k = np.abs(samples["curvature"])
    used: dict[str, np.ndarray] = {}

    def add(name: str, value: np.ndarray, limit: float | None) -> None:
        if limit is not None and math.isfinite(limit) and limit > 0:
            used[name] = value / limit

    add("max_velocity", v, constraints.get("max_velocity"))
    add("max_acceleration", np.maximum(a, 0.0), constraints.get("max_acceleration"))
    add("max_deceleration", np.maximum(-a, 0.0), constraints.get("max_deceleration", constraints.get("max_acceleration")))
    add("max_centripetal_acceleration", v * v * k, constraints.get("max_centripetal_acceleration"))
    add("max_angular_velocity", v * k, constraints.get("max_angular_velocity"))
    if track_width > 0:
        wheels = np.maximum(np.abs(samples["left_velocity"]), np.abs(samples["right_velocity"]))
        add("max_wheel_speed", wheels, constraints.get("max_wheel_speed"))
        wheel_acc = np.maximum(np.abs(samples["left_acceleration"]), np.abs(samples["right_acceleration"]))
        add("max_wheel_acceleration", wheel_acc, constraints.get("max_wheel_acceleration"))
    for zone in constraints.get("velocity_zones", []):
        inside = (samples["s"] >= zone["start"]) & (samples["s"] <= zone["end"])
        add("velocity_zone", np.where(inside, v, 0.0), zone["max_velocity"])
    if not used:
        return [""] * len(v)
    names = list(used)
    table = np.vstack([used[name] for name in names])
    best = np.argmax(table, axis=0)
    return [names[b] if table[b, i] >= BINDING_FRACTION else "" for i, b in enumerate(best)]


def _decimate(values: np.ndarray, count: int) -> np.ndarray:
    if len(values) <= count:
        return values
    return values[np.linspace(0, len(values) - 1, count).round().astype(int)]


def _round(values, digits: int = 6) -> list[float]:
    return np.round(np.asarray(values, dtype=np.float64), digits).tolist()


def plan(body: Any) -> dict[str, Any]:
    """Build and plan every path of body["document"]. A path that fails carries the core's
    message and the waypoint it points at; the route as a whole is feasible when none fails."""
    document = document_of(body)
    route = _parse(document)
    length_unit, to_m, angle_unit = _units(document)
    try:
        track_width = route.robot_track_width()
    except routes.RouteError as error:
        raise ApiError("document.robot", str(error)) from None
    out = []
    for index, spec in enumerate(route.paths):
        out.append(_plan_path(index, spec, track_width, to_m))
    return {"units": {"length": length_unit, "angle": angle_unit}, "paths": out,
            "feasible": all(p["error"] is None for p in out)}


def _plan_path(index: int, spec: routes.PathSpec, track_width: float | None, to_m: float) -> dict[str, Any]:
    entry: dict[str, Any] = {"name": spec.name, "index": index, "error": None, "waypoint": None}
    try:
        path = spec.build()
        geometry = {key: _decimate(np.asarray(getattr(path, key)), GEOMETRY_SAMPLES)
                    for key in ("s", "x", "y", "curvature")}
        entry["geometry"] = {"x": _round(geometry["x"] / to_m), "y": _round(geometry["y"] / to_m),
                             "s": _round(geometry["s"] / to_m), "curvature": _round(geometry["curvature"] * to_m)}
        entry["length"] = path.length / to_m
        trajectory = spec.plan(path, track_width)
        schedule = spec.marker_schedule(trajectory)  # a marker past the end is an error, as for tread sim
    except routes.RouteError as error:
        message = str(error)
        entry.update(error=message, waypoint=_waypoint_index(message))
        return entry
    times = np.linspace(0.0, trajectory.duration, PLAN_SAMPLES)
    samples = trajectory.sample_many(times)
    constraints = dict(spec.constraints)
    constraints.setdefault("track_width", track_width or 0.0)
    entry["duration"] = trajectory.duration
    entry["samples"] = {
        "t": _round(samples["t"]),
        "s": _round(samples["s"] / to_m),
        "velocity": _round(samples["velocity"] / to_m),
        "acceleration": _round(samples["acceleration"] / to_m),
        "curvature": _round(samples["curvature"] * to_m),
        "x": _round(samples["x"] / to_m),
        "y": _round(samples["y"] / to_m),
        "binding": _binding(samples, constraints, constraints["track_width"]),
    }
    entry["markers"] = [_resolved_marker(schedule, i, to_m) for i in range(len(schedule))]
    return entry


def _resolved_marker(schedule, index: int, to_m: float) -> dict[str, Any]:
    """Where the core resolved marker index on the plan: its name, arc length (route units) and time."""
    resolved = schedule.resolved(index)
    return {"name": schedule.name(index), "s": round(resolved.distance / to_m, 6), "t": round(resolved.time, 6)}


def simulate(body: Any) -> dict[str, Any]:
    """Run body["document"] in the simulator with the route's robot: body["path"] (a path name)
    alone, or without one the whole route: its routine if it has one (as tread sim runs it),
    else every path in file order, each started where the robot really ended the one before.
    Returns the summary and the decimated run (route units)."""
    document = document_of(body)
    name = body.get("path")
    if name is not None and not isinstance(name, str):
        raise ApiError("path", f"path must be a path name (a string), got {type(name).__name__}")
    route = _parse(document)
    _, to_m, _ = _units(document)
    if name is None and route.routine is not None:
        return _simulate_routine(route, to_m)
    try:
        specs = [route.path(name)] if name is not None else list(route.paths)
    except KeyError as error:
        raise ApiError("path", str(error.args[0])) from None
    try:
        robot = route.robot()
        plans = []
        for spec in specs:
            path = spec.build()
            plans.append((spec, path, spec.plan(path, robot.track_width)))
    except routes.RouteError as error:
        raise ApiError("document", str(error), waypoint=_waypoint_index(str(error))) from None
    total = sum(trajectory.duration for _, _, trajectory in plans)
    if total > MAX_SIM_TIME:
        raise ApiError("path", f"the plan takes {total:.1f} s; the editor simulates at most {MAX_SIM_TIME:g} s "
                       "(use tread sim)")
    legs = _run_legs(plans, robot)
    return {"path": name, "routine": False, "paths": [spec.name for spec in specs], "summary": _route_summary(legs, to_m),
            "legs": [_leg_summary(spec.name, leg, to_m) for spec, leg in zip(specs, legs)],
            "run": _run_out(legs, to_m)}


def _simulate_routine(route: routes.Route, to_m: float) -> dict[str, Any]:
    """The route's routine run on its robot by tread.route_run.simulate_routine (the RoutineRunner
    on the simulator, as tread sim runs it): the record's figures, one line per step and event,
    and the decimated run; "leg" is the top-level step running at each tick."""
    try:
        run = route_run.simulate_routine(route, SIM_DT, ROUTINE_TIMEOUT)
    except routes.RouteError as error:
        raise ApiError("document", str(error), step=_step_index(str(error))) from None
    record, telemetry = run.record, run.telemetry
    done = not math.isnan(record.finished)
    time = telemetry["time"]
    top = [step for step in record.steps if step.depth == 0]
    leg = np.zeros(len(time))
    for number, step in enumerate(top):
        if not math.isnan(step.started):
            leg[time >= step.started] = number
    keep = _decimate(np.arange(len(time)), SIM_SAMPLES)
    out = {"time": _round(time[keep]), "leg": _round(leg[keep]), "true_heading": _round(telemetry["true_heading"][keep])}
    for key in ("true_x", "true_y", "x", "y"):
        out[key] = _round(telemetry[key][keep] / to_m)
    summary = {"finish_time": float(record.finished) if done else float(time[-1]), "done": done,
               "cancelled": bool(record.cancelled), "fault": str(record.fault), "steps": len(record.steps),
               "events": len(record.events), "timeout": ROUTINE_TIMEOUT,
               "final_x": float(telemetry["true_x"][-1]) / to_m, "final_y": float(telemetry["true_y"][-1]) / to_m}
    return {"path": None, "routine": True, "paths": list(run.plans), "summary": summary, "legs": [],
            "lines": route_run.step_lines(run), "commands": [[name, t] for name, t in run.commands], "run": out}


def _run_legs(plans, robot) -> list[Any]:
    """Simulate each (spec, path, trajectory) in order; leg k + 1 starts from leg k's true end pose
    (a new drivetrain at rest there: the follower ends each path at rest)."""
    from .. import _core
    from ..simulate import simulate as run

    legs = []
    start = None
    for _, path, trajectory in plans:
        result = run(trajectory, robot, None, SIM_DT, path=path, settle_time=SIM_SETTLE_TIME, initial_pose=start)
        telemetry = result.telemetry
        start = _core.Pose2(float(telemetry["true_x"][-1]), float(telemetry["true_y"][-1]),
                            float(telemetry["true_heading"][-1]))
        legs.append(result)
    return legs


def _leg_summary(name: str, result, to_m: float) -> dict[str, Any]:
    summary = dict(result.summary)
    for key in ("rms_cross_track_error", "max_cross_track_error", "final_position_error"):
        summary[key] /= to_m
    return {"path": name, **summary}


def _route_summary(legs: list[Any], to_m: float) -> dict[str, float]:
    """The whole run's figures: RMS and max cross-track error over every tick of every leg, the
    last leg's final errors, the finish time (legs back to back) against the summed plans."""
    cte = np.concatenate([leg.telemetry["true_cross_track_error"] for leg in legs])
    ends = [float(leg.telemetry["time"][-1]) for leg in legs]
    finish = sum(ends[:-1]) + legs[-1].summary["finish_time"]
    duration = sum(leg.summary["duration"] for leg in legs)
    last = legs[-1].summary
    return {"rms_cross_track_error": float(np.sqrt(np.mean(cte**2))) / to_m,
            "max_cross_track_error": float(np.max(np.abs(cte))) / to_m,
            "final_position_error": last["final_position_error"] / to_m,
            "final_heading_error": last["final_heading_error"],
            "finish_time": finish, "duration": duration, "finish_excess": finish - duration}


def _run_out(legs: list[Any], to_m: float) -> dict[str, list[float]]:
    """The legs' telemetry back to back on one clock, decimated to SIM_SAMPLES ticks; "leg" is
    the index of the path each tick belongs to."""
    columns: dict[str, list[np.ndarray]] = {}
    offset = 0.0
    for index, leg in enumerate(legs):
        telemetry = leg.telemetry
        columns.setdefault("time", []).append(telemetry["time"] + offset)
        columns.setdefault("leg", []).append(np.full(len(telemetry["time"]), float(index)))
        for key in ("true_x", "true_y", "x", "y", "lookahead_x", "lookahead_y"):
            if key in telemetry:
                columns.setdefault(key, []).append(telemetry[key] / to_m)
        columns.setdefault("true_heading", []).append(telemetry["true_heading"])
        columns.setdefault("cross_track_error", []).append(telemetry["true_cross_track_error"] / to_m)
        offset += float(telemetry["time"][-1])
    joined = {key: np.concatenate(parts) for key, parts in columns.items() if len(parts) == len(legs)}
    keep = _decimate(np.arange(len(joined["time"])), SIM_SAMPLES)
    return {key: _round(values[keep]) for key, values in joined.items()}


EXPORT_FORMATS = {"wpilib": ".wpilib.json", "csv": ".trajectory.csv", "json": ".trajectory.json"}
"""Trajectory exports of one path the editor offers (tread.trajectory_export), with their file suffix."""
ROUTE_EXPORTS = {"cpp": ".hpp", "jerryio": ".txt"}
"""Exports as tread export writes them: the whole route as a C++ header (tread.cpp_export), one
bezier path as path.jerryio / LemLib text (tread.lemlib_export)."""


def export(body: Any) -> dict[str, Any]:
    """body["document"] exported as body["format"] says: a key of EXPORT_FORMATS (the plan of
    body["path"] as a trajectory file, as tread plan writes it), "cpp" (the route as tread export
    --cpp writes it; body["file"], the route's file name, names the namespace and the source line)
    or "jerryio" (body["path"] as tread export --jerryio writes it). Returns {"file", "text"}."""
    document = document_of(body)
    fmt = body.get("format")
    formats = sorted([*EXPORT_FORMATS, *ROUTE_EXPORTS])
    if fmt not in formats:
        raise ApiError("format", f"format must be one of {formats}, got {routes.short(fmt)}")
    route = _parse(document)
    if fmt == "cpp":
        return _export_cpp(route, body.get("file", "route.json"))
    name = body.get("path")
    if not isinstance(name, str):
        raise ApiError("path", f"path must be a path name (a string), got {type(name).__name__}")
    try:
        spec = route.path(name)
    except KeyError as error:
        raise ApiError("path", str(error.args[0])) from None
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", spec.name).strip("_") or "path"
    if fmt == "jerryio":
        from ..lemlib_export import export_lemlib

        text = _exported(lambda: export_lemlib(route, name))
        return {"file": safe + ROUTE_EXPORTS[fmt], "text": text}
    return {"file": safe + EXPORT_FORMATS[fmt], "text": _trajectory_text(spec, route, fmt)}


def _exported(make) -> Any:
    """make()'s text, or the route error it raises (an infeasible path, a marker past the end, a
    path LemLib text cannot carry) as ApiError naming the document."""
    try:
        return make()
    except routes.RouteError as error:
        raise ApiError("document", str(error), waypoint=_waypoint_index(str(error)),
                       path=_path_index(str(error))) from None


def _export_cpp(route: routes.Route, file: Any) -> dict[str, Any]:
    import dataclasses

    from ..cpp_export import export_cpp, identifier

    if not isinstance(file, str) or not file.strip():
        raise ApiError("file", f"file must be the route's file name (a string), got {routes.short(file)}")
    base = pathlib.PurePath(file.replace("\\", "/")).name
    stem = base[:-5] if base.endswith(".json") else base
    named = dataclasses.replace(route, source=base)
    text = _exported(lambda: export_cpp(named, identifier(stem), generator="tread edit"))
    return {"file": (re.sub(r"[^A-Za-z0-9_.-]+", "_", stem).strip("_") or "route") + ROUTE_EXPORTS["cpp"],
            "text": text}


def _trajectory_text(spec: routes.PathSpec, route: routes.Route, fmt: str) -> str:
    from .. import trajectory_export

    trajectory = _exported(lambda: spec.plan(None, route.robot_track_width()))
    if trajectory.duration > MAX_SIM_TIME:
        raise ApiError("path", f"{spec.where}: the plan takes {trajectory.duration:.1f} s; the editor exports "
                       f"at most {MAX_SIM_TIME:g} s (use tread plan)")
    writers = {"wpilib": trajectory_export.to_wpilib_json, "csv": trajectory_export.to_csv,
               "json": trajectory_export.to_json}
    return writers[fmt](trajectory)


def check_savable(document: dict[str, Any]) -> None:
    """ApiError unless document is a valid route whose every path builds and plans."""
    result = plan({"document": document})
    for entry in result["paths"]:
        if entry["error"] is not None:
            raise ApiError("document", f"not saved: {entry['error']}", waypoint=entry["waypoint"],
                           path=entry["index"])


def route_text(document: dict[str, Any]) -> str:
    """The route file text of a document, as tread import writes one (one point a line)."""
    from ..importers import _dump

    return _dump(document, "") + "\n"


def resolve_target(folder: pathlib.Path, name: Any) -> pathlib.Path:
    """folder/name for a save: a plain .json file name inside folder, never a path out of it."""
    if not isinstance(name, str) or not name:
        raise ApiError("file", f"file must be a file name, got {name!r}")
    if "/" in name or "\\" in name or name in (".", "..") or "\x00" in name:
        raise ApiError("file", f"file must be a plain file name in {folder} (no folders), got {routes.short(name)}")
    if not name.endswith(".json"):
        raise ApiError("file", f"file must end in .json, got {routes.short(name)}")
    target = (folder / name).resolve()
    if target.parent != folder.resolve():
        raise ApiError("file", f"file must stay in {folder}, got {routes.short(name)}")
    return target


def import_file(body: Any) -> dict[str, Any]:
    """Convert another tool's file (body["name"]: its file name; body["content"]: its bytes in
    base64) with tread's importers. Returns the route document, the format and the warnings."""
    from .. import importers

    if not isinstance(body, dict):
        raise ApiError("(body)", "the request body must be a JSON object")
    name, content = body.get("name"), body.get("content")
    if not isinstance(name, str) or not name.strip():
        raise ApiError("name", "name must be the imported file's name (a string)")
    if not isinstance(content, str):
        raise ApiError("content", "content must be the file's bytes in base64 (a string)")
    try:
        data = base64.b64decode(content, validate=True)
    except (binascii.Error, ValueError):
        raise ApiError("content", "content is not valid base64") from None
    if len(data) > MAX_IMPORT_BYTES:
        raise ApiError("content", f"the file has {len(data)} bytes; at most {MAX_IMPORT_BYTES}")
    base = pathlib.PurePath(name.replace("\\", "/")).name or "imported"
    with tempfile.TemporaryDirectory(prefix="tread-import-") as folder:
        file = pathlib.Path(folder) / base
        file.write_bytes(data)
        try:
            result = importers.load(file)
        except ValueError as error:
            raise ApiError("content", str(error).replace(str(file), base)) from None
        except (TypeError, AttributeError, KeyError, IndexError) as error:  # an importer's gap, not a crash
            raise ApiError("content", f"{base}: cannot import ({type(error).__name__}: {error})") from None
    warnings = [w.replace(str(file), base) for w in result.warnings]
    return {"document": result.raw, "format": result.format, "warnings": warnings}
