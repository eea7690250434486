"""tread edit's server (tread.editor): its JSON API through Starlette's TestClient, and the command.

The browser drives the same API in test_editor_browser.py; here each call is checked against
tread's own route loader and planner, and every bad request against its 400 and the field named.
"""

import base64
import copy
import json
import math
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import urllib.request

import numpy as np
import pytest

from strict_peers import strict

# starlette and uvicorn are tread's dependencies, httpx2 (for the TestClient) a test one: missing,
# a skip for a developer, a failure in CI and under make test.
if not strict():
    pytest.importorskip("starlette.testclient")
from starlette.testclient import TestClient  # noqa: E402

import tread  # noqa: E402
from tread import route as routes  # noqa: E402
from tread.cli import main  # noqa: E402
from tread.editor import create_app  # noqa: E402
from tread.editor.api import BINDING_FRACTION, PLAN_SAMPLES  # noqa: E402

from conftest import REAL  # noqa: E402

BUILTIN = routes.builtin_routes()
PATHPLANNER = REAL / "pathplanner" / "huskie3061-2024-Amp-Collect-2nd.path"


@pytest.fixture()
def folder(tmp_path):
    (tmp_path / "routes").mkdir()
    shutil.copy(BUILTIN["vex_skills"], tmp_path / "routes" / "auton.json")
    return tmp_path / "routes"


@pytest.fixture()
def client(folder):
    with TestClient(create_app(folder / "auton.json")) as c:
        yield c


def _document(client):
    return client.get("/api/route").json()["document"]


def test_route_gives_the_file_and_a_version_that_changes_with_it(client, folder):
    info = client.get("/api/route").json()
    assert info["file"] == "auton.json" and info["new"] is False
    assert info["document"] == json.loads((folder / "auton.json").read_text())
    (folder / "auton.json").write_text((folder / "auton.json").read_text() + "\n")
    assert client.get("/api/route").json()["version"] != info["version"]


def test_plan_matches_the_core_in_the_files_units(client, folder):
    result = client.post("/api/plan", json={"document": _document(client)}).json()
    assert result["feasible"] and result["units"] == {"length": "in", "angle": "deg"}
    route = routes.load_route(folder / "auton.json")
    for entry, spec in zip(result["paths"], route.paths):
        trajectory = spec.plan(None, route.robot_track_width())
        assert entry["name"] == spec.name and entry["error"] is None
        assert entry["duration"] == pytest.approx(trajectory.duration, rel=1e-12)
        assert entry["length"] == pytest.approx(trajectory.length / 0.0254, rel=1e-9)
        samples = entry["samples"]
        assert len(samples["t"]) == PLAN_SAMPLES and len(samples["binding"]) == PLAN_SAMPLES
        assert samples["s"][-1] == pytest.approx(entry["length"], rel=1e-6)
        # the route limits velocity to 60 in/s: the samples come back in inches per second
        assert max(abs(v) for v in samples["velocity"]) <= 60 + 1e-6
        assert max(abs(v) for v in samples["velocity"]) > 0.9 * 60 * BINDING_FRACTION * 0.5
        assert set(samples["binding"]) <= {"", "max_velocity", "max_acceleration", "max_deceleration",
                                           "max_centripetal_acceleration", "max_wheel_speed"}


def test_binding_names_the_acceleration_limit_where_a_straight_line_speeds_up(client):
    document = _document(client)
    document["paths"] = [{"name": "line", "builder": "quintic", "waypoints": [[-60, 0, 0], [60, 0, 0]]}]
    entry = client.post("/api/plan", json={"document": document}).json()["paths"][0]
    binding, t = entry["samples"]["binding"], entry["samples"]["t"]
    assert binding[1] == "max_acceleration"  # from rest at 100 in/s^2: the acceleration limit binds
    assert binding[-2] == "max_deceleration"
    assert "max_velocity" in binding  # 120 in at 60 in/s cruises
    assert entry["samples"]["curvature"] == [0.0] * len(t)


