"""Bring PathPlanner, path.jerryio (LemLib), Choreo and WPILib PathWeaver files to tread.

``load(file)`` reads a file, finds its format from its content, and returns an
:class:`ImportedRoute`: a :class:`tread.route.Route` (schema-checked through
``tread.route.parse_route``; ``.build()`` gives the tread.Path objects) plus ``warnings`` (what
the file holds that a differential-drive route does not carry), ``reference`` (trajectories or
point lists stored in the file, as numpy arrays) and ``metadata``.

``to_route_json(result)`` gives the route file text; ``import_command(file, out)`` is what
``tread import FILE --out route.json`` runs. A file that is not one of these formats, or a
malformed one, raises :class:`ImportFileError` (a ``ValueError``) naming the file and the field.

Example::

    from tread import importers

    result = importers.load("paths/Amp Collect.path")
    for warning in result.warnings:
        print("note:", warning)
    paths = result.build()                      # {name: tread.Path}
    text = importers.to_route_json(result)      # a tread-route file
"""

from __future__ import annotations

import json
import os
import pathlib
import sys
from typing import Callable, Union

from . import choreo, jerryio, pathplanner, pathplanner_auto, pathweaver, refusals, wpilib_json
from ._common import ImportedRoute, ImportFileError, Samples, bezier_arc_length_at, parse_json

__all__ = ["ImportedRoute", "ImportFileError", "Samples", "bezier_arc_length_at", "detect_format", "load",
           "read_trajectory", "load_trajectory", "to_route_json", "import_command", "FORMATS"]

PathLike = Union[str, "os.PathLike[str]"]

FORMATS = {
    "pathplanner": "PathPlanner .path (2025, 2024 version 1.0, 2023, 2022)",
    "pathplanner-auto": "PathPlanner .auto (2025, 2024 version 1.0): its paths and a routine",
    "jerryio": "path.jerryio LemLib v0.4 / v0.5, LemLib Tarball v0.5, path.jerryio v0.1 (.txt) and LemLib v1.0 (binary)",
    "choreo": "Choreo .traj versions 1 to 3 (2025, 2026; differential)",
    "pathweaver": "WPILib PathWeaver path CSV (2020 and later)",
    "wpilib-trajectory": "WPILib trajectory JSON (.wpilib.json): read with read_trajectory()",
}


def _read(file: PathLike) -> tuple[pathlib.Path, str, str | bytes]:
    """(path, source name, text); the bytes instead of the text for a binary LemLib v1.0 file."""
    path = pathlib.Path(file)
    source = str(file)
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ImportFileError(f"{source}: cannot read: {error.strerror or error}") from None
    if jerryio.is_lemlib_v1(data):
        return path, source, data
    refusals.check_bytes(data, source)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise ImportFileError(f"{source}: not a text file (byte {error.start} is not UTF-8); expected one of: "
                              + "; ".join(FORMATS.values())) from None
    return path, source, text


def _stem(path: pathlib.Path) -> str:
    name = path.name
    for suffix in (".wpilib.json", ".path", ".auto", ".traj", ".txt", ".json", ".csv"):
        if name.lower().endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)]
    return name


def _detect(text: str, source: str):
    """(format key, parsed JSON or None)."""
    if isinstance(text, bytes):
        return "jerryio", None
    stripped = text.lstrip()
    if not stripped:
        refusals.empty(text, source)
    if stripped.startswith(("{", "[")):
        document = parse_json(text, source)
        if wpilib_json.looks_like(document):
            return "wpilib-trajectory", document
        refusals.check_json(document, source)
        if pathplanner_auto.looks_like(document):
            return "pathplanner-auto", document
        if choreo.looks_like(document):
            return "choreo", document
        if pathplanner.looks_like(document):
            return "pathplanner", document
        keys = sorted(document)[:8] if isinstance(document, dict) else f"a list of {len(document)}"
        raise ImportFileError(f"{source}: JSON, but not a PathPlanner path ('waypoints'), a Choreo trajectory "
                              f"('trajectory') or a WPILib trajectory (a list of states); found {keys}")
    refusals.check_text(text, source)
    if pathweaver.looks_like(text):
        return "pathweaver", None
    if jerryio.looks_like(text):
        return "jerryio", None
    first = stripped.split("\n", 1)[0][:60]
    raise ImportFileError(f"{source}: not a recognized path file (first line {first!r}); expected one of: "
                          + "; ".join(FORMATS.values()))


def detect_format(file: PathLike) -> str:
    """The format key of a file (a key of FORMATS), from its content. Raises ImportFileError."""
    _, source, text = _read(file)
    return _detect(text, source)[0]


