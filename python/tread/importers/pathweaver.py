"""WPILib PathWeaver path files (CSV: X, Y, Tangent X, Tangent Y, Fixed Theta, Reversed, Name).

Facts the conversion rests on (PathWeaver 2021 and later):

- The CSV stores y measured from the field's top edge, so points on the field have y <= 0; the
  ``.wpilib.json`` trajectory PathWeaver exports adds the field height to every y. Headings and
  tangents are not mirrored (only y is offset).
- Each waypoint is a WPILib spline control vector (x, tangent x, 0), (y, tangent y, 0): the
  tangent is the curve's first derivative dr/du in each segment's own parameter u in [0, 1]
  (the same vector on both sides of a waypoint), and the second derivative is 0. The route
  says so with ``"interior": "wpilib"`` and ``tangent_lengths``, so the path is WPILib's spline.
- The project file ``pathweaver.json`` (one folder above ``Paths/``) declares ``lengthUnit``
  (the CSV's unit), ``exportUnit`` (the .wpilib.json's: "Always Meters" or "Same as Project")
  and ``gameName``, whose field height is the y offset.
- ``Reversed`` (PathWeaver reads the first waypoint's) makes the robot back along the path: the
  tangents then give the robot's heading, and it travels the opposite way.
- ``Fixed Theta`` only locks the tangent's angle in the editor.
"""

from __future__ import annotations

import csv
import io
import math
import pathlib
from typing import Any

from ._common import Fields, ImportFileError, file_name, finish, wrap_angle

HEADER = ["X", "Y", "Tangent X", "Tangent Y", "Fixed Theta", "Reversed", "Name"]


def looks_like(text: str) -> bool:
    first = text.lstrip("\ufeff").split("\n", 1)[0]
    return [c.strip() for c in first.split(",")][:4] == HEADER[:4]


def read_rows(text: str, source: str) -> list[dict[str, Any]]:
    """The CSV rows: x, y, tangent_x, tangent_y (file units), fixed_theta, reversed, name, line."""
    reader = csv.reader(io.StringIO(text.lstrip("\ufeff")))
    try:
        header = [c.strip() for c in next(reader)]
    except StopIteration:
        raise ImportFileError(f"{source}: empty file") from None
    if header[: len(HEADER) - 1] != HEADER[:-1]:
        raise ImportFileError(f"{source}: line 1: header must be {','.join(HEADER)}, got {','.join(header)!r}")
    rows = []
    for cells in reader:
        line = reader.line_num
        if not any(c.strip() for c in cells):
            continue
        if len(cells) < 6:
            raise ImportFileError(f"{source}: line {line}: needs {len(HEADER)} columns ({','.join(HEADER)}), "
                                  f"got {len(cells)}")
        row: dict[str, Any] = {"line": line, "name": cells[6].strip() if len(cells) > 6 else ""}
        for column, key in zip(HEADER[:4], ("x", "y", "tangent_x", "tangent_y")):
            text_value = cells[HEADER.index(column)].strip()
            try:
                value = float(text_value)
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                raise ImportFileError(f"{source}: line {line}: '{column}': must be a finite number, got {text_value!r}")
            row[key] = value
        for column, key in (("Fixed Theta", "fixed_theta"), ("Reversed", "reversed")):
            text_value = cells[HEADER.index(column)].strip().lower()
            if text_value not in ("true", "false"):
                raise ImportFileError(f"{source}: line {line}: '{column}': must be true or false, got {text_value!r}")
            row[key] = text_value == "true"
        rows.append(row)
    if len(rows) < 2:
        raise ImportFileError(f"{source}: needs at least 2 waypoints, got {len(rows)}")
    return rows


# PathWeaver's project units (pathweaver.json "lengthUnit"), meters per unit.
PROJECT_UNITS = {"meter": 1.0, "foot": 0.3048, "inch": 0.0254, "centimeter": 0.01, "yard": 0.9144,
                 "millimeter": 0.001}
