"""path.jerryio exports for LemLib (plain text; inches, speeds 0-127) to tread routes.

Two layouts are read:

- **LemLib v0.5** (one path): point lines ``x, y, speed`` (the path sampled every few inches,
  the last one a "ghost point" 20 in past the end), ``endData``, three numbers (max deceleration
  rate, max speed, a multiplier LemLib ignores), then one line per cubic segment
  ``x1, y1, x2, y2, x3, y3, x4, y4`` (inches; a linear segment has both controls at its midpoint),
  then ``#PATH.JERRYIO-DATA`` and the editor's JSON.
- **LemLib Tarball v0.5** (several paths): a ``#PATH-POINTS-START name`` block of point lines
  closed by ``endData`` per path, then ``#PATH.JERRYIO-DATA``; the segments are only in the JSON
  (in its unit of length ``gc.uol``, centimeters per unit).
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from ._common import Fields, ImportFileError, Samples, file_name, finish, parse_json, unique_names

MARKER = "#PATH.JERRYIO-DATA"
BLOCK = "#PATH-POINTS-START"
_INCH_CM = 2.54
_MATCH_TOLERANCE = 1e-3  # in: the text lines are rounded to 3 decimals (error <= 5e-4 in)


def looks_like(text: str) -> bool:
    """True when text is a path.jerryio LemLib export."""
    if MARKER in text or BLOCK in text:
        return True
    return any(line.strip() == "endData" for line in text.splitlines()[:100000])


def import_jerryio(text: str, source: str, stem: str):
    """Convert a LemLib (v0.5 or Tarball v0.5) export; returns an ImportedRoute."""
    body, _, pdj_text = text.partition(MARKER)
    pdj = _read_pdj(pdj_text, source, body.count("\n") + 1) if pdj_text.strip() else None
    lines = body.splitlines()
    tarball = any(line.startswith(BLOCK) for line in lines) or (
        pdj is not None and str(pdj.get("format", "")).startswith("LemLib Tarball"))
    if tarball:
        exported = _tarball(lines, pdj, source)
        label = f"path.jerryio {pdj.get('format', 'LemLib Tarball')}" if pdj else "path.jerryio LemLib Tarball"
    else:
        exported = _single(lines, pdj, source, stem)
        label = f"path.jerryio {pdj.get('format', 'LemLib')}" if pdj else "LemLib path (no path.jerryio data)"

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
        paths.append({"name": name, "builder": "bezier", "control_points": kept.tolist()})
        points = entry["points"]
        if len(points):
            reference[name] = Samples(name, "lemlib-points",
                                      {"x": points[:, 0] * 0.0254, "y": points[:, 1] * 0.0254,
                                       "speed": points[:, 2].copy()},
                                      {"x": "m", "y": "m", "speed": "LemLib 0-127"})
        path_meta[name] = entry["meta"]
        if entry["meta"].get("speed_keyframes"):
            warnings.append(f"{name!r}: {len(entry['meta']['speed_keyframes'])} speed keyframe(s) (0-127 motor "
                            "scale) kept in metadata, not as velocity limits")
    warnings.insert(0, "LemLib speeds are on the 0-127 motor scale, not in m/s: kept as metadata and as "
                       "reference points; the route sets no velocity limits (add them in m/s or in/s)")
    if pdj is not None and len(pdj.get("paths") or []) > len(exported):
        warnings.append(f"the path.jerryio data holds {len(pdj['paths'])} paths; the file exports "
                        f"{len(exported)}, and only exported paths were imported")
    document = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} ({label}) by tread.importers.",
        "units": {"length": "in"},
        "paths": paths,
    }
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


def _tarball(lines: list[str], pdj, source: str) -> list[dict[str, Any]]:
    blocks: list[tuple[int, str, list[tuple[int, str]]]] = []
    current = None
    for i, line in enumerate(lines):
        number = i + 1
        if line.startswith(BLOCK):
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
    if current is not None:
        raise ImportFileError(f"{source}: line {current[0]}: block {current[1]!r} has no 'endData'")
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
