"""PathPlanner ``.auto`` files (JSON) to a tread route with a routine.

An auto is a tree of commands: ``sequential``, ``parallel``, ``race`` and ``deadline`` groups
(``data.commands``), ``wait`` (``data.waitTime``, s), ``named`` (``data.name``) and ``path``
(``data.pathName``: a ``.path`` file in the project's paths folder, ``../paths/<name>.path``
from the autos folder). Two layouts: 2025 (``"version": "2025.0"``, ``resetOdom``) and 2024
(``"version": 1.0``, ``startingPose``). Each path is imported with the PathPlanner path importer;
the tree becomes the route's ``routine`` (docs/importers.md, "PathPlanner autos"):

- a path: ``follow`` then ``wait_until_done`` (a PathPlanner path command ends when the path
  does); a path split into pieces (a cusp) follows each piece in turn;
- a named command: ``command`` (tread runs it once, at once);
- a wait: ``wait``;
- a sequential group: its commands in order, in the enclosing sequence;
- parallel, race, deadline: ``parallel`` with ``until`` ``all``, ``any``, ``first`` (the deadline
  is the first command, so the first branch).
"""

from __future__ import annotations

import json
import pathlib
from typing import Any

from . import pathplanner
from ._common import Fields, ImportFileError, file_name, finish, where

_GROUPS = {"parallel": "all", "race": "any", "deadline": "first"}
_KINDS = ("sequential", "parallel", "race", "deadline", "wait", "named", "path")
_LATEST = "2025.0"


def looks_like(document: Any) -> bool:
    """True for a PathPlanner auto: a command tree and no waypoints (Choreo autos included)."""
    return isinstance(document, dict) and "command" in document and "waypoints" not in document


def paths_folder(file: pathlib.Path) -> pathlib.Path:
    """The project's paths folder for an auto: ``deploy/pathplanner/paths`` beside the autos folder."""
    return file.resolve().parent.parent / "paths"


class _Converter:
    def __init__(self, source: str, folder: pathlib.Path | None, warnings: list[str]):
        self.fields = Fields(source)
        self.source, self.folder, self.warnings = source, folder, warnings
        self.pieces: dict[str, list[str]] = {}  # PathPlanner path name -> its tread path names
        self.paths: list[dict[str, Any]] = []
        self.first_path: str | None = None

    def steps(self, command: Any, at: list) -> list[dict[str, Any]]:
        """The routine steps of one command (a sequential group gives several)."""
        if not isinstance(command, dict):
            self.fields.fail(at, f"must be a command object, got {type(command).__name__}")
        kind = self.fields.get(command, "type", at)
        data = command.get("data")
        data = data if isinstance(data, dict) else {}
        if kind not in _KINDS:
            self.fields.fail([*at, "type"], f"{kind!r} is not a PathPlanner command type ({', '.join(_KINDS)})")
        if kind == "named":
            name = data.get("name")
            if not isinstance(name, str) or not name:
                self.warnings.append(f"{self.fields_where(at)}: a named command with no name: dropped")
                return []
            return [{"step": "command", "name": name}]
        if kind == "wait":
            time = self.fields.field_number(data, "waitTime", [*at, "data"])
            if time < 0:
                self.fields.fail([*at, "data", "waitTime"], f"must be >= 0 s, got {time:g}")
            return [{"step": "wait", "time": time}]
        if kind == "path":
            name = data.get("pathName")
            if not isinstance(name, str) or not name:
                self.warnings.append(f"{self.fields_where(at)}: a path command with no path chosen: dropped")
                return []
            steps = []
            for piece in self.path(name, [*at, "data", "pathName"]):
                steps += [{"step": "follow", "path": piece}, {"step": "wait_until_done"}]
            return steps
        children = self.fields.array(data.get("commands") if "commands" in data else [], [*at, "data", "commands"])
        if kind == "sequential":
            steps = []
            for index, child in enumerate(children):
                steps += self.steps(child, [*at, "data", "commands", index])
            return steps
        branches = [self.steps(child, [*at, "data", "commands", index]) for index, child in enumerate(children)]
        if not children:
            self.warnings.append(f"{self.fields_where(at)}: an empty {kind} group: dropped")
            return []
        moving = [index for index, branch in enumerate(branches) if _holds_follow(branch)]
        if len(moving) > 1:
            self.fields.fail([*at, "data", "commands"], f"a {kind} group with paths in commands {moving}: a "
                             "differential robot follows one path at a time (tread allows motion steps in one "
                             "branch of a parallel group)")
        if kind == "deadline" and not branches[0]:
            self.warnings.append(f"{self.fields_where(at)}: the deadline (first command) of this group was dropped, "
                                 "so the group ends at once")
        return [{"step": "parallel", "until": _GROUPS[kind], "branches": branches}]

    def fields_where(self, at: list) -> str:
        return f"{self.source}: {where(at)}"

    def path(self, name: str, at: list) -> list[str]:
        """The tread path names of PathPlanner path name, importing its file on first use."""
        if name in self.pieces:
            return self.pieces[name]
        if self.folder is None:
            self.fields.fail(at, f"path {name!r}: the auto was not read from a file, so its paths folder is unknown")
        file = self.folder / f"{name}.path"
        try:
            text = file.read_text(encoding="utf-8-sig")
        except OSError as error:
            self.fields.fail(at, f"cannot read the path {name!r} ({file}): {error.strerror or error}; an auto's "
                             "paths are in deploy/pathplanner/paths beside its autos folder")
        try:
            document = json.loads(text)
        except ValueError as error:
            raise ImportFileError(f"{file}: invalid JSON: {error}") from None
        if not pathplanner.looks_like(document):
            raise ImportFileError(f"{file}: not a PathPlanner path (no 'waypoints'), named by {self.source}")
        imported = pathplanner.import_pathplanner(document, str(file), name, file=file)
        top = imported.raw.get("constraints", {})
        names = []
        for entry in imported.raw["paths"]:
            entry = dict(entry)
            entry["constraints"] = {**top, **entry.get("constraints", {})}  # each .path has its own limits
            self.paths.append(entry)
            names.append(entry["name"])
        self.warnings.extend(f"path {name!r}: {warning}" for warning in imported.warnings)
        self.pieces[name] = names
        self.first_path = self.first_path or name
        return names


