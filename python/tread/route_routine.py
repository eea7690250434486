"""The ``routine`` section of a route file: one object per step, ``{"step": name, ...fields}``.

The step names and fields are the routine contract shared with the C++ ``tread::Routine``
builder, the editor's step list and the PathPlanner ``.auto`` importer (docs/formats.md,
"Routines"). This module converts a validated section to SI units (:class:`RoutineStep`) and
checks what the schema cannot: finite numbers, path, marker and command names, and at most one
branch of a parallel group holding motion steps. Errors name the field:
``route.json: routine[3].heading: must be finite, got nan``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Iterator

DRIVE_MOTIONS = ("move_to_point", "move_to_pose", "drive_distance", "follow")
"""Motion steps whose distances are lengths (m) and speeds m/s."""
TURN_MOTIONS = ("turn_to_heading", "turn_to_point", "swing_to_heading")
"""Motion steps whose distances are angles (rad) and speeds rad/s."""
MOTIONS = DRIVE_MOTIONS + TURN_MOTIONS
DIRECTIONS = ("shortest", "clockwise", "counter_clockwise")
SIDES = ("left", "right")
UNTIL = ("all", "any", "first")

# Units of a field: "length" (the file's length unit), "angle" (its angle unit), "time" (s),
# "extent" (length for a drive motion, angle for a turn), "rate" (extent per second), "number",
# "bool", "text", or a tuple of the allowed words.
_EXIT_OPTIONS = {"timeout": "time", "max_speed": "rate", "min_speed": "rate", "early_exit_range": "extent",
                 "settle_error": "extent", "settle_time": "time", "stop_speed": "rate", "stop_time": "time"}
STEP_FIELDS: dict[str, dict[str, Any]] = {
    "move_to_point": {"x": "length", "y": "length", "forwards": "bool", **_EXIT_OPTIONS},
    "move_to_pose": {"x": "length", "y": "length", "heading": "angle", "forwards": "bool", "lead": "number",
                     **_EXIT_OPTIONS},
    "turn_to_heading": {"heading": "angle", "direction": DIRECTIONS, **_EXIT_OPTIONS},
    "turn_to_point": {"x": "length", "y": "length", "forwards": "bool", "direction": DIRECTIONS, **_EXIT_OPTIONS},
    "swing_to_heading": {"heading": "angle", "side": SIDES, "direction": DIRECTIONS, **_EXIT_OPTIONS},
    "drive_distance": {"distance": "length", "heading": "angle", **_EXIT_OPTIONS},
    "follow": {"path": "text", "timeout": "time", "early_exit_range": "length"},
    "wait_until": {"distance": "extent", "time": "time", "fraction": "number", "event": "text"},
    "wait_until_done": {},
    "wait": {"time": "time"},
    "command": {"name": "text"},
    "parallel": {"branches": "branches", "until": UNTIL},
    "cancel_all": {},
}
"""Every step's fields and their units (the schema's `step` definitions list the same)."""
REQUIRED = {"move_to_point": ("x", "y"), "move_to_pose": ("x", "y", "heading"), "turn_to_heading": ("heading",),
            "turn_to_point": ("x", "y"), "swing_to_heading": ("heading", "side"), "drive_distance": ("distance",),
            "follow": ("path",), "wait": ("time",), "command": ("name",), "parallel": ("branches",)}
"""The fields each step must have (wait_until: exactly one of distance, time, fraction, event)."""
WAIT_UNTIL_CONDITIONS = ("distance", "time", "fraction", "event")


class RoutineError(ValueError):
    """A routine section that is not valid (the message names the step and the field)."""


@dataclasses.dataclass(frozen=True)
class RoutineStep:
    """One step of a routine in SI units (m, rad, s): ``step`` is its contract name, ``fields``
    its values (without ``step`` and ``branches``), ``branches`` a parallel group's branches."""

    step: str
    fields: dict[str, Any]
    branches: tuple[tuple["RoutineStep", ...], ...] = ()
    where: str = ""

    @property
    def is_motion(self) -> bool:
        """True for a motion step (it drives the robot)."""
        return self.step in MOTIONS

    def holds_motion(self) -> bool:
        """True if this step is a motion or a parallel group with a motion in a branch."""
        return self.is_motion or any(step.holds_motion() for branch in self.branches for step in branch)

    def walk(self) -> Iterator["RoutineStep"]:
        """This step and every step in its branches, in file order."""
        yield self
        for branch in self.branches:
            for step in branch:
                yield from step.walk()


