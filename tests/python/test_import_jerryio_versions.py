"""path.jerryio's own v0.1 format, LemLib v0.4 files, files without the editor JSON, and the speed
graph as velocity zones. The v0.1 and v0.4 files are made here from the real v0.5 files in
tests/data/real/jerryio (the same paths written in the older layouts, as path.jerryio writes them)."""

import copy
import json

import numpy as np
import pytest

import tread
from tread import importers

MARKER = "#PATH.JERRYIO-DATA"
CM_PER_IN = 2.54


def real(name):
    from conftest import REAL

    return REAL / "jerryio" / name


def editor_json(text):
    return json.loads(text.split(MARKER, 1)[1])


def as_v01(tarball_text):
    """A LemLib Tarball v0.5 export rewritten as path.jerryio v0.1: the editor JSON in centimetres
    (uol 1), speeds on 0-600, and per path a #PATH-POINTS-START block of x, y, speed[, heading] lines
    in centimetres, with no endData and no ghost point."""
    pdj = editor_json(tarball_text)
    pdj["format"] = "path.jerryio v0.1.x (cm, rpm)"
    pdj["gc"]["uol"] = 1
    lines = []
    for path in pdj["paths"]:
        limit = path["pc"]["speedLimit"]
        limit["maxLimit"] = {"value": 600, "label": "600"}
        limit["from"], limit["to"] = limit["from"] * 600 / 127, limit["to"] * 600 / 127
        for segment in path["segments"]:
            for control in segment["controls"]:
                control["x"] *= CM_PER_IN
                control["y"] *= CM_PER_IN
        if not path["segments"]:
            continue
        lines.append(f"#PATH-POINTS-START {path['name']}")
        first = path["segments"][0]["controls"][0]
        points = [(c["x"], c["y"]) for s in path["segments"] for c in (s["controls"][0], s["controls"][-1])]
        for k, (x, y) in enumerate(points):
            heading = f",{first.get('heading', 0)}" if k == 0 else ""
            lines.append(f"{x:.3f},{y:.3f},{limit['to']:.3f}{heading}")
    return "\n".join(lines) + f"\n{MARKER} " + json.dumps(pdj)


def controls(result):
    return [np.array(p["control_points"]) for p in result.raw["paths"]]


def test_a_path_jerryio_v01_file_imports_with_the_tarballs_geometry(tmp_path):
    tarball = real("75409A-Automs.tarball.txt").read_text()
    file = tmp_path / "Automs-v01.txt"
    file.write_text(as_v01(tarball))
    v01 = importers.load(file)
    reference = importers.load(real("75409A-Automs.tarball.txt"))
    assert v01.format == "path.jerryio path.jerryio v0.1.x (cm, rpm)"
    assert [p["name"] for p in v01.raw["paths"]] == [p["name"] for p in reference.raw["paths"]]
    for ours, theirs in zip(controls(v01), controls(reference)):
        assert np.max(np.abs(ours - theirs)) < 1e-9  # inches, from centimetres
    assert v01.reference[v01.raw["paths"][0]["name"]].units["speed"] == "path.jerryio 0-600"
    assert any("0-600 (path.jerryio v0.1, rpm)" in w for w in v01.warnings)
    v01.build()


def test_blocks_without_enddata_or_the_editor_json_say_what_is_missing(tmp_path):
    file = tmp_path / "broken.txt"
    file.write_text("#PATH-POINTS-START a\n0,0,100\n10,0,100\n")
    with pytest.raises(importers.ImportFileError, match=r"line 1: block 'a' has no 'endData' \(a LemLib Tarball "
                                                        r"closes each block with it; a path.jerryio v0.1 file says so"):
        importers.load(file)


@pytest.mark.parametrize("name", ["61002G-nyoooom.txt", "3388S-skills2.txt", "chanadu-RN4C.txt"])
def test_a_lemlib_v04_file_imports_like_its_v05_twin(tmp_path, name):
    text = real(name).read_text()
    pdj = editor_json(text)
    pdj["format"] = "LemLib v0.4.x (inch, byte-voltage)"
    file = tmp_path / name
    file.write_text(text.split(MARKER, 1)[0] + f"{MARKER} " + json.dumps(pdj))
    v04, v05 = importers.load(file), importers.load(real(name))
    assert v04.format == "path.jerryio LemLib v0.4.x (inch, byte-voltage)"
    assert v04.raw["paths"] == v05.raw["paths"]


@pytest.mark.parametrize("name", ["61002G-nyoooom.txt", "75409A-MoveLittle.txt"])
def test_a_lemlib_file_without_the_editor_json_imports_from_its_segment_lines(tmp_path, name):
    text = real(name).read_text()
    file = tmp_path / "Path-Gen.txt"
    file.write_text(text.split(MARKER, 1)[0])
    bare, full = importers.load(file), importers.load(real(name))
    assert bare.format == "LemLib path (v0.4 / v0.5 layout, no path.jerryio data)"
    assert np.array_equal(controls(bare)[0], controls(full)[0])
    bare.build()


def test_the_supported_formats_list_the_older_versions():
    assert "LemLib v0.4" in importers.FORMATS["jerryio"] and "path.jerryio v0.1" in importers.FORMATS["jerryio"]