def test_an_infeasible_path_carries_the_cores_message_and_the_waypoint(client):
    document = _document(client)
    document["paths"] = [{"name": "bad", "builder": "quintic", "waypoints": [[0, 0, 0], [0, 0, 90], [24, 0, 0]]}]
    result = client.post("/api/plan", json={"document": document}).json()
    entry = result["paths"][0]
    assert result["feasible"] is False
    assert "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint 1)" in entry["error"]
    assert entry["waypoint"] == 1 and "samples" not in entry


@pytest.mark.parametrize("body, field, words", [
    (b"{nope", "(body)", "not JSON"),
    (b"[1, 2]", "(body)", "JSON object"),
    (b'{"document": NaN}', "(body)", "NaN is not a JSON number"),
    (b"{}", "document", "missing"),
    (b'{"document": 3}', "document", "tread-route JSON object"),
])
def test_a_malformed_request_gets_400_naming_the_field(client, body, field, words):
    response = client.post("/api/plan", content=body, headers={"Content-Type": "application/json"})
    assert response.status_code == 400
    assert response.json()["field"] == field and words in response.json()["error"]


def test_a_document_the_schema_rejects_gets_400_naming_the_field(client):
    document = _document(client)
    document["paths"][2]["waypoints"][1] = "x"
    response = client.post("/api/plan", json={"document": document})
    assert response.status_code == 400
    assert response.json()["field"] == "document.paths[2].waypoints[1]"
    assert "'x' is not of type 'array'" in response.json()["error"]
    document = _document(client)
    document["units"]["length"] = "furlong"
    response = client.post("/api/simulate", json={"document": document})
    assert response.status_code == 400 and response.json()["field"] == "document.units.length"
    assert client.post("/api/plan", json={"document": _document(client)}).status_code == 200  # still serving


def test_simulate_runs_the_routes_robot_and_summarizes(client):
    response = client.post("/api/simulate", json={"document": _document(client), "path": "to_corner"})
    assert response.status_code == 200
    result = response.json()
    summary, run = result["summary"], result["run"]
    assert result["path"] == "to_corner"
    assert {"rms_cross_track_error", "final_position_error", "finish_time", "duration"} <= set(summary)
    assert len(run["time"]) == len(run["true_x"]) == len(run["lookahead_x"]) > 10
    assert summary["finish_time"] >= summary["duration"] - 0.05
    assert summary["rms_cross_track_error"] < 2.0  # inches: the follower tracks the plan
    assert math.hypot(run["true_x"][-1] - run["x"][-1], run["true_y"][-1] - run["y"][-1]) < 6
    bad = client.post("/api/simulate", json={"document": _document(client), "path": "nope"})
    assert bad.status_code == 400 and bad.json()["field"] == "path" and "no path named 'nope'" in bad.json()["error"]
    bad = client.post("/api/simulate", json={"document": _document(client), "path": 3})
    assert bad.status_code == 400 and bad.json()["field"] == "path"


def test_save_writes_a_valid_route_holding_the_edit(client, folder):
    info = client.get("/api/route").json()
    document = info["document"]
    document["paths"][2]["waypoints"][1][:2] = [10, 20]
    response = client.post("/api/save", json={"document": document, "version": info["version"]})
    assert response.status_code == 200, response.json()
    saved = routes.load_route(folder / "auton.json")  # validates against the schema
    assert saved.raw["paths"][2]["waypoints"][1] == [10, 20, document["paths"][2]["waypoints"][1][2]]
    assert response.json()["version"] == client.get("/api/route").json()["version"]


def test_save_refuses_a_file_changed_on_disk_unless_forced(client, folder):
    info = client.get("/api/route").json()
    (folder / "auton.json").write_text((folder / "auton.json").read_text().replace("sweep", "other"))
    changed = (folder / "auton.json").read_text()
    response = client.post("/api/save", json={"document": info["document"], "version": info["version"]})
    assert response.status_code == 409 and response.json()["conflict"] is True
    assert "changed on disk" in response.json()["error"]
    assert (folder / "auton.json").read_text() == changed
    forced = client.post("/api/save", json={"document": info["document"], "version": info["version"], "force": True})
    assert forced.status_code == 200
    assert routes.load_route(folder / "auton.json").paths[0].name == "sweep"


