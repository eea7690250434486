"""WPILib PathWeaver path files (CSV: X, Y, Tangent X, Tangent Y, Fixed Theta, Reversed, Name).

Facts the conversion rests on (PathWeaver 2021 and later):

- The CSV stores y measured from the field's top edge, so points on the field have y <= 0; the
  ``.wpilib.json`` trajectory PathWeaver exports adds the field height to every y. Headings and
  tangents are not mirrored (only y is offset).
- Each waypoint is a WPILib spline control vector (x, tangent x, 0), (y, tangent y, 0): the
  tangent is the curve's first derivative dr/du in each segment's own parameter u in [0, 1]
  (the same vector on both sides of a waypoint), and the second derivative is 0.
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
_LENGTH_UNITS = {"m": 1.0, "ft": 0.3048, "in": 0.0254}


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


def find_trajectory(file: pathlib.Path) -> pathlib.Path | None:
    """The .wpilib.json PathWeaver exported from this path file, if it sits beside it or in ../output."""
    name = file.stem if file.suffix == ".path" else file.name
    for candidate in (file.with_name(f"{name}.wpilib.json"), file.parent.parent / "output" / f"{name}.wpilib.json"):
        if candidate.is_file():
            return candidate
    return None


def import_pathweaver(text: str, source: str, stem: str, *, file: pathlib.Path | None = None,
                      field_height: float | None = None, length_unit: str = "m"):
    """Convert a PathWeaver CSV; returns an ImportedRoute.

    field_height: added to every y (file units) to reach WPILib field coordinates. None: taken
    from the matching .wpilib.json (beside the file or in ../output) when there is one, else 0.
    length_unit: the PathWeaver project's unit ("m", "ft" or "in").
    """
    if length_unit not in _LENGTH_UNITS:
        raise ImportFileError(f"{source}: length_unit must be one of {sorted(_LENGTH_UNITS)}, got {length_unit!r}")
    rows = read_rows(text, source)
    warnings: list[str] = []
    metadata: dict[str, Any] = {"fixed_theta": [r["fixed_theta"] for r in rows]}
    names = [r["name"] for r in rows]
    if any(names):
        metadata["waypoint_names"] = names

    if field_height is not None:
        Fields(source).number(field_height, "field_height")
        offset = float(field_height)
        metadata["y_offset"] = offset
    else:
        offset = 0.0
        trajectory_file = find_trajectory(file) if file is not None else None
        inferred = _offset_from_trajectory(trajectory_file, rows, length_unit) if trajectory_file else None
        if inferred is not None:
            offset = inferred
            metadata["y_offset"] = offset
            metadata["trajectory_file"] = str(trajectory_file)
            warnings.append(f"y shifted by {offset:+.6g} {length_unit} (the field height) to WPILib field coordinates, "
                            f"as in {trajectory_file.name}")
        else:
            warnings.append("y kept as PathWeaver stores it (measured from the field's top edge, <= 0 on the field); "
                            "pass field_height (the field's height) for WPILib field coordinates")

    reversed_flags = {r["reversed"] for r in rows}
    backwards = rows[0]["reversed"]
    if len(reversed_flags) > 1:
        warnings.append(f"Reversed differs between waypoints; PathWeaver uses the first waypoint's ({backwards}) "
                        "for the whole path, and so does tread")

    scale = _LENGTH_UNITS[length_unit] if length_unit == "ft" else 1.0
    unit = "in" if length_unit == "in" else "m"
    points = [(r["x"] * scale, (r["y"] + offset) * scale) for r in rows]
    tangents = []
    for r in rows:
        tx, ty = r["tangent_x"] * scale, r["tangent_y"] * scale
        if math.hypot(tx, ty) == 0.0:
            raise ImportFileError(f"{source}: line {r['line']}: tangent (0, 0) has no direction")
        tangents.append((tx, ty))
    chords = [math.dist(a, b) for a, b in zip(points[:-1], points[1:])]
    for k, chord in enumerate(chords):
        if chord == 0.0:
            raise ImportFileError(f"{source}: lines {rows[k]['line']} and {rows[k + 1]['line']}: consecutive "
                                  "waypoints are the same point")
    # The tangents give the robot's heading, which is what a route's quintic headings are, also
    # on a reversed path (docs/formats.md): tread then travels the other way, as WPILib does.
    poses = [[p[0], p[1], wrap_angle(math.atan2(t[1], t[0]))] for p, t in zip(points, tangents)]
    scales = tangent_scales(tangents, chords)
    entry: dict[str, Any] = {"name": stem, "builder": "quintic", "waypoints": poses, "tangent_scales": scales}
    if backwards:
        entry["reversed"] = True
    if len(rows) > 2:
        warnings.append("interior waypoints: PathWeaver's spline has zero second derivative there and one tangent "
                        "length for both segments; tread's quintic keeps curvature continuous, so the curves differ "
                        "slightly between waypoints")
    document = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} (PathWeaver) by tread.importers.",
        "units": {"length": unit, "angle": "rad"},
        "paths": [entry],
    }
    return finish(document, source, "PathWeaver", warnings, metadata=metadata)


def tangent_scales(tangents, chords) -> list[float]:
    """tread tangent scales that give PathWeaver's tangent lengths.

    tread's derivative at waypoint k is scale_k along the heading in the chord-length parameter
    t, i.e. scale_k x h in the own parameter u of a segment of chord h (eq. 3-4 of
    docs/derivations/quintic_hermite.md). PathWeaver's dr/du is its tangent T_k on both sides.
    At the two ends there is one segment, so scale = |T| / h is exact. An interior waypoint
    joins chords h_{k-1} and h_k, where PathWeaver's |dr/dt| is |T|/h_{k-1} on one side and
    |T|/h_k on the other; tread needs one value and takes their mean,
    scale_k = |T_k| (1/h_{k-1} + 1/h_k) / 2.
    """
    scales = []
    last = len(tangents) - 1
    for k, (tx, ty) in enumerate(tangents):
        length = math.hypot(tx, ty)
        if k == 0:
            scales.append(length / chords[0])
        elif k == last:
            scales.append(length / chords[-1])
        else:
            scales.append(0.5 * length * (1.0 / chords[k - 1] + 1.0 / chords[k]))
    return scales


def _offset_from_trajectory(file: pathlib.Path, rows, length_unit: str) -> float | None:
    """y offset (file units) that moves the CSV's first and last point onto the trajectory's."""
    from .wpilib_json import read_trajectory_states

    try:
        states = read_trajectory_states(file.read_text(), str(file), file.stem)
    except (OSError, ValueError):
        return None
    to_file = 1.0 / _LENGTH_UNITS[length_unit]
    x, y = states["x"] * to_file, states["y"] * to_file
    dy = float(y[0] - rows[0]["y"])
    close = abs(x[0] - rows[0]["x"]) < 1e-6 and abs(x[-1] - rows[-1]["x"]) < 1e-6 \
        and abs(y[-1] - rows[-1]["y"] - dy) < 1e-6
    return dy if close else None