def walk(steps) -> Iterator[RoutineStep]:
    """Every step of a routine (parallel branches included), in file order."""
    for step in steps:
        yield from step.walk()


def _scale(kind: Any, motion_kind: str, to_m: float, to_rad: float) -> float | None:
    """The factor from file units to SI for a field of unit kind, None for a non-number."""
    extent = to_rad if motion_kind == "turn" else to_m
    return {"length": to_m, "angle": to_rad, "time": 1.0, "number": 1.0, "extent": extent,
            "rate": extent}.get(kind) if isinstance(kind, str) else None


class _Parser:
    def __init__(self, source: str, to_m: float, to_rad: float, path_names, marker_names, declared_commands):
        self.source, self.to_m, self.to_rad = source, to_m, to_rad
        self.path_names, self.marker_names = list(path_names), set(marker_names)
        self.declared = declared_commands

    def fail(self, where: str, message: str):
        raise RoutineError(f"{self.source}: {where}: {message}")

    def steps(self, raw_steps: list, where: str, motion_kind: str) -> tuple[tuple[RoutineStep, ...], str]:
        """(the steps, the kind of the last motion: "drive", "turn" or "")."""
        out = []
        for index, raw in enumerate(raw_steps):
            step, motion_kind = self.step(raw, f"{where}[{index}]", motion_kind)
            out.append(step)
        return tuple(out), motion_kind

    def step(self, raw: dict, where: str, motion_kind: str) -> tuple[RoutineStep, str]:
        name = raw["step"]
        kind = "turn" if name in TURN_MOTIONS else "drive" if name in DRIVE_MOTIONS else motion_kind
        fields: dict[str, Any] = {}
        for key, unit in STEP_FIELDS[name].items():
            if key not in raw or unit == "branches":
                continue
            value = raw[key]
            factor = _scale(unit, kind, self.to_m, self.to_rad)
            if factor is not None:
                if not math.isfinite(value):
                    self.fail(f"{where}.{key}", f"must be finite, got {value}")
                value = value * factor
            fields[key] = value
        branches: tuple[tuple[RoutineStep, ...], ...] = ()
        if name == "parallel":
            parsed = []
            for b, raw_branch in enumerate(raw["branches"]):
                branch, _ = self.steps(raw_branch, f"{where}.branches[{b}]", motion_kind)
                parsed.append(branch)
            branches = tuple(parsed)
            moving = [b for b, branch in enumerate(branches) if any(s.holds_motion() for s in branch)]
            if len(moving) > 1:
                self.fail(f"{where}.branches", f"branches {moving} hold motion steps; at most one branch of a "
                          "parallel group may (the robot runs one motion at a time)")
            for b in moving:
                kinds = [s.step for s in walk(branches[b]) if s.is_motion]
                kind = "turn" if kinds[-1] in TURN_MOTIONS else "drive"
        self.check_names(name, fields, where)
        return RoutineStep(name, fields, branches, where), kind

    def check_names(self, name: str, fields: dict, where: str) -> None:
        if name == "follow" and fields["path"] not in self.path_names:
            self.fail(f"{where}.path", f"no path named {fields['path']!r}; paths: {self.path_names}")
        if name == "command" and self.declared is not None and fields["name"] not in self.declared:
            self.fail(f"{where}.name", f"{fields['name']!r} is not in the route's commands {self.declared}")
        if name == "wait_until" and "event" in fields and fields["event"] not in self.marker_names:
            self.fail(f"{where}.event", f"no marker named {fields['event']!r} on any path; markers: "
                      f"{sorted(self.marker_names)}")


