"""Files that are not paths, recognized so the error says what the file is and what to do.

Each check raises ImportFileError naming the file, the format and version detected, and the way
forward (which file to import instead). They run before the importers, so a Choreo auto or a
Choreo project never reaches the path readers and fails there with a field error.
"""

from __future__ import annotations

import re
from typing import Any

from ._common import ImportFileError

_WPILOG_MAGIC = b"WPILOG"
_CODE_PATTERNS = [
    ("Java", re.compile(r"^\s*(package\s+[\w.]+;|import\s+[\w.]+(\.\*)?;|public\s+(final\s+)?class\s)", re.M)),
    ("C++", re.compile(r"^\s*(#include\s*[<\"]|#pragma\s+once|namespace\s+\w+\s*\{)", re.M)),
    ("Python", re.compile(r"^\s*(from\s+[\w.]+\s+import\s|import\s+\w+\s*$|def\s+\w+\(|class\s+\w+[(:])", re.M)),
    ("Kotlin", re.compile(r"^\s*(fun\s+\w+\(|val\s+\w+\s*=|object\s+\w+\s*\{)", re.M)),
]
_TIME_COLUMNS = ("t", "time", "timestamp", "dt", "time_s", "t_s")


def check_bytes(data: bytes, source: str) -> None:
    """Binary formats and empty files."""
    if data.startswith(_WPILOG_MAGIC):
        version = int.from_bytes(data[6:8], "little") if len(data) >= 8 else None
        shown = f" version {version >> 8}.{version & 0xFF}" if version is not None else ""
        raise ImportFileError(f"{source}: a WPILib data log (WPILOG{shown}): a recorded drive, not a path. "
                              "Import the path file the robot followed (.path, .traj, PathWeaver path), or read "
                              "the log with WPILib's DataLogReader / AdvantageScope")
    if not data.strip():
        empty(data.decode("utf-8", "replace"), source)


def empty(text: str, source: str) -> None:
    what = "empty file (0 bytes)" if not text else f"empty file ({len(text)} whitespace characters, no content)"
    raise ImportFileError(f"{source}: {what}: nothing to import. Export the path again from its tool "
                          "(PathPlanner .path, Choreo .traj, path.jerryio .txt, PathWeaver path)")


def check_json(document: Any, source: str) -> None:
    """JSON files of the supported tools that hold no path: autos, projects, settings, routes."""
    if not isinstance(document, dict):
        return
    version = document.get("version")
    if "command" in document and "waypoints" not in document and document.get("choreoAuto") is True:
        names = sorted(set(_auto_paths(document.get("command"))))
        listed = (f"; it names {len(names)} trajector(ies): " + ", ".join(repr(n) for n in names)) if names else ""
        raise ImportFileError(f"{source}: a Choreo auto (PathPlanner .auto with choreoAuto true, version {version!r}): "
                              f"a routine over Choreo trajectories{listed}. tread imports PathPlanner autos of "
                              "PathPlanner paths; import each trajectory (deploy/choreo/<name>.traj) and write the "
                              "routine in the route's routine section")
    if "config" in document and "type" in document and "trajectory" not in document and "waypoints" not in document:
        raise ImportFileError(f"{source}: a Choreo project (.chor, version {version!r}, {document.get('type')!r} "
                              "drive): the robot config and variables, not a trajectory. Import the project's .traj "
                              "files (in the same folder), one per trajectory")
    if "robotConfiguration" in document and isinstance(document.get("paths"), dict):
        names = sorted(document["paths"])
        raise ImportFileError(f"{source}: a Choreo 2024 project (.chor, version {version!r}) with {len(names)} path(s) "
                              f"({', '.join(repr(n) for n in names[:6])}{', ...' if len(names) > 6 else ''}): tread "
                              "reads Choreo 2025 and later trajectories. Open it in Choreo 2025 or later, which writes "
                              "one .traj per path beside the project, and import those")
    if any(k in document for k in ("defaultMaxVel", "holonomicMode", "robotWidth")) and "waypoints" not in document:
        raise ImportFileError(f"{source}: PathPlanner project settings (settings.json): robot and default limits, "
                              "not a path. Import the .path files in the paths folder beside it; the importer reads "
                              "these settings for paths with useDefaultConstraints")
    if "lengthUnit" in document and "gameName" in document:
        raise ImportFileError(f"{source}: a PathWeaver project file (pathweaver.json, game "
                              f"{document.get('gameName')!r}): units and field, not a path. Import the path files in "
                              "its Paths folder; the importer reads this file for their units and field")
    if document.get("format") == "tread-route":
        raise ImportFileError(f"{source}: already a tread route (tread-route version {version!r}): use it directly "
                              "(tread path FILE, tread.route.load_route)")


def _auto_paths(command: Any) -> list[str]:
    """The path names a PathPlanner auto's command tree refers to."""
    if not isinstance(command, dict):
        return []
    data = command.get("data") or {}
    names = []
    if command.get("type") == "path" and isinstance(data.get("pathName"), str):
        names.append(data["pathName"])
    for child in data.get("commands") or []:
        names += _auto_paths(child)
    return names


def check_text(text: str, source: str) -> None:
    """Text formats that are not paths: older PathWeaver, Pathfinder output, code, recorded logs."""
    first = text.lstrip("\ufeff").split("\n", 1)[0].strip()
    cells = [c.strip() for c in first.split(",")]
    if cells[:5] == ["X", "Y", "Tangent X", "Tangent Y", "Fixed Theta"] and "Reversed" not in cells:
        raise ImportFileError(f"{source}: a PathWeaver 2019 path (header {first!r}, no 'Reversed' column; y measured "
                              "from the field's bottom edge, made for Pathfinder): tread reads PathWeaver 2020 and "
                              "later. Open the project in PathWeaver 2020 or later, save the path, and import the "
                              "saved file")
    lowered = [c.lower() for c in cells]
    if lowered[:3] == ["dt", "x", "y"] and "heading" in lowered:
        raise ImportFileError(f"{source}: a Pathfinder trajectory (PathWeaver 2019 output, .pf1.csv; columns "
                              f"{first!r}): timed samples, not a path. Import the path file it was generated from "
                              "(PathWeaver/Paths/<name>)")
    if len(cells) >= 3 and lowered[0] in _TIME_COLUMNS and all(re.fullmatch(r"[A-Za-z_][\w .()/\[\]-]*", c) for c in cells):
        raise ImportFileError(f"{source}: a recorded or timed log (CSV with a time column, header {first[:80]!r}): "
                              "samples of a drive over time, not a path. Import the path file the robot followed "
                              "(.path, .traj, path.jerryio .txt, PathWeaver path)")
    head = text[:20000]
    for language, pattern in _CODE_PATTERNS:
        if pattern.search(head) and not _has_path_markers(head):
            raise ImportFileError(f"{source}: {language} source code, not a path file (generated or written code). "
                                  "Import the file the code was generated from (PathPlanner .path, Choreo .traj, "
                                  "path.jerryio .txt, PathWeaver path)")


def _has_path_markers(text: str) -> bool:
    return "#PATH.JERRYIO-DATA" in text or "endData" in text or "#PATH-POINTS-START" in text