def _holds_follow(steps: list[dict[str, Any]]) -> bool:
    return any(s["step"] == "follow" or (s["step"] == "parallel" and any(_holds_follow(b) for b in s["branches"]))
               for s in steps)


def import_auto(document: dict[str, Any], source: str, name: str, *, file: pathlib.Path | None = None):
    """Convert a parsed PathPlanner auto; returns an ImportedRoute with paths and a routine.

    file: where the .auto was read from; its paths are read from ``../paths/<name>.path``.
    Raises ImportFileError naming the file and the field (a Choreo auto, an unknown command type,
    a missing path file, paths in two branches of one group).
    """
    version = document.get("version")
    if document.get("choreoAuto") is True:
        raise ImportFileError(f"{source}: a Choreo auto (PathPlanner .auto with choreoAuto true, version {version!r}): "
                              "its paths are Choreo trajectories, which tread imports one by one (tread import "
                              "deploy/choreo/<name>.traj), not as a routine; write the routine in the route's "
                              "routine section")
    warnings: list[str] = []
    numeric = isinstance(version, (int, float)) and not isinstance(version, bool)
    label = "PathPlanner auto 2024 (version 1.0)" if numeric and float(version) == 1.0 else f"PathPlanner auto {version}"
    if not (numeric and float(version) == 1.0) and str(version) != _LATEST:
        warnings.append(f"version {version!r} is not one tread knows ({_LATEST!r} or 1.0); read with the 2025 layout")
    converter = _Converter(source, paths_folder(file) if file is not None else None, warnings)
    routine = converter.steps(document["command"], ["command"])
    if not converter.paths:
        raise ImportFileError(f"{source}: the auto follows no path: a tread route needs at least one path (add the "
                              "moves to the route's routine by hand)")
    document_out: dict[str, Any] = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} ({label}) by tread.importers.",
        "units": {"length": "m", "angle": "deg"},
        "paths": converter.paths,
        "routine": routine,
    }
    _starting_pose(document, converter.fields, warnings)
    metadata = {key: document[key] for key in ("folder", "resetOdom") if key in document}
    metadata["pathplanner_paths"] = dict(converter.pieces)
    return finish(document_out, source, label, warnings, metadata=metadata)


def _starting_pose(document: dict, fields: Fields, warnings: list[str]) -> None:
    """2024's startingPose: a differential robot starts where its first path starts, facing along
    it, so the pose is not carried (the route's start defaults to the first path's start); its
    rotation is a holonomic robot's heading."""
    pose = document.get("startingPose")
    if isinstance(pose, dict):
        position = fields.point(fields.get(pose, "position", "startingPose"), ["startingPose", "position"])
        rotation = fields.field_number(pose, "rotation", "startingPose")
        warnings.append(f"startingPose ({position[0]:g}, {position[1]:g}) m, {rotation:g} deg not carried: the routine "
                        "starts at its first path's start, facing along the path (a rotation is a holonomic robot's)")