def test_save_refuses_an_infeasible_or_invalid_route_and_leaves_the_file(client, folder):
    before = (folder / "auton.json").read_bytes()
    info = client.get("/api/route").json()
    document = copy.deepcopy(info["document"])
    document["paths"][2]["waypoints"][1][:2] = document["paths"][2]["waypoints"][0][:2]
    response = client.post("/api/save", json={"document": document, "version": info["version"]})
    assert response.status_code == 400 and response.json()["error"].startswith("not saved: ")
    assert "(waypoint 1)" in response.json()["error"] and response.json()["waypoint"] == 1
    document = copy.deepcopy(info["document"])
    document["version"] = 2
    response = client.post("/api/save", json={"document": document, "version": info["version"]})
    assert response.status_code == 400 and response.json()["field"] == "document.version"
    assert (folder / "auton.json").read_bytes() == before


@pytest.mark.parametrize("name", ["../outside.json", "/tmp/outside.json", "sub/x.json", "..", "x.txt", "", 7])
def test_save_never_writes_outside_the_routes_folder(client, folder, name):
    response = client.post("/api/save", json={"document": _document(client), "file": name, "version": None})
    assert response.status_code == 400 and response.json()["field"] == "file"
    assert [p.name for p in folder.parent.iterdir()] == ["routes"]
    assert sorted(p.name for p in folder.iterdir()) == ["auton.json"]


def test_save_as_a_new_file_in_the_folder_and_refuse_to_replace_one_unseen(client, folder):
    document = _document(client)
    response = client.post("/api/save", json={"document": document, "file": "copy.json", "version": None})
    assert response.status_code == 200
    assert routes.load_route(folder / "copy.json").raw == document
    again = client.post("/api/save", json={"document": document, "file": "copy.json", "version": None})
    assert again.status_code == 409 and "was created" in again.json()["error"]


def test_import_a_real_pathplanner_file_gives_a_route_and_warnings(client, folder):
    content = base64.b64encode(PATHPLANNER.read_bytes()).decode()
    response = client.post("/api/import", json={"name": PATHPLANNER.name, "content": content})
    assert response.status_code == 200, response.json()
    result = response.json()
    assert result["format"].startswith("PathPlanner 2024") and result["warnings"]
    assert any("maxAngularAcceleration" in w for w in result["warnings"])
    assert all("tread-import-" not in w for w in result["warnings"])  # the temporary folder is not shown
    routes.parse_route(result["document"])
    planned = client.post("/api/plan", json={"document": result["document"]}).json()
    assert planned["feasible"]
    saved = client.post("/api/save", json={"document": result["document"], "file": "amp.json", "version": None})
    assert saved.status_code == 200 and routes.load_route(folder / "amp.json").paths


@pytest.mark.parametrize("body, field", [
    ({"name": "x.path", "content": "***"}, "content"),
    ({"name": "x.path"}, "content"),
    ({"content": ""}, "name"),
    ({"name": "x.path", "content": base64.b64encode(b"hello there").decode()}, "content"),
    ({"name": "x.path", "content": base64.b64encode(b'{"waypoints": 3}').decode()}, "content"),
])
def test_import_of_a_bad_file_gets_400(client, body, field):
    response = client.post("/api/import", json=body)
    assert response.status_code == 400 and response.json()["field"] == field
    assert response.json()["error"]


def test_a_session_without_a_file_starts_a_new_route_saved_in_the_current_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with TestClient(create_app(None)) as c:
        info = c.get("/api/route").json()
        assert info["new"] is True and info["file"] == "route.json" and info["version"] is None
        assert c.post("/api/plan", json={"document": info["document"]}).json()["feasible"]
        assert c.post("/api/save", json={"document": info["document"], "file": "route.json"}).status_code == 200
    assert routes.load_route(tmp_path / "route.json").paths[0].name == "path"