_SHORT_UNITS = {"m": "meter", "ft": "foot", "in": "inch", "cm": "centimeter", "yd": "yard", "mm": "millimeter"}
# Field heights (m) of PathWeaver's built-in games ("gameName" -> field-size[1] of the game's field file).
GAME_FIELD_HEIGHTS = {
    "FIRST Power Up": 27 * 0.3048,
    "Destination: Deep Space": 27 * 0.3048,
    "Infinite Recharge": 26.9375 * 0.3048,
    "Barrel Racing Path": 15 * 0.3048,
    "Bounce Path": 15 * 0.3048,
    "Galactic Search A": 15 * 0.3048,
    "Galactic Search B": 15 * 0.3048,
    "Slalom Path": 15 * 0.3048,
    "Rapid React": 27 * 0.3048,
    "Charged Up": 26.2916 * 0.3048,
}
# A curvature jump at an interior waypoint larger than this (1/m) is listed in the warning.
_SHOWN_JUMPS = 3


def find_project(file: pathlib.Path | None) -> pathlib.Path | None:
    """The pathweaver.json of a path file in <project>/Paths/ (or beside it), if there is one."""
    if file is None:
        return None
    folder = file.resolve().parent
    for candidate in (folder.parent / "pathweaver.json", folder / "pathweaver.json"):
        if candidate.is_file():
            return candidate
    return None


def read_project(file: pathlib.Path) -> dict[str, Any]:
    """lengthUnit (meters per unit), exportUnit, gameName and the field height (m, None if unknown)."""
    from ._common import parse_json

    try:
        document = parse_json(file.read_text(encoding="utf-8-sig"), str(file))
    except OSError as error:
        raise ImportFileError(f"{file}: cannot read the PathWeaver project: {error.strerror or error}") from None
    fields = Fields(str(file))
    if not isinstance(document, dict):
        fields.fail("(top level)", "a PathWeaver project must be a JSON object")
    unit_name = document.get("lengthUnit", "Meter")
    if not isinstance(unit_name, str) or unit_name.strip().lower().rstrip("s").replace("feet", "foot") not in PROJECT_UNITS:
        fields.fail("lengthUnit", f"must be one of {sorted(n.title() for n in PROJECT_UNITS)}, got {unit_name!r}")
    unit = unit_name.strip().lower().rstrip("s").replace("feet", "foot")
    game = document.get("gameName")
    return {"file": file, "unit": unit, "to_m": PROJECT_UNITS[unit], "export_unit": document.get("exportUnit"),
            "game": game, "field_height": GAME_FIELD_HEIGHTS.get(game) if isinstance(game, str) else None}


def find_trajectory(file: pathlib.Path) -> pathlib.Path | None:
    """The .wpilib.json PathWeaver exported from this path file, if it sits beside it or in ../output."""
    name = file.stem if file.suffix == ".path" else file.name
    for candidate in (file.with_name(f"{name}.wpilib.json"), file.parent.parent / "output" / f"{name}.wpilib.json"):
        if candidate.is_file():
            return candidate
    return None


