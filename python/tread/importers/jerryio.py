"""path.jerryio exports (plain text) to tread routes: LemLib (inches, speeds 0-127) and
path.jerryio's own format (centimeters, speeds 0-600).

Three layouts are read:

- **LemLib v0.4 / v0.5** (one path; v0.4 is the same layout, also written by LemLib's older
  Path-Gen without the editor JSON): point lines ``x, y, speed`` (the path sampled every few inches,
  the last one a "ghost point" 20 in past the end), ``endData``, three numbers (max deceleration
  rate, max speed, a multiplier LemLib ignores), then one line per cubic segment
  ``x1, y1, x2, y2, x3, y3, x4, y4`` (inches; a linear segment has both controls at its midpoint),
  then ``#PATH.JERRYIO-DATA`` and the editor's JSON.
- **LemLib Tarball v0.5** (several paths): a ``#PATH-POINTS-START name`` block of point lines
  closed by ``endData`` per path, then ``#PATH.JERRYIO-DATA``; the segments are only in the JSON
  (in its unit of length ``gc.uol``, centimeters per unit).
- **path.jerryio v0.1** (``"format": "path.jerryio v0.1.x (cm, rpm)"``): ``#PATH-POINTS-START
  name`` blocks of point lines ``x, y, speed`` or ``x, y, speed, heading`` in centimeters and
  speeds 0-600, with no ``endData``; the segments are in the editor JSON as for the Tarball.

The speed graph (the editor's speed keyframes between ``speedLimit.from`` and ``.to``, on the
file's scale: 0-127 for LemLib, 0-600 for v0.1) becomes velocity zones when the caller says what
the scale's full value is in m/s (``full_speed``); otherwise it is kept in metadata, as fractions.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from ._common import Fields, ImportFileError, Samples, file_name, finish, parse_json, unique_names

MARKER = "#PATH.JERRYIO-DATA"
BLOCK = "#PATH-POINTS-START"
V01_PREFIX = "path.jerryio v0.1"
_INCH_CM = 2.54
_SCALE_LEMLIB = 127.0
_SCALE_V01 = 600.0
_MATCH_TOLERANCE = 1e-3  # in: the text lines are rounded to 3 decimals (error <= 5e-4 in)


def looks_like(text: str) -> bool:
    """True when text is a path.jerryio LemLib export."""
    if MARKER in text or BLOCK in text:
        return True
    return any(line.strip() == "endData" for line in text.splitlines()[:100000])


def import_jerryio(text: str, source: str, stem: str, *, full_speed: float | None = None):
    """Convert a path.jerryio export (LemLib v0.4 / v0.5, LemLib Tarball v0.5, path.jerryio v0.1).

    full_speed: what the file's top speed (127 for LemLib, 600 for path.jerryio v0.1) means, m/s,
    finite and > 0. With it the speed graph becomes velocity zones and speedLimit.to the route's
    max_velocity; without it they stay in metadata (warned). Returns an ImportedRoute.
    """
    if full_speed is not None:
        Fields(source).number(full_speed, "full_speed")
        if full_speed <= 0:
            raise ImportFileError(f"{source}: full_speed must be > 0 m/s, got {full_speed}")
    body, _, pdj_text = text.partition(MARKER)
    pdj = _read_pdj(pdj_text, source, body.count("\n") + 1) if pdj_text.strip() else None
    lines = body.splitlines()
    fmt = str(pdj.get("format", "")) if pdj is not None else ""
    v01 = fmt.startswith(V01_PREFIX) or (pdj is not None and not fmt and any(line.startswith(BLOCK) for line in lines)
                                         and not any(line.strip() == "endData" for line in lines))
    tarball = v01 or any(line.startswith(BLOCK) for line in lines) or fmt.startswith("LemLib Tarball")
    scale = _SCALE_V01 if v01 else _SCALE_LEMLIB
    if tarball:
        exported = _tarball(lines, pdj, source, v01)
        label = f"path.jerryio {fmt or ('v0.1' if v01 else 'LemLib Tarball')}"
    else:
        exported = _single(lines, pdj, source, stem)
        label = f"path.jerryio {fmt or 'LemLib'}" if pdj else "LemLib path (v0.4 / v0.5 layout, no path.jerryio data)"

    warnings: list[str] = []
    names = unique_names([e["name"] for e in exported])
    paths, reference, path_meta = [], {}, {}
    for entry, name in zip(exported, names):
        if name != entry["name"]:
            warnings.append(f"path name {entry['name']!r} repeats; this one is called {name!r}")
        controls = np.array(entry["controls"], dtype=float)
        kept, dropped = _drop_zero_length(controls)
        if dropped:
            warnings.append(f"{name!r}: dropped zero-length segment(s) {dropped} (four identical points: a "
                            "duplicate waypoint)")
        if len(kept) < 4:
            raise ImportFileError(f"{source}: path {entry['name']!r}: every segment has zero length")
        path_entry: dict[str, Any] = {"name": name, "builder": "bezier", "control_points": kept.tolist()}
        paths.append(path_entry)
        points = entry["points"]
        unit = "path.jerryio 0-600" if v01 else "LemLib 0-127"
        if len(points):
            reference[name] = Samples(name, "lemlib-points",
                                      {"x": points[:, 0] * 0.0254, "y": points[:, 1] * 0.0254,
                                       "speed": points[:, 2].copy()},
                                      {"x": "m", "y": "m", "speed": unit})
        path_meta[name] = entry["meta"]
        path_meta[name]["speed_unit"] = unit
        zones = speed_zones(kept, entry["meta"], dropped)
        if zones:
            path_meta[name]["speed_zones"] = zones
        if full_speed is not None:
            _speed_constraints(path_entry, zones, entry["meta"], full_speed, scale)
    scale_text = "0-600 (path.jerryio v0.1, rpm)" if v01 else "0-127 (LemLib motor scale)"
    if full_speed is None:
        warnings.insert(0, f"speeds are on the {scale_text}, not in m/s: the speed graph is kept in metadata "
                           "(speed_zones, as fractions of the top speed) and as reference points; pass full_speed "
                           f"(m/s at {scale:g}; --full-speed) to make it velocity zones and a max_velocity")
    else:
        warnings.insert(0, f"speeds on the {scale_text} read with {scale:g} = {full_speed:g} m/s (full_speed): "
                           "speedLimit.to is each path's max_velocity and the speed graph its velocity zones")
    if pdj is not None and len(pdj.get("paths") or []) > len(exported):
        warnings.append(f"the path.jerryio data holds {len(pdj['paths'])} paths; the file exports "
                        f"{len(exported)}, and only exported paths were imported")
    document = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} ({label}) by tread.importers.",
        "units": {"length": "in"},
        "paths": paths,
    }
    if full_speed is not None:  # the zones and limits are in m/s: state them in in/s, the route's unit
        for path in paths:
            for key, value in list(path.get("constraints", {}).items()):
                if key == "velocity_zones":
                    for zone in value:
                        zone["max_velocity"] /= 0.0254
                else:
                    path["constraints"][key] = value / 0.0254
    metadata: dict[str, Any] = {"paths": path_meta}
    if pdj is not None:
        gc = pdj.get("gc") or {}
        metadata.update({k: gc[k] for k in ("uol", "pointDensity", "coordinateSystem", "robotWidth", "robotHeight")
                         if k in gc})
        metadata["app_version"] = pdj.get("appVersion")
    return finish(document, source, label, warnings, reference, metadata)


def _read_pdj(text: str, source: str, line: int) -> dict[str, Any]:
    try:
        document = parse_json(text, source)
    except ImportFileError as error:
        raise ImportFileError(f"{error} (in the {MARKER} JSON starting on line {line})") from None
    if not isinstance(document, dict):
        raise ImportFileError(f"{source}: {MARKER}: must be a JSON object, got {type(document).__name__}")
    return document


def _numbers(line: str, count: int, source: str, number: int, layout: str) -> list[float]:
    parts = [p.strip() for p in line.split(",")]
    values = []
    if len(parts) == count:
        for part in parts:
            try:
                values.append(float(part))
            except ValueError:
                break
    if len(values) != count or not all(np.isfinite(values)):
        raise ImportFileError(f"{source}: line {number}: expected '{layout}' ({count} numbers), got {line.strip()!r}")
    return values


def _point_lines(lines: list[tuple[int, str]], source: str) -> np.ndarray:
    rows = [_numbers(text, 3, source, number, "x, y, speed") for number, text in lines]
    return np.array(rows, dtype=float).reshape(-1, 3)


def _split_points(points: np.ndarray):
    """The point lines without the ghost point (and the repeated end point); the ghost point."""
    if len(points) < 2:
        return points, None
    ghost = points[-1, :2].tolist()
    points = points[:-1]
    if len(points) >= 2 and np.array_equal(points[-1, :2], points[-2, :2]):
        points = points[:-1]
    return points, ghost


def _single(lines: list[str], pdj, source: str, stem: str) -> list[dict[str, Any]]:
    numbered = [(i + 1, line) for i, line in enumerate(lines)]
    end = next((k for k, (_, line) in enumerate(numbered) if line.strip() == "endData"), None)
    if end is None:
        raise ImportFileError(f"{source}: no 'endData' line: not a LemLib path file")
    point_lines = [(n, t) for n, t in numbered[:end] if t.strip()]
    after = [(n, t) for n, t in numbered[end + 1:] if t.strip()]
    if len(after) < 3:
        raise ImportFileError(f"{source}: line {numbered[end][0]}: 'endData' must be followed by the max "
                              "deceleration rate, the max speed and the multiplier")
    trailer = [_numbers(t, 1, source, n, "a number")[0] for n, t in after[:3]]
    segment_lines = after[3:]
    if not segment_lines:
        raise ImportFileError(f"{source}: no segment lines after line {after[2][0]}: the file holds only "
                              "sampled points, not the path's segments")
    controls: list[list[float]] = []
    for n, t in segment_lines:
        v = _numbers(t, 8, source, n, "x1, y1, x2, y2, x3, y3, x4, y4")
        seg = [v[0:2], v[2:4], v[4:6], v[6:8]]
        if controls and controls[-1] != seg[0]:
            raise ImportFileError(f"{source}: line {n}: segment starts at ({seg[0][0]}, {seg[0][1]}), not at the "
                                  f"previous segment's end ({controls[-1][0]}, {controls[-1][1]})")
        controls += seg if not controls else seg[1:]
    points, ghost = _split_points(_point_lines(point_lines, source))
    name, pc, keyframes = stem, {}, []
    if pdj is not None:
        match = _find_pdj_path(pdj, np.array(controls), source)
        if match is not None:
            name, pc, keyframes = match
    meta = {"max_deceleration_rate": trailer[0], "max_speed": trailer[1], "multiplier": trailer[2],
            "speed_unit": "LemLib 0-127", "ghost_point": ghost}
    if pc:
        meta["min_speed"] = (pc.get("speedLimit") or {}).get("from")
    if keyframes:
        meta["speed_keyframes"] = keyframes
    return [{"name": name, "controls": controls, "points": points, "meta": meta}]


def _tarball(lines: list[str], pdj, source: str, v01: bool = False) -> list[dict[str, Any]]:
    blocks: list[tuple[int, str, list[tuple[int, str]]]] = []
    current = None
    for i, line in enumerate(lines):
        number = i + 1
        if line.startswith(BLOCK):
            if current is not None and v01:  # path.jerryio v0.1: a block ends where the next begins
                blocks.append(current)
                current = None
            if current is not None:
                raise ImportFileError(f"{source}: line {number}: {BLOCK} before the previous block's 'endData'")
            current = (number, line[len(BLOCK):].strip(), [])
        elif line.strip() == "endData":
            if current is None:
                raise ImportFileError(f"{source}: line {number}: 'endData' outside a {BLOCK} block")
            blocks.append(current)
            current = None
        elif line.strip():
            if current is None:
                raise ImportFileError(f"{source}: line {number}: point outside a {BLOCK} block: {line.strip()!r}")
            current[2].append((number, line))
    if current is not None and v01:
        blocks.append(current)
        current = None
    if current is not None:
        raise ImportFileError(f"{source}: line {current[0]}: block {current[1]!r} has no 'endData' (a LemLib "
                              "Tarball closes each block with it; a path.jerryio v0.1 file says so in its "
                              f"{MARKER} JSON \"format\")")
    if not blocks:
        raise ImportFileError(f"{source}: no {BLOCK} blocks")
    if pdj is None:
        raise ImportFileError(f"{source}: a LemLib Tarball without its {MARKER} line: the segments of its paths "
                              "are only stored there")
    fields = Fields(f"{source}: {MARKER}")
    gc = pdj.get("gc") or {}
    to_inch = _to_inch(fields, gc)
    pdj_paths = fields.array(fields.get(pdj, "paths", "(top level)"), "paths")
    exported = []
    cursor = 0
    for number, name, point_lines in blocks:
        while cursor < len(pdj_paths) and not _is_exported(pdj_paths[cursor], name):
            cursor += 1
        if cursor == len(pdj_paths):
            raise ImportFileError(f"{source}: line {number}: block {name!r} has no path of that name (in file "
                                  f"order) in the {MARKER} data")
        index = cursor
        cursor += 1
        controls = _pdj_controls(fields, pdj_paths[index], index, to_inch)
        if v01:  # centimeters, 3 or 4 numbers a point (the heading last), no ghost point
            points = _v01_points(point_lines, source)
            ghost = None
        else:
            points, ghost = _split_points(_point_lines(point_lines, source))
        pc = pdj_paths[index].get("pc") or {}
        limit = pc.get("speedLimit") or {}
        meta = {"max_speed": limit.get("to"), "min_speed": limit.get("from"),
                "max_deceleration_rate": pc.get("maxDecelerationRate"), "speed_unit": "LemLib 0-127",
                "ghost_point": ghost}
        keyframes = _keyframes(pdj_paths[index])
        if keyframes:
            meta["speed_keyframes"] = keyframes
        if len(points) and np.hypot(*(points[0, :2] - controls[0])) > 0.01:
            raise ImportFileError(f"{source}: line {number + 1}: block {name!r} starts at {points[0, :2].tolist()}, "
                                  f"but its path in the {MARKER} data starts at {controls[0].tolist()}")
        exported.append({"name": pdj_paths[index].get("name", name), "controls": controls.tolist(),
                         "points": points, "meta": meta})
    return exported


def _v01_points(lines: list[tuple[int, str]], source: str) -> np.ndarray:
    """path.jerryio v0.1 point lines (x, y, speed[, heading]; cm) as rows x, y (in), speed."""
    rows = []
    for number, text in lines:
        count = len([p for p in text.split(",") if p.strip()])
        layout = "x, y, speed, heading" if count == 4 else "x, y, speed"
        values = _numbers(text, 4 if count == 4 else 3, source, number, layout)
        rows.append([values[0] / _INCH_CM, values[1] / _INCH_CM, values[2]])
    return np.array(rows, dtype=float).reshape(-1, 3)


def speed_zones(controls: np.ndarray, meta: dict, dropped_segments: list[int]) -> list[dict[str, float]]:
    """The speed graph as zones over arc length (inches): between speed keyframes, the keyframe's
    speed as a fraction of the file's top speed (from + yPos (to - from), over the scale's top).

    A keyframe at xPos in segment j starts at s = knot_s[j] + xPos (knot_s[j+1] - knot_s[j]) (its
    place among the segment's evenly spaced points); its speed holds until the next keyframe.
    """
    keyframes = meta.get("speed_keyframes") or []
    low, high = meta.get("min_speed"), meta.get("max_speed")
    if not keyframes or not isinstance(high, (int, float)):
        return []
    from .. import _core

    low = float(low) if isinstance(low, (int, float)) else 0.0
    scale = _SCALE_V01 if str(meta.get("speed_unit", "")).startswith("path.jerryio") else _SCALE_LEMLIB
    built = _core.Path.bezier(controls * 0.0254)
    knot_s = np.asarray(built.knot_s) / 0.0254
    # Segments dropped for zero length shift the indices of those after them.
    kept_index = {}
    for j in range(len(knot_s) - 1 + len(dropped_segments)):
        if j not in dropped_segments:
            kept_index[j] = len(kept_index)
    starts = []
    for frame in keyframes:
        j = kept_index.get(int(frame.get("segment", 0)))
        x_pos, y_pos = frame.get("xPos"), frame.get("yPos")
        if j is None or not isinstance(x_pos, (int, float)) or not isinstance(y_pos, (int, float)):
            continue
        s = knot_s[j] + min(max(float(x_pos), 0.0), 1.0) * (knot_s[j + 1] - knot_s[j])
        starts.append((float(s), (low + min(max(float(y_pos), 0.0), 1.0) * (float(high) - low)) / scale))
    starts.sort()
    zones = []
    for k, (s, fraction) in enumerate(starts):
        end = starts[k + 1][0] if k + 1 < len(starts) else float(knot_s[-1])
        if end > s:
            zones.append({"start": s, "end": end, "fraction": fraction})
    return zones


def _speed_constraints(path: dict, zones: list[dict], meta: dict, full_speed: float, scale: float) -> None:
    """max_velocity and velocity_zones (m/s, converted to in/s later) of one path from its speeds."""
    constraints: dict[str, Any] = {}
    top = meta.get("max_speed")
    if isinstance(top, (int, float)) and top > 0:
        constraints["max_velocity"] = float(top) / scale * full_speed
    if zones:
        constraints["velocity_zones"] = [{"start": z["start"], "end": z["end"],
                                          "max_velocity": max(z["fraction"], 1e-3) * full_speed} for z in zones]
    if constraints:
        path["constraints"] = constraints


def _is_exported(path: Any, name: str) -> bool:
    if not isinstance(path, dict) or not path.get("segments"):
        return False
    return re.sub(r"[^\x00-\x7F]", "", str(path.get("name", ""))).strip() == name


def _to_inch(fields: Fields, gc: dict) -> float:
    uol = gc.get("uol", _INCH_CM)
    uol = fields.number(uol, "gc.uol")
    if uol <= 0:
        fields.fail("gc.uol", f"must be > 0 (centimeters per unit), got {uol}")
    return 1.0 if uol == _INCH_CM else uol / _INCH_CM


def _pdj_controls(fields: Fields, path: dict, index: int, to_inch: float) -> np.ndarray:
    """The flat 3n + 1 control points (inches) of a path.jerryio path."""
    flat: list[np.ndarray] = []
    segments = fields.array(fields.get(path, "segments", ["paths", index]), ["paths", index, "segments"], 1)
    for j, segment in enumerate(segments):
        at = ["paths", index, "segments", j, "controls"]
        raw = fields.array(fields.get(segment, "controls", at[:-1]), at)
        pts = [np.array(fields.point(c, [*at, k])) * to_inch for k, c in enumerate(raw)]
        if len(pts) == 2:  # linear: both controls at the midpoint, as the LemLib export writes them
            mid = (pts[0] + pts[1]) / 2
            pts = [pts[0], mid, mid, pts[1]]
        elif len(pts) != 4:
            fields.fail(at, f"must hold 2 (linear) or 4 (cubic) points, got {len(pts)}")
        if flat and not np.array_equal(flat[-1], pts[0]):
            fields.fail([*at, 0], f"segment starts at {pts[0].tolist()}, not at the previous segment's end "
                                  f"{flat[-1].tolist()}")
        flat += pts if not flat else pts[1:]
    return np.array(flat)


def _keyframes(path: dict) -> list[dict[str, Any]]:
    frames = []
    for j, segment in enumerate(path.get("segments") or []):
        for frame in (segment.get("speedProfiles") or []) if isinstance(segment, dict) else []:
            if isinstance(frame, dict):
                frames.append({"segment": j, "xPos": frame.get("xPos"), "yPos": frame.get("yPos")})
    return frames


def _find_pdj_path(pdj: dict, controls: np.ndarray, source: str):
    """The (name, path config, keyframes) of the editor path the segment lines were exported from."""
    fields = Fields(f"{source}: {MARKER}")
    to_inch = _to_inch(fields, pdj.get("gc") or {})
    for index, path in enumerate(pdj.get("paths") or []):
        if not isinstance(path, dict) or not path.get("segments"):
            continue
        try:
            candidate = _pdj_controls(fields, path, index, to_inch)
        except ImportFileError:
            continue
        if candidate.shape == controls.shape and np.max(np.abs(candidate - controls)) <= _MATCH_TOLERANCE:
            return str(path.get("name") or "path"), path.get("pc") or {}, _keyframes(path)
    return None


def _drop_zero_length(controls: np.ndarray):
    kept = [controls[0]]
    dropped = []
    for j, i in enumerate(range(0, len(controls) - 1, 3)):
        if np.ptp(controls[i: i + 4], axis=0).max() > 0.0:
            kept.extend(controls[i + 1: i + 4])
        else:
            dropped.append(j)
    return np.array(kept), dropped


# ----------------------------------------------------------------------------------------------
# LemLib v1.0 (path.jerryio "LemLib v1.0"): a binary file. Layout (little-endian): u8 metadata
# size m, then m bytes whose first 4 are u32 the body size (from the file's start); u16 path count;
# per path a NUL-terminated name, i8 metadata size + that many bytes, u16 point count, and per
# point i8 flags, i16 x and y (half millimetres), i16 speed (mm/s), then u16 heading (1e-4 rad) if
# flag 0x01, i16 lookahead (half mm) if 0x02, an i16 per further flag bit. After the body:
# "#PATH.JERRYIO-DATA" NUL and the editor JSON, which holds the segments.
# ----------------------------------------------------------------------------------------------

V1_SIGNATURE = MARKER.encode() + b"\x00"


def is_lemlib_v1(data: bytes) -> bool:
    """True for a binary LemLib v1.0 path file (the editor signature after a binary body)."""
    if len(data) < 8 or V1_SIGNATURE not in data:
        return False
    body = int.from_bytes(data[1:5], "little") if data[0] >= 4 else -1
    return 0 < body <= len(data) - len(V1_SIGNATURE) and data[body: body + len(V1_SIGNATURE)] == V1_SIGNATURE


def _v1_points(data: bytes, source: str) -> list[tuple[str, np.ndarray]]:
    """(name, rows x, y (in), speed (m/s)) per path of the binary body."""
    offset = 1 + data[0]

    def take(size: int, signed: bool = True) -> int:
        nonlocal offset
        if offset + size > len(data):
            raise ImportFileError(f"{source}: LemLib v1.0 body ends early at byte {offset}")
        value = int.from_bytes(data[offset: offset + size], "little", signed=signed)
        offset += size
        return value

    paths = []
    for _ in range(take(2, signed=False)):
        end = data.index(b"\x00", offset)
        name = data[offset:end].decode("utf-8", "replace")
        offset = end + 1
        metadata_size = take(1, signed=False)
        offset += metadata_size
        rows = []
        for _ in range(take(2, signed=False)):
            flags = take(1, signed=False)
            x, y, speed = take(2) / 2.0, take(2) / 2.0, take(2) / 1000.0
            extra = bin(flags & 0xFF).count("1")
            offset += 2 * extra
            rows.append((x / 25.4, y / 25.4, speed))
        paths.append((name, np.array(rows, dtype=float).reshape(-1, 3)))
    return paths


def import_lemlib_v1(data: bytes, source: str, stem: str, *, full_speed: float | None = None):
    """Convert a binary LemLib v1.0 file: the segments from its editor JSON (as a Tarball's), the
    binary points (mm, m/s) as reference points. Its speeds are in m/s already: each path's top
    speed (speedLimit.to) becomes its max_velocity and the speed graph its velocity zones."""
    body = int.from_bytes(data[1:5], "little")
    json_text = data[body + len(V1_SIGNATURE):].decode("utf-8", "replace")
    pdj = _read_pdj(json_text, source, 1)
    fields = Fields(f"{source}: {MARKER}")
    to_inch = _to_inch(fields, pdj.get("gc") or {})
    binary = dict(_v1_points(data, source))
    paths, reference, path_meta, warnings = [], {}, {}, []
    pdj_paths = [p for p in fields.array(fields.get(pdj, "paths", "(top level)"), "paths")
                 if isinstance(p, dict) and p.get("segments")]
    if not pdj_paths:
        raise ImportFileError(f"{source}: LemLib v1.0 file: the {MARKER} JSON holds no path with segments")
    names = unique_names([str(p.get("name") or "path") for p in pdj_paths])
    for index, (path, name) in enumerate(zip(pdj_paths, names)):
        controls = _pdj_controls(fields, path, index, to_inch)
        kept, dropped = _drop_zero_length(controls)
        entry: dict[str, Any] = {"name": name, "builder": "bezier", "control_points": kept.tolist()}
        pc = path.get("pc") or {}
        limit = pc.get("speedLimit") or {}
        meta = {"max_speed": limit.get("to"), "min_speed": limit.get("from"), "speed_unit": "m/s",
                "speed_keyframes": _keyframes(path)}
        zones = speed_zones(kept, {**meta, "speed_unit": "LemLib 0-127"}, dropped)
        # speed_zones gives fractions of 127; these speeds are in m/s: scale back.
        constraints: dict[str, Any] = {}
        if isinstance(meta["max_speed"], (int, float)) and meta["max_speed"] > 0:
            constraints["max_velocity"] = float(meta["max_speed"]) / 0.0254
        if zones:
            constraints["velocity_zones"] = [{"start": z["start"], "end": z["end"],
                                              "max_velocity": max(z["fraction"] * _SCALE_LEMLIB, 1e-3) / 0.0254}
                                             for z in zones]
        if constraints:
            entry["constraints"] = constraints
        paths.append(entry)
        path_meta[name] = meta
        points = binary.get(str(path.get("name")))
        if points is not None and len(points):
            reference[name] = Samples(name, "lemlib-points", {"x": points[:, 0] * 0.0254, "y": points[:, 1] * 0.0254,
                                                              "speed": points[:, 2].copy()},
                                      {"x": "m", "y": "m", "speed": "m/s"})
    if full_speed is not None:
        warnings.append("full_speed not used: LemLib v1.0 speeds are in m/s already")
    warnings.append("LemLib v1.0: speeds in m/s; speedLimit.to is each path's max_velocity and the speed graph "
                    "its velocity zones")
    document = {"format": "tread-route", "version": 1,
                "description": f"Imported from {file_name(source)} (LemLib v1.0) by tread.importers.",
                "units": {"length": "in"}, "paths": paths}
    metadata: dict[str, Any] = {"paths": path_meta, "app_version": pdj.get("appVersion")}
    return finish(document, source, f"path.jerryio {pdj.get('format', 'LemLib v1.0')}", warnings, reference, metadata)
