"""examples/vex_v5's path data: the path.jerryio path it follows, imported and exported by tread.

The C++ example (example_vex_v5_sim in ctest, and the V5 cross build) compiles
examples/vex_v5/skills_route.hpp. These tests prove that header is what `tread export --cpp`
writes today from examples/vex_v5/skills_route.json, and that the route's path is the team's
path as `tread import` reads it, so the example always drives the real file through the current
importer and exporter."""

import json
import pathlib

from data_dir import REAL
from tread.cli import main
from tread.importers import import_command

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "vex_v5"
ROUTE = EXAMPLE / "skills_route.json"
HEADER = EXAMPLE / "skills_route.hpp"
SOURCE = REAL / "jerryio" / "nebula-janSkillsPathExperimental.tarball.txt"


def test_the_checked_in_header_is_what_tread_export_writes_today(tmp_path):
    out = tmp_path / HEADER.name
    assert main(["export", str(ROUTE), "--cpp", str(out)]) == 0
    assert out.read_text() == HEADER.read_text(), f"regenerate: tread export {ROUTE} --cpp {HEADER}"


def test_the_path_is_the_teams_path_18_as_tread_import_reads_it():
    imported = json.loads(import_command(SOURCE, full_speed=1.9, warn=lambda message: None))
    team = next(p for p in imported["paths"] if p["name"] == "Path 18")
    route = json.loads(ROUTE.read_text())
    assert route["units"] == imported["units"] == {"length": "in"}
    (sweep,) = route["paths"]
    assert sweep["builder"] == team["builder"] == "bezier"
    assert sweep["control_points"] == team["control_points"]
    # The team's speed limit, read with 127 = 1.9 m/s; the example adds only what the file lacks.
    assert sweep["constraints"]["max_velocity"] == team["constraints"]["max_velocity"]
    assert set(sweep["constraints"]) - set(team["constraints"]) == {
        "max_acceleration", "max_centripetal_acceleration", "max_wheel_speed"}
    assert [m["name"] for m in sweep["markers"]] == ["intake_on", "intake_off"]