def import_pathweaver(text: str, source: str, stem: str, *, file: pathlib.Path | None = None,
                      field_height: float | None = None, length_unit: str | None = None):
    """Convert a PathWeaver CSV (2020 and later); returns an ImportedRoute in meters.

    The geometry is WPILib's: a quintic through the waypoints with PathWeaver's tangents as
    control vectors and zero second derivatives (``interior: "wpilib"``, ``tangent_lengths``).

    length_unit: the project's unit ("m", "ft", "in", "cm"; or PathWeaver's "Meter", "Foot",
    "Inch"). None: the project's pathweaver.json (``<project>/pathweaver.json`` for a file in
    ``<project>/Paths/``), else meters (warned).
    field_height: added to every y (meters) to reach WPILib field coordinates. None: the project
    game's field height, else the offset of the matching .wpilib.json (beside the file or in
    ../output), else 0 (warned).
    """
    rows = read_rows(text, source)
    warnings: list[str] = []
    metadata: dict[str, Any] = {"fixed_theta": [r["fixed_theta"] for r in rows]}
    names = [r["name"] for r in rows]
    if any(names):
        metadata["waypoint_names"] = names
    project = read_project(find_project(file)) if find_project(file) is not None else None
    to_m, unit_note = _length_scale(source, length_unit, project)
    if unit_note:
        warnings.append(unit_note)
    metadata["length_unit"] = {v: k for k, v in _SHORT_UNITS.items()}.get(_unit_of(to_m), f"{to_m:g} m")
    if project is not None:
        metadata["project"] = {"file": str(project["file"]), "lengthUnit": project["unit"],
                               "exportUnit": project["export_unit"], "gameName": project["game"]}
    offset = _y_offset(source, field_height, project, file, rows, to_m, warnings, metadata)

    reversed_flags = {r["reversed"] for r in rows}
    backwards = rows[0]["reversed"]
    if len(reversed_flags) > 1:
        warnings.append(f"Reversed differs between waypoints; PathWeaver uses the first waypoint's ({backwards}) "
                        "for the whole path, and so does tread")
    points = [(r["x"] * to_m, r["y"] * to_m + offset) for r in rows]
    tangents = []
    for r in rows:
        tx, ty = r["tangent_x"] * to_m, r["tangent_y"] * to_m
        if math.hypot(tx, ty) == 0.0:
            raise ImportFileError(f"{source}: line {r['line']}: tangent (0, 0) has no direction")
        tangents.append((tx, ty))
    for k, (a, b) in enumerate(zip(points[:-1], points[1:])):
        if math.dist(a, b) == 0.0:
            raise ImportFileError(f"{source}: lines {rows[k]['line']} and {rows[k + 1]['line']}: consecutive "
                                  "waypoints are the same point")
    # The tangents give the robot's heading, which is what a route's quintic headings are, also
    # on a reversed path (docs/formats.md): tread then travels the other way, as WPILib does.
    poses = [[p[0], p[1], wrap_angle(math.atan2(t[1], t[0]))] for p, t in zip(points, tangents)]
    lengths = [math.hypot(*t) for t in tangents]
    entry: dict[str, Any] = {"name": stem, "builder": "quintic", "waypoints": poses, "interior": "wpilib",
                             "tangent_lengths": lengths}
    if backwards:
        entry["reversed"] = True
    if len(rows) > 2:
        warnings.append(_curvature_jump_warning(poses, lengths))
    document = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} (PathWeaver) by tread.importers.",
        "units": {"length": "m", "angle": "rad"},
        "paths": [entry],
    }
    return finish(document, source, "PathWeaver", warnings, metadata=metadata)


def _unit_of(to_m: float) -> str:
    return next((name for name, scale in PROJECT_UNITS.items() if scale == to_m), "")


def _length_scale(source: str, length_unit: str | None, project) -> tuple[float, str]:
    """(meters per file unit, a note on where the unit came from, or "")."""
    if length_unit is not None:
        name = _SHORT_UNITS.get(length_unit, str(length_unit).strip().lower().rstrip("s").replace("feet", "foot"))
        if name not in PROJECT_UNITS:
            raise ImportFileError(f"{source}: length_unit must be one of {sorted(_SHORT_UNITS)}, got {length_unit!r}")
        if project is not None and project["unit"] != name:
            return PROJECT_UNITS[name], (f"length_unit {length_unit!r} given; the project file "
                                         f"{project['file'].name} declares {project['unit']!r}: used {length_unit!r}")
        return PROJECT_UNITS[name], ""
    if project is not None:
        plural = {"foot": "feet", "inch": "inches"}.get(project["unit"], project["unit"] + "s")
        return project["to_m"], (f"lengths in {plural}, as {project['file'].name} declares (lengthUnit); "
                                 "converted to meters" if project["unit"] != "meter" else "")
    return 1.0, ("no pathweaver.json beside the Paths folder: assumed the project is in meters (PathWeaver's "
                 "default); pass length_unit (--length-unit) if it is in feet or inches")