def test_the_speed_graph_becomes_velocity_zones_with_full_speed():
    file = real("75409A-Automs.tarball.txt")
    pdj = editor_json(file.read_text())
    result = importers.load(file, full_speed=1.8)
    with_frames = [p for p in pdj["paths"] if any(s.get("speedProfiles") for s in p["segments"])]
    assert with_frames
    built = result.build()
    for source in with_frames:
        entry = next(p for p in result.raw["paths"] if p["name"] == source["name"])
        zones = entry["constraints"]["velocity_zones"]
        limit = source["pc"]["speedLimit"]
        frames = [(j, f) for j, s in enumerate(source["segments"]) for f in s.get("speedProfiles") or []]
        assert len(zones) == len(frames)
        for zone, (_, frame) in zip(zones, frames):
            speed = limit["from"] + frame["yPos"] * (limit["to"] - limit["from"])
            assert zone["max_velocity"] * 0.0254 == pytest.approx(max(speed / 127 * 1.8, 1.8e-3))  # in/s in the route
        assert entry["constraints"]["max_velocity"] * 0.0254 == pytest.approx(limit["to"] / 127 * 1.8)
        starts = [z["start"] for z in zones]
        assert starts == sorted(starts) and zones[-1]["end"] == pytest.approx(built[entry["name"]].length / 0.0254)
    # The route plans with them.
    for spec in result.paths:
        if "max_velocity" in spec.constraints:
            values = dict(spec.constraints, max_acceleration=2.0)
            values["velocity_zones"] = [tread.VelocityZone(z["start"], z["end"], z["max_velocity"])
                                        for z in values.pop("velocity_zones", [])]
            tread.Trajectory.generate(spec.build(), tread.Constraints(**values))
    assert any("read with 127 = 1.8 m/s (full_speed)" in w for w in result.warnings)


def test_without_full_speed_the_speed_graph_is_kept_as_fractions():
    result = importers.load(real("75409A-Automs.tarball.txt"))
    assert not any("velocity_zones" in p.get("constraints", {}) for p in result.raw["paths"])
    kept = [m["speed_zones"] for m in result.metadata["paths"].values() if "speed_zones" in m]
    assert kept and all(0 <= z["fraction"] <= 1 for zones in kept for z in zones)
    assert any("pass full_speed" in w for w in result.warnings)


def test_full_speed_is_checked(tmp_path):
    with pytest.raises(importers.ImportFileError, match="full_speed must be > 0 m/s, got -1"):
        importers.load(real("75409A-MoveLittle.txt"), full_speed=-1)


def test_the_command_line_passes_full_speed(tmp_path, capsys):
    from tread.cli import main

    out = tmp_path / "automs.json"
    assert main(["import", str(real("75409A-Automs.tarball.txt")), "--out", str(out), "--full-speed", "1.8"]) == 0
    document = json.loads(out.read_text())
    assert any("velocity_zones" in p.get("constraints", {}) for p in document["paths"])
    assert "read with 127 = 1.8 m/s" in capsys.readouterr().err


def lemlib_v1_bytes(tarball_text):
    """The real Tarball's paths written as a binary LemLib v1.0 file (path.jerryio's layout):
    points in half millimetres and mm/s, speeds in m/s in the editor JSON."""
    import struct

    pdj = editor_json(tarball_text)
    pdj["format"] = "LemLib v1.0"
    body = bytearray()
    exported = [p for p in pdj["paths"] if p["segments"]]
    body += struct.pack("<H", len(exported))
    for path in exported:
        limit = path["pc"]["speedLimit"]
        limit["from"], limit["to"] = 0.3, 1.5
        body += path["name"].encode() + b"\x00" + b"\x00"
        ends = [(c["x"] * 25.4, c["y"] * 25.4) for s in path["segments"] for c in (s["controls"][0], s["controls"][-1])]
        body += struct.pack("<H", len(ends))
        for k, (x, y) in enumerate(ends):
            flags = 0x01 if k == 0 else 0
            body += struct.pack("<Bhhh", flags, round(x * 2), round(y * 2), 1500)
            if flags:
                body += struct.pack("<H", 15708)
    size = 5 + len(body)  # the u8 metadata size and the u32 body size, then the body
    return struct.pack("<BI", 4, size) + bytes(body) + MARKER.encode() + b"\x00" + json.dumps(pdj).encode()


def test_a_binary_lemlib_v1_file_imports_with_the_tarballs_geometry_and_its_speeds(tmp_path):
    file = tmp_path / "Automs.v1.txt"
    file.write_bytes(lemlib_v1_bytes(real("75409A-Automs.tarball.txt").read_text()))
    result = importers.load(file)
    reference = importers.load(real("75409A-Automs.tarball.txt"))
    assert result.format == "path.jerryio LemLib v1.0"
    for ours, theirs in zip(controls(result), controls(reference)):
        assert np.max(np.abs(ours - theirs)) < 1e-9
    first = result.raw["paths"][0]
    assert first["constraints"]["max_velocity"] * 0.0254 == pytest.approx(1.5)
    assert result.reference[first["name"]]["speed"][0] == pytest.approx(1.5)
    assert result.reference[first["name"]]["x"][0] == pytest.approx(reference.raw["paths"][0]["control_points"][0][0]
                                                                    * 0.0254, abs=1e-3)
    assert importers.detect_format(file) == "jerryio"
    result.build()