def precheck(raw: Any, source: str, where: str = "routine") -> None:
    """Checks made before the schema for a clearer message than its oneOf gives: a wait_until
    with not exactly one condition. Other shapes are left to the schema."""
    if not isinstance(raw, list):
        return
    for index, step in enumerate(raw):
        at = f"{where}[{index}]"
        if not isinstance(step, dict):
            continue
        if step.get("step") == "wait_until":
            given = [key for key in WAIT_UNTIL_CONDITIONS if key in step]
            if len(given) != 1:
                raise RoutineError(f"{source}: {at}: wait_until needs exactly one of {', '.join(WAIT_UNTIL_CONDITIONS)}"
                                   f", got {given or 'none'}")
        branches = step.get("branches") if step.get("step") == "parallel" else None
        if isinstance(branches, list):
            for b, branch in enumerate(branches):
                precheck(branch, source, f"{at}.branches[{b}]")


def parse_routine(raw: list | None, source: str, to_m: float, to_rad: float, path_names, marker_names,
                  declared_commands: list[str] | None = None) -> tuple[RoutineStep, ...] | None:
    """The SI steps of a schema-valid routine section, or None without one. Raises RoutineError."""
    if raw is None:
        return None
    steps, _ = _Parser(source, to_m, to_rad, path_names, marker_names, declared_commands).steps(raw, "routine", "")
    return steps


def command_names(steps, marker_names=()) -> list[str]:
    """The named commands a routine runs (its command steps) and then the path markers' names
    (a marker runs the command of its name), each once, in first-appearance order."""
    names: list[str] = []
    for step in walk(steps or ()):
        if step.step == "command" and step.fields["name"] not in names:
            names.append(step.fields["name"])
    for name in marker_names:
        if name not in names:
            names.append(name)
    return names


def step_schema() -> dict[str, Any]:
    """The JSON Schema definitions of a routine step (route.schema.json's ``$defs.step``), made
    from STEP_FIELDS so the two cannot differ (tests/python/test_route_routine.py checks the
    shipped schema against this)."""
    def field(unit):
        if unit == "bool":
            return {"type": "boolean"}
        if unit == "text":
            return {"type": "string", "minLength": 1}
        if isinstance(unit, tuple):
            return {"enum": list(unit)}
        if unit == "branches":
            return {"type": "array", "minItems": 1, "items": {"type": "array", "items": {"$ref": "#/$defs/step"}}}
        return {"type": "number"}

    bounds = {"timeout": {"exclusiveMinimum": 0}, "max_speed": {"exclusiveMinimum": 0}, "min_speed": {"minimum": 0},
              "early_exit_range": {"minimum": 0}, "settle_error": {"exclusiveMinimum": 0},
              "settle_time": {"minimum": 0}, "stop_speed": {"exclusiveMinimum": 0}, "stop_time": {"minimum": 0},
              "lead": {"minimum": 0, "maximum": 1}, "fraction": {"minimum": 0, "maximum": 1}}
    branches = []
    for name, fields in STEP_FIELDS.items():
        properties: dict[str, Any] = {"step": True, "description": True}
        for key, unit in fields.items():
            spec = field(unit)
            if key in bounds or (key == "time" and name in ("wait", "wait_until")) or (
                    key == "distance" and name == "wait_until"):
                spec.update(bounds.get(key, {"minimum": 0}))
            properties[key] = spec
        then: dict[str, Any] = {"properties": properties, "additionalProperties": False}
        if name in REQUIRED:
            then["required"] = list(REQUIRED[name])
        if name == "wait_until":
            then["oneOf"] = [{"required": [key]} for key in WAIT_UNTIL_CONDITIONS]
        branches.append({"if": {"properties": {"step": {"const": name}}}, "then": then})
    return {
        "description": "One routine step: {\"step\": name, ...fields} (docs/formats.md, \"Routines\"). Lengths and "
                       "angles in the declared units; a turn's distances and speeds in the angle unit.",
        "type": "object",
        "required": ["step"],
        "properties": {"step": {"enum": list(STEP_FIELDS)}, "description": {"type": "string"}},
        "allOf": branches,
    }