def _y_offset(source, field_height, project, file, rows, to_m, warnings, metadata) -> float:
    """The y offset (m) from PathWeaver's top-edge y to WPILib field coordinates."""
    if field_height is not None:
        Fields(source).number(field_height, "field_height")
        metadata["y_offset"] = float(field_height)
        return float(field_height)
    if project is not None and project["field_height"] is not None:
        metadata["y_offset"] = project["field_height"]
        warnings.append(f"y shifted by {project['field_height']:+.6g} m, the field height of the project's game "
                        f"{project['game']!r} ({project['file'].name}), to WPILib field coordinates")
        return project["field_height"]
    trajectory_file = find_trajectory(file) if file is not None else None
    export_to_m = 1.0
    if project is not None and str(project.get("export_unit") or "").lower().startswith("same"):
        export_to_m = project["to_m"]
    inferred = _offset_from_trajectory(trajectory_file, rows, to_m, export_to_m) if trajectory_file else None
    game_note = (f"the project's game {project['game']!r} has no known field height; " if project is not None
                 and project.get("game") else "")
    if inferred is not None:
        metadata["y_offset"] = inferred
        metadata["trajectory_file"] = str(trajectory_file)
        warnings.append(f"{game_note}y shifted by {inferred:+.6g} m (the field height) to WPILib field coordinates, "
                        f"as in {trajectory_file.name}")
        return inferred
    warnings.append(f"{game_note}y kept as PathWeaver stores it (measured from the field's top edge, <= 0 on the "
                    "field): no pathweaver.json with a known game and no exported .wpilib.json found; pass "
                    "field_height (m) for WPILib field coordinates")
    return 0.0


def _curvature_jump_warning(poses, lengths) -> str:
    """The warning on what WPILib's zero interior second derivatives bring: at each interior
    waypoint the curvature falls to 0 (the second derivative is 0 there) and its slope jumps."""
    from .. import _core

    spline = _core.QuinticHermiteSpline.through(poses, interior="wpilib", tangent_lengths=lengths)
    jumps = []
    for k in range(1, len(poses) - 1):
        before = _curvature_slope(spline.evaluate(k - 1, 1.0))
        after = _curvature_slope(spline.evaluate(k, 0.0))
        jumps.append((abs(after - before), k, before, after))
    peak = max(abs(_curvature(spline.evaluate(k, u))) for k in range(spline.segment_count)
               for u in (i / 64 for i in range(65)))
    jumps.sort(reverse=True)
    shown = "; ".join(f"waypoint {k}: {before:.3g} to {after:.3g} 1/m^2" for _, k, before, after in jumps[:_SHOWN_JUMPS])
    return ("interior waypoints: the path follows PathWeaver's (WPILib's) spline, which has zero second derivative "
            f"there, so at {'the' if len(jumps) == 1 else f'each of the {len(jumps)}'} interior "
            f"waypoint{'' if len(jumps) == 1 else 's'} the curvature falls to 0 (between waypoints it "
            f"reaches {peak:.3g} 1/m) and its slope dkappa/ds jumps (largest: {shown}): the robot's turn rate must "
            "change abruptly there. Set \"interior\": \"c2\" (with tangent_scales) for a curvature-continuous "
            "path, which differs from the one drawn")


def _curvature(d) -> float:
    """Signed curvature (1/m) from CurveDerivatives (first and second derivative with respect to u)."""
    x1, y1, x2, y2 = d.d1.x, d.d1.y, d.d2.x, d.d2.y
    return (x1 * y2 - y1 * x2) / max(math.hypot(x1, y1) ** 3, 1e-300)


def _curvature_slope(d) -> float:
    """dkappa/ds (1/m^2) where the second derivative is 0: cross(r', r3) / |r'|^4, r3 the third derivative."""
    x1, y1 = d.d1.x, d.d1.y
    return (x1 * d.d3.y - y1 * d.d3.x) / max(math.hypot(x1, y1) ** 4, 1e-300)


def _offset_from_trajectory(file: pathlib.Path, rows, to_m: float, export_to_m: float) -> float | None:
    """y offset (m) that moves the CSV's first and last point onto the exported trajectory's."""
    from .wpilib_json import read_trajectory_states

    try:
        states = read_trajectory_states(file.read_text(), str(file), file.stem)
    except (OSError, ValueError):
        return None
    x, y = states["x"] * export_to_m, states["y"] * export_to_m
    dy = float(y[0] - rows[0]["y"] * to_m)
    close = abs(x[0] - rows[0]["x"] * to_m) < 1e-6 and abs(x[-1] - rows[-1]["x"] * to_m) < 1e-6 \
        and abs(y[-1] - rows[-1]["y"] * to_m - dy) < 1e-6
    return dy if close else None