def test_the_page_and_its_bundle_are_served(client):
    page = client.get("/")
    assert page.status_code == 200 and '<script src="/static/editor.js">' in page.text
    bundle = client.get("/static/editor.js")
    assert bundle.status_code == 200 and len(bundle.content) > 10_000
    assert "http://" not in page.text and "https://" not in page.text  # nothing fetched from elsewhere


def test_edit_command_refuses_a_bad_port_or_file(tmp_path, capsys):
    assert main(["edit", str(tmp_path / "missing.json"), "--no-browser"]) == 1
    assert "missing.json" in capsys.readouterr().err
    assert main(["edit", "--port", "70000", "--no-browser"]) == 1
    assert "--port must be in [0, 65535], got 70000" in capsys.readouterr().err


def test_edit_command_serves_on_loopback_and_stops_on_ctrl_c(folder):
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(tread.__file__).parents[1]))  # this tread
    process = subprocess.Popen([sys.executable, "-c", "import sys; from tread.cli import main; sys.exit(main())",
                                "edit", str(folder / "auton.json"), "--no-browser"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env=env)
    try:
        line = process.stdout.readline()
        assert line.startswith("tread edit: http://127.0.0.1:"), line
        url = line.split()[2]
        with urllib.request.urlopen(url + "api/route", timeout=10) as answer:
            assert json.load(answer)["file"] == "auton.json"
        process.send_signal(signal.SIGINT)
        assert process.wait(timeout=10) == 0
        assert "Traceback" not in process.stderr.read()
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def test_export_gives_the_plan_as_tread_plan_writes_it(client, folder):
    from tread.trajectory_export import to_wpilib_json

    document = _document(client)
    response = client.post("/api/export", json={"document": document, "path": "to_corner", "format": "wpilib"})
    assert response.status_code == 200
    route = routes.load_route(folder / "auton.json")
    expected = to_wpilib_json(route.path("to_corner").plan(None, route.robot_track_width()))
    assert response.json() == {"file": "to_corner.wpilib.json", "text": expected}
    assert json.loads(response.json()["text"])[-1]["time"] > 0
    bad = client.post("/api/export", json={"document": document, "path": "to_corner", "format": "xml"})
    assert bad.status_code == 400 and bad.json()["field"] == "format"
    bad = client.post("/api/export", json={"document": document, "path": None, "format": "csv"})
    assert bad.status_code == 400 and bad.json()["field"] == "path"


def test_a_velocity_zone_in_the_files_units_slows_the_plan(client):
    document = _document(client)
    plain = client.post("/api/plan", json={"document": document}).json()["paths"][2]
    document["paths"][2]["constraints"] = {"velocity_zones": [{"start": 5, "end": 25, "max_velocity": 20}]}
    zoned = client.post("/api/plan", json={"document": document}).json()["paths"][2]
    assert zoned["duration"] > plain["duration"]
    inside = [v for s, v in zip(zoned["samples"]["s"], zoned["samples"]["velocity"]) if 5 <= s <= 25]
    assert inside and max(inside) <= 20 + 1e-6  # inches per second, as the file says
    assert "velocity_zone" in zoned["samples"]["binding"]


def _mutations(document, rng):
    """Seeded damaged copies of a route document: one value replaced by a value of another kind."""
    junk = [None, True, -1, 0, 1e308, -1e-300, "x", "", [], {}, [1], [[1, 2]], {"a": 1}, 10**30, "NaN"]

    def slots(value, path=()):
        yield path
        if isinstance(value, dict):
            for key, child in value.items():
                yield from slots(child, path + (key,))
        elif isinstance(value, list):
            for i, child in enumerate(value):
                yield from slots(child, path + (i,))

    places = list(slots(document))
    for _ in range(120):
        copy_ = copy.deepcopy(document)
        place = places[rng.integers(len(places))]
        if not place:
            continue
        parent = copy_
        for key in place[:-1]:
            parent = parent[key]
        parent[place[-1]] = copy.deepcopy(junk[rng.integers(len(junk))])
        yield place, copy_


def test_damaged_documents_get_200_or_400_never_a_crash(client):
    import numpy as np

    document = _document(client)
    document["paths"] = document["paths"][2:]  # one quintic path keeps the loop short
    for place, damaged in _mutations(document, np.random.default_rng(13)):
        for call in ("/api/plan", "/api/save"):
            response = client.post(call, json={"document": damaged, "file": "fuzz.json", "version": None,
                                               "force": True})
            assert response.status_code in (200, 400), (call, place, response.json())
            if response.status_code == 400:
                assert response.json()["error"] and response.json()["field"], (call, place)
    assert client.post("/api/plan", json={"document": _document(client)}).json()["feasible"]


def test_plan_gives_the_markers_where_the_core_resolves_them(client, folder):
    result = client.post("/api/plan", json={"document": _document(client)}).json()
    route = routes.load_route(folder / "auton.json")
    for index, spec in enumerate(route.paths):
        planned = result["paths"][index]
        schedule = spec.marker_schedule(spec.plan(spec.build(), route.robot_track_width()))
        assert [m["name"] for m in planned["markers"]] == [name for name, _, _ in spec.markers]
        for i, marker in enumerate(planned["markers"]):
            assert marker["s"] == pytest.approx(schedule.resolved(i).distance / 0.0254, abs=1e-5)  # inches
            assert marker["t"] == pytest.approx(schedule.resolved(i).time, abs=1e-6)
    sweep = result["paths"][0]["markers"]
    assert sweep[0]["s"] == pytest.approx(6, abs=1e-6)  # {"name": "intake_on", "s": 6}: 6 in from the start
    assert sweep[1]["t"] == pytest.approx(result["paths"][0]["duration"] - 0.25, abs=1e-6)


def test_a_marker_past_the_paths_end_makes_the_plan_infeasible_and_is_not_saved(client, folder):
    document = _document(client)
    document["paths"][2]["markers"] = [{"name": "late", "s": 10_000}]
    result = client.post("/api/plan", json={"document": document}).json()
    assert not result["feasible"]
    assert "markers[0].value must be finite and in [0, " in result["paths"][2]["error"]
    before = (folder / "auton.json").read_bytes()
    info = client.get("/api/route").json()
    response = client.post("/api/save", json={"document": document, "file": "auton.json", "version": info["version"]})
    assert response.status_code == 400 and "markers[0]" in response.json()["error"]
    assert (folder / "auton.json").read_bytes() == before


def test_export_cpp_gives_the_header_tread_export_writes(client, folder, tmp_path):
    document = _document(client)
    response = client.post("/api/export", json={"document": document, "format": "cpp", "file": "auton.json"})
    assert response.status_code == 200
    assert main(["export", str(folder / "auton.json"), "--cpp", str(tmp_path / "auton.hpp")]) == 0
    expected = (tmp_path / "auton.hpp").read_text().replace("Generated by tread export", "Generated by tread edit")
    assert response.json() == {"file": "auton.hpp", "text": expected}
    assert "namespace auton {" in expected and '"intake_on"' in expected
    document["paths"][2]["markers"] = [{"name": "late", "s": 10_000}]
    bad = client.post("/api/export", json={"document": document, "format": "cpp", "file": "auton.json"})
    assert bad.status_code == 400 and bad.json()["field"] == "document" and "markers[0]" in bad.json()["error"]
    bad = client.post("/api/export", json={"document": _document(client), "format": "cpp", "file": 7})
    assert bad.status_code == 400 and bad.json()["field"] == "file"


def test_export_jerryio_gives_the_lemlib_text_of_a_bezier_path(client, folder, tmp_path):
    from tread import importers

    document = _document(client)
    response = client.post("/api/export", json={"document": document, "format": "jerryio", "path": "sweep"})
    assert response.status_code == 200
    assert main(["export", str(folder / "auton.json"), "--jerryio", str(tmp_path / "sweep.txt"),
                 "--path", "sweep"]) == 0
    assert response.json() == {"file": "sweep.txt", "text": (tmp_path / "sweep.txt").read_text()}
    (tmp_path / "back.txt").write_text(response.json()["text"])
    back = importers.load(tmp_path / "back.txt").raw["paths"][0]["control_points"]
    assert np.allclose(back, document["paths"][0]["control_points"], atol=1e-3)  # tread import reads it back
    bad = client.post("/api/export", json={"document": document, "format": "jerryio", "path": "to_corner"})
    assert bad.status_code == 400 and "only bezier paths export" in bad.json()["error"]


def test_simulate_without_a_path_runs_the_whole_route_in_order(client):
    document = _document(client)
    whole = client.post("/api/simulate", json={"document": document}).json()
    assert whole["path"] is None and whole["paths"] == ["sweep", "smoothed_corner", "to_corner"]
    legs = [client.post("/api/simulate", json={"document": document, "path": name}).json() for name in whole["paths"]]
    assert [leg["path"] for leg in whole["legs"]] == whole["paths"]
    assert whole["summary"]["duration"] == pytest.approx(sum(leg["summary"]["duration"] for leg in legs), rel=1e-12)
    assert whole["summary"]["finish_time"] >= whole["summary"]["duration"] - 0.1
    run = whole["run"]
    assert run["leg"][0] == 0 and run["leg"][-1] == 2 and sorted(set(run["leg"])) == [0, 1, 2]
    assert all(b >= a for a, b in zip(run["time"], run["time"][1:]))  # one clock, legs back to back
    assert all(b >= a for a, b in zip(run["leg"], run["leg"][1:]))  # in file order
    first = legs[0]["run"]  # the first leg is the lone run of the first path
    assert (run["true_x"][0], run["true_y"][0]) == (first["true_x"][0], first["true_y"][0])
    end = routes.parse_route(document).paths[2].build()
    assert math.hypot(run["true_x"][-1] - end.x[-1] / 0.0254, run["true_y"][-1] - end.y[-1] / 0.0254) < 6
    # each leg starts where the robot ended the one before, not at its path's start
    second = [i for i, leg in enumerate(run["leg"]) if leg == 1][0]
    assert math.hypot(run["true_x"][second] - run["true_x"][second - 1],
                      run["true_y"][second] - run["true_y"][second - 1]) < 3


def test_simulate_of_a_route_with_a_routine_runs_the_routine_as_tread_sim_does(client):
    from tread import route_run
    simulate_routine, step_lines = route_run.simulate_routine, route_run.step_lines

    document = _document(client)
    document["routine"] = [{"step": "follow", "path": "sweep"}, {"step": "turn_to_heading", "heading": 90},
                           {"step": "command", "name": "intake"}, {"step": "wait", "time": 0.2}]
    result = client.post("/api/simulate", json={"document": document}).json()
    run = simulate_routine(routes.parse_route(document, "route"), 0.01, 120.0)
    assert result["routine"] is True and result["path"] is None
    assert result["lines"] == step_lines(run)  # the lines tread sim prints
    assert result["summary"]["done"] is True
    assert result["summary"]["finish_time"] == pytest.approx(run.record.finished, abs=1e-9)
    assert result["summary"]["steps"] == 4 and result["summary"]["events"] == len(run.record.events)
    assert result["summary"]["final_x"] == pytest.approx(run.telemetry["true_x"][-1] / 0.0254, abs=1e-6)
    assert [name for name, _ in result["commands"]] == [name for name, _ in run.commands]
    out = result["run"]
    assert len(out["time"]) == len(out["true_x"]) == len(out["leg"]) > 10
    assert out["leg"][0] == 0 and out["leg"][-1] == 3 and all(b >= a for a, b in zip(out["leg"], out["leg"][1:]))
    alone = client.post("/api/simulate", json={"document": document, "path": "sweep"}).json()
    assert alone["routine"] is False and alone["path"] == "sweep"  # a named path runs alone
    document["routine"][1]["heading"] = "east"
    bad = client.post("/api/simulate", json={"document": document})
    assert bad.status_code == 400 and bad.json()["step"] == 1 and "routine[1]" in bad.json()["error"]