def load(file: PathLike, *, field_height: float | None = None, length_unit: str | None = None,
         knot_spacing: float | None = None, full_speed: float | None = None) -> ImportedRoute:
    """Read a PathPlanner (path or auto), path.jerryio, Choreo or PathWeaver file as a tread route.

    field_height, length_unit: PathWeaver only (see tread.importers.pathweaver.import_pathweaver).
    knot_spacing: Choreo only (see tread.importers.choreo.import_choreo).
    full_speed: path.jerryio only, m/s at the file's top speed (see tread.importers.jerryio).
    Raises ImportFileError (a ValueError) naming the file and the field for a file of no supported
    format, a malformed one, or a WPILib trajectory JSON (a timed trajectory, not a path: use
    read_trajectory).
    """
    path, source, text = _read(file)
    kind, document = _detect(text, source)
    stem = _stem(path)
    if kind == "pathplanner":
        return pathplanner.import_pathplanner(document, source, stem, file=path)
    if kind == "pathplanner-auto":
        return pathplanner_auto.import_auto(document, source, stem, file=path)
    if kind == "choreo":
        return choreo.import_choreo(document, source, stem, knot_spacing=knot_spacing)
    if kind == "jerryio":
        if isinstance(text, bytes):
            return jerryio.import_lemlib_v1(text, source, stem, full_speed=full_speed)
        return jerryio.import_jerryio(text, source, stem, full_speed=full_speed)
    if kind == "pathweaver":
        return pathweaver.import_pathweaver(text, source, stem, file=path, field_height=field_height,
                                            length_unit=length_unit)
    raise ImportFileError(f"{source}: a WPILib trajectory (timed states), not a path: read it with "
                          "tread.importers.read_trajectory(), or import the PathWeaver path it was made from")


def read_trajectory(file: PathLike) -> Samples:
    """The timed samples of a Choreo .traj or a WPILib .wpilib.json as float64 columns.

    Choreo: t, x, y, heading (wrapped to (-pi, pi]), heading_unwrapped, vl, vr, v = (vl + vr) / 2,
    and omega, al, ar, fl, fr when present. WPILib: t, velocity, acceleration, x, y, heading,
    curvature. Units are in ``samples.units``.
    """
    path, source, text = _read(file)
    kind, document = _detect(text, source)
    if kind == "wpilib-trajectory":
        return wpilib_json.states_from_document(document, source, _stem(path))
    if kind == "choreo":
        name = document.get("name") if isinstance(document.get("name"), str) else _stem(path)
        return choreo.read_samples(document, source, name or _stem(path))
    raise ImportFileError(f"{source}: a {FORMATS[kind]} holds no timed trajectory; use load()")


def load_trajectory(file: PathLike, *, track_width: float | None = None):
    """A Choreo .traj or a WPILib .wpilib.json as a tread.Trajectory that follows its samples exactly.

    ``sample(t_i)`` gives each stored sample's position, heading and velocity
    (``tread.Trajectory.from_samples``): the robot follows the other tool's own plan rather than a
    re-plan from its waypoints. Where the velocity changes sign the trajectory stops at the
    interpolated zero crossing. track_width (m): sets the states' wheel speeds; default: the
    file's (Choreo version 3 ``trajectory.config.differentialTrackWidth``), else 0.
    Raises ImportFileError for another format or an ungenerated trajectory.
    """
    from .. import _core

    path, source, text = _read(file)
    kind, document = _detect(text, source)
    samples = read_trajectory(file)
    if kind == "choreo":
        velocity = samples["v"]
        heading = samples["heading_unwrapped"]
        config = (document.get("trajectory") or {}).get("config")
        if track_width is None and isinstance(config, dict) and isinstance(config.get("differentialTrackWidth"), (int, float)):
            track_width = float(config["differentialTrackWidth"])
    else:
        velocity, heading = samples["velocity"], samples["heading"]
    try:
        return _core.Trajectory.from_samples(samples["t"], samples["x"], samples["y"], heading, velocity,
                                             track_width=track_width or 0.0)
    except ValueError as error:
        raise ImportFileError(f"{source}: {error}") from None


def to_route_json(result: ImportedRoute) -> str:
    """The tread-route file text of an imported route: JSON, 2-space indent, each point or pose on
    one line, a final newline. Numbers are written with all their digits (they read back exactly)."""
    return _dump(result.raw, "") + "\n"


def _dump(value, indent: str) -> str:
    if isinstance(value, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        return json.dumps(value)
    inner = indent + "  "
    if isinstance(value, dict) and value:
        items = [f"{inner}{json.dumps(str(k))}: {_dump(v, inner)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list) and value:
        return "[\n" + ",\n".join(inner + _dump(v, inner) for v in value) + "\n" + indent + "]"
    return json.dumps(value)


def import_command(file: PathLike, out: PathLike | None = None, *, field_height: float | None = None,
                   length_unit: str | None = None, knot_spacing: float | None = None,
                   full_speed: float | None = None, warn: Callable[[str], None] | None = None) -> str:
    """What ``tread import FILE [--out route.json]`` does: convert FILE, return the route JSON text.

    With out, the text is also written there atomically (an existing file is replaced only once
    the new one is complete). Each warning goes to warn (default: ``warning: ...`` on stderr).
    Raises ImportFileError (ValueError) on a bad file; nothing is written then.
    """
    from ..io import atomic_write_text

    result = load(file, field_height=field_height, length_unit=length_unit, knot_spacing=knot_spacing,
                  full_speed=full_speed)
    report = warn or (lambda message: print(f"warning: {message}", file=sys.stderr))
    for message in result.warnings:
        report(message)
    text = to_route_json(result)
    if out is not None:
        atomic_write_text(out, text)
    return text
