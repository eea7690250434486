"""to_route_json and import_command: what ``tread import FILE --out route.json`` runs."""

import json

import pytest

from tread import importers
from tread.route import load_route

PATHWEAVER = ("X,Y,Tangent X,Tangent Y,Fixed Theta,Reversed,Name\n"
              "1.0,-2.0,1.0,0.0,true,true,\n"
              "3.0,-1.0,1.0,0.5,true,true,\n")


def test_import_command_returns_the_route_json_and_writes_it(tmp_path):
    source = tmp_path / "Slalom"
    source.write_text(PATHWEAVER)
    out = tmp_path / "routes" / "slalom.json"
    seen = []
    text = importers.import_command(source, out, warn=seen.append)
    assert out.read_text() == text
    document = json.loads(text)
    assert document["format"] == "tread-route" and document["version"] == 1
    assert document["paths"][0]["name"] == "Slalom" and document["paths"][0]["reversed"] is True
    assert any(w.startswith("y kept as PathWeaver stores it") for w in seen)
    route = load_route(out)  # a normal tread route file now
    assert route.build()["Slalom"].reversed


def test_import_command_without_out_writes_nothing(tmp_path, capsys):
    source = tmp_path / "Slalom"
    source.write_text(PATHWEAVER)
    text = importers.import_command(source)
    assert json.loads(text)["paths"][0]["builder"] == "quintic"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Slalom"]
    err = capsys.readouterr().err
    assert err.startswith("warning: no pathweaver.json beside the Paths folder") and "warning: y kept as PathWeaver" in err


def test_a_failed_import_leaves_the_output_file_as_it_was(tmp_path):
    source = tmp_path / "bad.path"
    source.write_text('{"waypoints": []}')
    out = tmp_path / "route.json"
    out.write_text("previous contents")
    with pytest.raises(importers.ImportFileError, match="waypoints: needs at least 2 entries, got 0$"):
        importers.import_command(source, out)
    assert out.read_text() == "previous contents"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.path", "route.json"]


def test_import_command_passes_the_pathweaver_options(tmp_path):
    source = tmp_path / "Slalom"
    source.write_text(PATHWEAVER)
    text = importers.import_command(source, field_height=4.0, warn=lambda _: None)
    assert [p[1] for p in json.loads(text)["paths"][0]["waypoints"]] == [2.0, 3.0]


def test_detect_format_names_each_kind(tmp_path):
    (tmp_path / "a").write_text(PATHWEAVER)
    (tmp_path / "b.path").write_text('{"waypoints": []}')
    (tmp_path / "c.wpilib.json").write_text('[{"time": 0, "pose": {}}]')
    (tmp_path / "d.traj").write_text('{"trajectory": {}}')
    (tmp_path / "e.txt").write_text("0, 0, 1\nendData\n")
    (tmp_path / "f.auto").write_text('{"version": "2025.0", "command": {"type": "sequential"}, "choreoAuto": false}')
    names = ("a", "b.path", "c.wpilib.json", "d.traj", "e.txt", "f.auto")
    kinds = {name: importers.detect_format(tmp_path / name) for name in names}
    assert kinds == {"a": "pathweaver", "b.path": "pathplanner", "c.wpilib.json": "wpilib-trajectory",
                     "d.traj": "choreo", "e.txt": "jerryio", "f.auto": "pathplanner-auto"}
    assert set(kinds.values()) == set(importers.FORMATS)
