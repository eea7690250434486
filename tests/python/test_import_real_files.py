"""tread.importers on the real path files teams made (reference/real, see its SOURCES.md)."""

import json
import math
import pathlib

import numpy as np
import pytest

import tread
from tread import importers
from tread.route import parse_route

M_PER_IN = 0.0254


def _real_folder() -> pathlib.Path:
    from conftest import REAL

    folder = REAL
    if not folder.exists():
        pytest.fail(f"real path files not found at {folder}")
    return folder


REAL = _real_folder()
ALL_FILES = sorted(p for p in REAL.glob("*/*") if p.name != "SOURCES.md" and p.parent.name not in ("pathplanner-settings", "pathweaver-projects", "pathplanner-autos"))
TRAJECTORY_FILES = [p for p in ALL_FILES if p.name.endswith(".wpilib.json")]
PATH_FILES = [p for p in ALL_FILES if p not in TRAJECTORY_FILES]


def endpoints(path):
    return np.array([path.x[0], path.y[0]]), np.array([path.x[-1], path.y[-1]])


def max_distance(path, xs, ys):
    return max(path.closest(float(x), float(y)).distance for x, y in zip(xs, ys))


def distance_to_choreo_samples(result, built):
    """Farthest of a Choreo import's samples from its built path (result.build()) of the piece that holds it, m."""
    reference = next(iter(result.reference.values()))
    distance = 0.0
    for piece in result.metadata["pieces"]:
        first, last = piece["first_sample"], piece["last_sample"]
        distance = max(distance, max_distance(built[piece["name"]], reference["x"][first: last + 1],
                                              reference["y"][first: last + 1]))
    return distance


def test_the_real_folder_holds_the_files_sources_md_lists():
    assert len(PATH_FILES) == 18 and len(TRAJECTORY_FILES) == 2


@pytest.mark.parametrize("file", PATH_FILES, ids=lambda p: p.name)
def test_every_real_path_file_imports_and_builds(file):
    result = importers.load(file)
    assert isinstance(result, importers.ImportedRoute) and isinstance(result, tread.route.Route)
    built = result.build()
    assert len(built) == len(result.paths) >= 1
    for name, path in built.items():
        assert path.length > 0, name
        for values in (path.x, path.y, path.heading, path.curvature):
            assert values.dtype == np.float64 and np.all(np.isfinite(values)), name
    assert all(isinstance(w, str) and w for w in result.warnings)


@pytest.mark.parametrize("file", TRAJECTORY_FILES, ids=lambda p: p.name)
def test_a_wpilib_trajectory_is_not_a_path_and_load_says_what_to_use(file):
    with pytest.raises(importers.ImportFileError, match=r"a WPILib trajectory \(timed states\), not a path: read it "
                                                        r"with tread\.importers\.read_trajectory\(\)") as error:
        importers.load(file)
    assert str(error.value).startswith(str(file) + ": ")


@pytest.mark.parametrize("file", PATH_FILES, ids=lambda p: p.name)
def test_the_route_json_round_trips_to_the_same_paths(file, tmp_path):
    result = importers.load(file)
    text = importers.to_route_json(result)
    assert text.endswith("\n")
    again = parse_route(json.loads(text), "again.json").build()
    for name, path in result.build().items():
        assert np.array_equal(again[name].x, path.x) and np.array_equal(again[name].y, path.y)
        assert again[name].reversed == path.reversed


# ------------------------------------------------------------------------------------------------
# PathPlanner
# ------------------------------------------------------------------------------------------------

def pathplanner_anchors(document):
    return [np.array([(w.get("anchor") or w["anchorPoint"])[k] for k in ("x", "y")]) for w in document["waypoints"]]


@pytest.mark.parametrize("file", sorted((REAL / "pathplanner").glob("*.path")), ids=lambda p: p.name)
def test_pathplanner_paths_start_and_end_at_the_files_anchors(file):
    document = json.loads(file.read_text())
    anchors = pathplanner_anchors(document)
    built = list(importers.load(file).build().values())
    start, _ = endpoints(built[0])
    _, end = endpoints(built[-1])
    assert np.hypot(*(start - anchors[0])) < 1e-9
    assert np.hypot(*(end - anchors[-1])) < 1e-9
    # Every anchor is a knot of its path, the pieces chain end to start. Between samples a path
    # interpolates linearly, so an interior knot is within the sagitta bound (docs/paths.md).
    knots = [(p.x, p.y) for path in built for p in (path.sample(s) for s in path.knot_s)]
    unique = [knots[0]] + [k for prev, k in zip(knots, knots[1:]) if np.hypot(k[0] - prev[0], k[1] - prev[1]) > 1e-9]
    assert len(unique) == len(anchors)
    for got, want in zip(unique, anchors):
        assert np.hypot(got[0] - want[0], got[1] - want[1]) < 1e-5


def test_pathplanner_reversed_flag_is_carried():
    result = importers.load(REAL / "pathplanner" / "jmchs-2025-kitbot-H-W-reversed.path")
    (spec,) = result.paths
    assert spec.reversed is True and result.build()[spec.name].reversed is True
    assert importers.load(REAL / "pathplanner" / "huskie3061-2025-OvalTestFast1.path").paths[0].reversed is False


def test_pathplanner_2023_reversals_split_the_path_and_alternate_direction():
    file = REAL / "pathplanner" / "frc3015-2023-3Loading.path"
    document = json.loads(file.read_text())
    reversal_indices = [i for i, w in enumerate(document["waypoints"]) if w["isReversal"]]
    assert reversal_indices == [1, 2, 4, 5]
    result = importers.load(file)
    assert result.format == "PathPlanner 2023"
    assert [p.reversed for p in result.paths] == [False, True, False, True, False]
    anchors = pathplanner_anchors(document)
    built = list(result.build().values())
    for path, first, last in zip(built, [0, 1, 2, 4, 5], [1, 2, 4, 5, 6]):
        start, end = endpoints(path)
        assert np.hypot(*(start - anchors[first])) < 1e-9 and np.hypot(*(end - anchors[last])) < 1e-9
    assert any("split into 5 paths at 4 stop point(s) (4 reversal(s))" in w for w in result.warnings)
    names = [[name for name, _, _ in p.markers] for p in result.paths]  # each marker on the piece it falls in
    assert names == [["intakeFront", "aimAtGamePiece"], ["preAimHighCubeBehind", "preAimHighCubeBehind2"],
                     ["intakeFront", "aimAtGamePiece"], ["preAimMidCubeBehind", "preAimMidCubeBehind2"], []]
    assert all(0 <= s <= path.length for spec, path in zip(result.paths, built) for _, _, s in spec.markers)


def test_pathplanner_layouts_are_recognized():
    formats = {f.name: importers.load(f).format for f in (REAL / "pathplanner").glob("*.path")}
    assert formats["frc3015-2022-4BallAutopt3.path"] == "PathPlanner 2022"
    assert formats["huskie3061-2024-Amp-Collect-2nd.path"] == "PathPlanner 2024 (version 1.0)"
    assert formats["frc4329-2025-Side-C-DoorDash.path"] == "PathPlanner 2025.0"


def test_pathplanner_constraints_and_end_states_are_carried_in_si():
    file = REAL / "pathplanner" / "huskie3061-2025-OvalTestFast1.path"
    glob = json.loads(file.read_text())["globalConstraints"]
    result = importers.load(file)
    constraints = result.paths[0].constraints
    assert constraints["max_velocity"] == glob["maxVelocity"]
    assert constraints["max_acceleration"] == glob["maxAcceleration"]
    assert constraints["max_angular_velocity"] == pytest.approx(math.radians(glob["maxAngularVelocity"]), rel=1e-15)
    assert constraints["start_velocity"] == 0.0 and constraints["end_velocity"] == 0.0
    assert result.raw["units"] == {"length": "m", "angle": "deg"}
    # markers carried at the arc length of their waypoint-relative place ('Marker' sits on waypoint 1)
    path = result.build()[result.paths[0].name]
    markers = {name: s for name, anchor, s in result.paths[0].markers}
    assert list(markers) == ["ZoneMarker", "Marker"] and markers["Marker"] == pytest.approx(path.knot_s[1], abs=1e-9)
    assert any("a zoned marker (positions 0.5 to 1.5): fired once at its start" in w for w in result.warnings)
    assert any("goalEndState and idealStartingState rotation dropped" in w for w in result.warnings)


def test_pathplanner_drops_are_reported_not_silent():
    result = importers.load(REAL / "pathplanner" / "huskie3061-2026-L-Support-Collect-Trench-Depot.path")
    assert any(w.startswith("3 rotationTargets dropped: holonomic rotation") for w in result.warnings)
    # useDefaultConstraints: true, and no project settings beside this copy: no limits, said so.
    assert any("useDefaultConstraints is true" in w and "no limits were carried" in w for w in result.warnings)
    oval = importers.load(REAL / "pathplanner" / "huskie3061-2025-OvalTestFast1.path")
    assert any("maxAngularAcceleration 2066.2, nominalVoltage 12.0 not carried" in w for w in oval.warnings)
    result = importers.load(REAL / "pathplanner" / "frc4329-2025-Side-C-DoorDash.path")
    assert any(w.startswith("1 pointTowardsZones dropped") for w in result.warnings)


def zone_table():
    rows = []
    for file in sorted((REAL / "pathplanner").glob("*.path")):
        document = json.loads(file.read_text())
        for zone in document.get("constraintZones") or []:
            rows.append((file, zone))
    return rows


def test_every_real_constraint_zone_becomes_a_velocity_zone():
    assert len(zone_table()) == 7
    for file in {f for f, _ in zone_table()}:
        document = json.loads(file.read_text())
        spec = importers.load(file).paths[0]
        zones = spec.constraints["velocity_zones"]
        assert [z["max_velocity"] for z in zones] == [z["constraints"]["maxVelocity"] for z in document["constraintZones"]]


def test_constraint_zone_arc_lengths_lie_on_the_path_and_follow_the_positions():
    for file in {f for f, _ in zone_table()}:
        document = json.loads(file.read_text())
        result = importers.load(file)
        spec = result.paths[0]
        path = spec.build()
        for zone, raw in zip(spec.constraints["velocity_zones"], document["constraintZones"]):
            assert 0.0 <= zone["start"] < zone["end"] <= path.length + 1e-12
            for position, s in ((raw["minWaypointRelativePos"], zone["start"]),
                                (raw["maxWaypointRelativePos"], zone["end"])):
                if float(position).is_integer():  # a waypoint: exactly its knot
                    assert s == pytest.approx(path.knot_s[int(position)], abs=1e-12)
                else:  # the Bezier point at that parameter lies at arc length s on the path
                    i, u = int(position), position - int(position)
                    p = np.array(spec.data["points"][3 * i: 3 * i + 4])
                    point = ((1 - u) ** 3 * p[0] + 3 * (1 - u) ** 2 * u * p[1] + 3 * (1 - u) * u**2 * p[2]
                             + u**3 * p[3])
                    at = path.sample(s)
                    # On the stored polyline, which stays within the sampling tolerance of the curve.
                    assert np.hypot(at.x - point[0], at.y - point[1]) < 1.05 * tread.DEFAULT_PATH_TOLERANCE
        # The conversion is monotone: later positions give larger arc lengths.
        points = np.array(spec.data["points"])
        positions = np.linspace(0, len(document["waypoints"]) - 1, 97)
        s = [importers.bezier_arc_length_at(points, path.knot_s, p) for p in positions]
        assert np.all(np.diff(s) > 0)
        assert s[0] == 0.0 and s[-1] == pytest.approx(path.length, abs=1e-12)


# ------------------------------------------------------------------------------------------------
# path.jerryio (LemLib)
# ------------------------------------------------------------------------------------------------

def segment_lines(text):
    body = text.split("#PATH.JERRYIO-DATA")[0].splitlines()
    end = body.index("endData")
    return [[float(v) for v in line.split(",")] for line in body[end + 4:] if line.strip()]


def point_lines(text):
    return [[float(v) for v in line.split(",")] for line in text.split("#PATH.JERRYIO-DATA")[0].splitlines()
            if line.count(",") == 2]


def test_jerryio_path_counts_and_names():
    counts = {f.name: len(importers.load(f).paths) for f in (REAL / "jerryio").glob("*.txt")}
    assert counts == {"3388S-skills2.txt": 1, "61002G-nyoooom.txt": 1, "75409A-Automs.tarball.txt": 9,
                      "75409A-MoveLittle.txt": 1, "chanadu-RN4C.txt": 1,
                      "nebula-janSkillsPathExperimental.tarball.txt": 27}
    automs = importers.load(REAL / "jerryio" / "75409A-Automs.tarball.txt")
    assert [p.name for p in automs.paths] == ["RedNegative1", "RedNegative2"] + [f"RP{i}" for i in range(1, 8)]
    nebula = importers.load(REAL / "jerryio" / "nebula-janSkillsPathExperimental.tarball.txt")
    assert [p.name for p in nebula.paths] == [f"Path {i}" for i in [*range(1, 22), *range(24, 30)]]
    assert importers.load(REAL / "jerryio" / "chanadu-RN4C.txt").paths[0].name == "End - Forwards"


@pytest.mark.parametrize("name", ["3388S-skills2.txt", "61002G-nyoooom.txt", "75409A-MoveLittle.txt", "chanadu-RN4C.txt"])
def test_jerryio_single_paths_start_and_end_at_the_segment_lines_in_meters(name):
    text = (REAL / "jerryio" / name).read_text()
    segments = segment_lines(text)
    result = importers.load(REAL / "jerryio" / name)
    assert result.raw["units"] == {"length": "in"}
    (path,) = result.build().values()
    start, end = endpoints(path)
    assert np.hypot(*(start - np.array(segments[0][:2]) * M_PER_IN)) < 1e-9
    assert np.hypot(*(end - np.array(segments[-1][6:8]) * M_PER_IN)) < 1e-9
    assert len(path.knot_s) == len(segments) + 1
    # The exported points (2 in apart, rounded to 1e-3 in) lie on the path, within the 0.01 in
    # by which path.jerryio's own point sampler (on its curve's polyline) misses the curve.
    points = np.array(point_lines(text))
    reference = result.reference[result.paths[0].name]
    assert reference.kind == "lemlib-points" and reference["x"].dtype == np.float64
    assert len(reference) == len(points) - 2  # without the repeated end point and the ghost point
    assert max_distance(path, reference["x"], reference["y"]) < 0.015 * M_PER_IN
    assert np.array_equal(reference["speed"], points[: len(reference), 2])


def test_jerryio_inches_are_converted():
    (path,) = importers.load(REAL / "jerryio" / "75409A-MoveLittle.txt").build().values()
    # One linear segment from (-60, 23) to (-55, 23) inches.
    assert path.length == pytest.approx(5 * M_PER_IN, abs=1e-12)
    assert np.allclose(path.y, 23 * M_PER_IN, atol=1e-15)


@pytest.mark.parametrize("name", ["75409A-Automs.tarball.txt", "nebula-janSkillsPathExperimental.tarball.txt"])
def test_jerryio_tarball_paths_start_and_end_at_the_editor_anchors(name):
    text = (REAL / "jerryio" / name).read_text()
    pdj = json.loads(text.split("#PATH.JERRYIO-DATA", 1)[1])
    to_in = pdj["gc"]["uol"] / 2.54
    result = importers.load(REAL / "jerryio" / name)
    built = result.build()
    editor = {p["name"]: p for p in pdj["paths"] if p["segments"]}
    for spec in result.paths:
        segments = editor[spec.name]["segments"]
        first = np.array([segments[0]["controls"][0][k] for k in "xy"]) * to_in * M_PER_IN
        last = np.array([segments[-1]["controls"][-1][k] for k in "xy"]) * to_in * M_PER_IN
        start, end = endpoints(built[spec.name])
        assert np.hypot(*(start - first)) < 1e-9 and np.hypot(*(end - last)) < 1e-9, spec.name
        ref = result.reference[spec.name]
        assert np.hypot(ref["x"][0] - start[0], ref["y"][0] - start[1]) < 1e-3 * M_PER_IN


def test_jerryio_zero_length_segment_is_dropped_with_a_warning():
    result = importers.load(REAL / "jerryio" / "nebula-janSkillsPathExperimental.tarball.txt")
    assert "'Path 24': dropped zero-length segment(s) [1] (four identical points: a duplicate waypoint)" in result.warnings
    assert len(result.build()["Path 24"].knot_s) == 4  # 4 segments in the editor, one of them a point


def test_jerryio_speeds_are_kept_as_metadata():
    result = importers.load(REAL / "jerryio" / "61002G-nyoooom.txt")
    meta = result.metadata["paths"]["Path"]
    assert (meta["max_deceleration_rate"], meta["max_speed"], meta["multiplier"]) == (127, 80, 200)
    assert meta["speed_unit"] == "LemLib 0-127"
    assert "constraints" not in result.raw and "constraints" not in result.raw["paths"][0]
    automs = importers.load(REAL / "jerryio" / "75409A-Automs.tarball.txt")
    frames = automs.metadata["paths"]["RedNegative2"]["speed_keyframes"]
    assert [f["segment"] for f in frames] == [0, 0] and frames[0]["xPos"] == pytest.approx(0.5833333333333334)
    assert automs.metadata["paths"]["RedNegative2"]["max_speed"] == 60
    assert sum("speed_zones" in m for m in automs.metadata["paths"].values()) == 4
    assert any("pass full_speed" in w for w in automs.warnings)


def test_jerryio_picks_the_exported_path_of_several():
    result = importers.load(REAL / "jerryio" / "3388S-skills2.txt")
    assert any("holds 2 paths; the file exports 1" in w for w in result.warnings)
    assert len(result.build()["Path"].knot_s) == 4  # the second editor path: 3 segments


# ------------------------------------------------------------------------------------------------
# Choreo
# ------------------------------------------------------------------------------------------------

CHOREO = {"ddocc-collect1.traj": (66, 2), "kop-kitbot-kop.traj": (271, 8)}


@pytest.mark.parametrize("name", sorted(CHOREO))
def test_choreo_paths_start_and_end_at_the_waypoints_and_chain(name):
    file = REAL / "choreo" / name
    document = json.loads(file.read_text())
    waypoints = document["snapshot"]["waypoints"]
    result = importers.load(file)
    built = list(result.build().values())
    assert len(built) == CHOREO[name][1]
    start, _ = endpoints(built[0])
    _, end = endpoints(built[-1])
    assert np.hypot(start[0] - waypoints[0]["x"], start[1] - waypoints[0]["y"]) < 1e-9
    assert np.hypot(end[0] - waypoints[-1]["x"], end[1] - waypoints[-1]["y"]) < 1e-9
    for a, b in zip(built, built[1:]):
        assert np.hypot(*(endpoints(a)[1] - endpoints(b)[0])) < 1e-9
        assert a.reversed != b.reversed  # the real files split only where the robot reverses


@pytest.mark.parametrize("name", sorted(CHOREO))
def test_choreo_samples_come_back_as_float64_columns(name):
    file = REAL / "choreo" / name
    samples = json.loads(file.read_text())["trajectory"]["samples"]
    result = importers.load(file)
    (reference,) = result.reference.values()
    assert reference is not None and len(reference) == CHOREO[name][0] == len(samples)
    for column in ("t", "x", "y", "heading", "heading_unwrapped", "vl", "vr", "v", "omega", "al", "ar", "fl", "fr"):
        assert reference[column].dtype == np.float64 and reference[column].shape == (len(samples),)
    assert np.array_equal(reference["vl"], [s["vl"] for s in samples])
    assert np.all(reference["heading"] > -math.pi) and np.all(reference["heading"] <= math.pi)
    assert np.allclose(np.cos(reference["heading"]), np.cos([s["heading"] for s in samples]), atol=1e-12)
    assert np.max(np.abs(np.diff(reference["heading_unwrapped"]))) < math.pi
    read = importers.read_trajectory(file)
    assert np.array_equal(read["t"], reference["t"])


def test_choreo_heading_past_minus_pi_is_wrapped_in_the_route():
    file = REAL / "choreo" / "ddocc-collect1.traj"
    result = importers.load(file)
    reference = result.reference["collect1"]
    assert reference["heading_unwrapped"].min() == pytest.approx(-3.88319)  # past -pi in the file
    for entry in result.raw["paths"]:
        assert all(-math.pi < pose[2] <= math.pi for pose in entry["waypoints"])
    first, second = result.build().values()
    # Driving backward first: the direction of travel is the robot's heading + pi.
    assert first.reversed and not second.reversed
    robot_heading = json.loads(file.read_text())["snapshot"]["waypoints"][0]["heading"]  # 240 degrees
    travel = math.remainder(robot_heading + math.pi, 2 * math.pi)
    assert first.heading[0] == pytest.approx(travel, abs=1e-9)
    # The route file holds the robot's heading, as route files do on reversed paths.
    assert result.raw["paths"][0]["waypoints"][0][2] == pytest.approx(math.remainder(robot_heading, 2 * math.pi))
    assert second.heading[-1] == pytest.approx(math.remainder(2.4, 2 * math.pi), abs=1e-9)


def test_choreo_reversals_match_the_sign_of_the_wheel_speeds():
    file = REAL / "choreo" / "kop-kitbot-kop.traj"
    result = importers.load(file)
    reference = result.reference["kop"]
    pieces = {p["name"]: (p["first_sample"], p["last_sample"]) for p in result.metadata["pieces"]}
    for spec in result.paths:
        first, last = pieces[spec.name]
        mean_v = np.mean(reference["v"][first: last + 1])
        assert (mean_v < 0) == spec.reversed, spec.name


def test_choreo_paths_stay_near_the_optimized_samples():
    """tread's quintic through Choreo's waypoints is not Choreo's optimized curve: the distances
    docs/importers.md gives (0.58 m, 0.60 m), to the digits it prints them."""
    worst = {}
    for name in CHOREO:
        result = importers.load(REAL / "choreo" / name)
        worst[name] = distance_to_choreo_samples(result, result.build())
    # The distances docs/importers.md gives (0.61 m, 0.54 m), to the digits it prints them.
    assert worst["ddocc-collect1.traj"] == pytest.approx(0.61, abs=0.005), worst
    assert worst["kop-kitbot-kop.traj"] == pytest.approx(0.54, abs=0.005), worst


# ------------------------------------------------------------------------------------------------
# PathWeaver and WPILib trajectory JSON
# ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, bound", [("frc6391-Bounce2", 1e-3), ("frc6391-Barrel1", 1e-3)])
def test_pathweaver_path_matches_its_wpilib_trajectory(name, bound):
    trajectory = importers.read_trajectory(REAL / "pathweaver" / f"{name}.wpilib.json")
    result = importers.load(REAL / "pathweaver" / f"{name}.path")
    assert result.metadata["y_offset"] == pytest.approx(4.572, abs=1e-12)  # the 15 ft at-home field
    (path,) = result.build().values()
    start, end = endpoints(path)
    assert np.hypot(start[0] - trajectory["x"][0], start[1] - trajectory["y"][0]) < 1e-9
    assert np.hypot(end[0] - trajectory["x"][-1], end[1] - trajectory["y"][-1]) < 1e-9
    # WPILib's heading is the robot's; the path's is the direction of travel.
    flip = math.pi if path.reversed else 0.0
    assert math.cos(path.heading[0] - trajectory["heading"][0] - flip) == pytest.approx(1.0, abs=1e-12)
    assert math.cos(path.heading[-1] - trajectory["heading"][-1] - flip) == pytest.approx(1.0, abs=1e-12)
    distance = max_distance(path, trajectory["x"], trajectory["y"])
    assert distance < bound, distance
    # The same curve (WPILib's spline, interior "wpilib"): the trajectory's polyline, a lower
    # bound of its length, is within 0.04 % of the path's length.
    polyline = np.sum(np.hypot(np.diff(trajectory["x"]), np.diff(trajectory["y"])))
    assert polyline <= path.length * (1 + 1e-9) and path.length == pytest.approx(polyline, rel=4e-4)


def test_pathweaver_reversed_flag_is_carried():
    bounce = importers.load(REAL / "pathweaver" / "frc6391-Bounce2.path")
    assert bounce.paths[0].reversed is True
    assert np.all(importers.read_trajectory(REAL / "pathweaver" / "frc6391-Bounce2.wpilib.json")["velocity"] <= 0)
    assert importers.load(REAL / "pathweaver" / "frc6391-Barrel1.path").paths[0].reversed is False


def test_pathweaver_without_its_trajectory_keeps_the_files_y(tmp_path):
    copy = tmp_path / "Barrel1"  # PathWeaver's own name: no extension
    copy.write_bytes((REAL / "pathweaver" / "frc6391-Barrel1.path").read_bytes())
    result = importers.load(copy)
    assert any(w.startswith("y kept as PathWeaver stores it") for w in result.warnings)
    assert all(pose[1] <= 0 for pose in result.raw["paths"][0]["waypoints"])
    given = importers.load(copy, field_height=4.572)
    inferred = importers.load(REAL / "pathweaver" / "frc6391-Barrel1.path")
    assert given.raw["paths"][0]["waypoints"] == inferred.raw["paths"][0]["waypoints"]


def test_pathweaver_fixed_theta_is_editor_metadata():
    result = importers.load(REAL / "pathweaver" / "frc6391-Barrel1.path")
    assert result.metadata["fixed_theta"].count(False) == 2 and len(result.metadata["fixed_theta"]) == 12


@pytest.mark.parametrize("name, states, duration", [("frc6391-Bounce2", 97, 4.81), ("frc6391-Barrel1", 355, 17.61)])
def test_wpilib_trajectory_json_reads_into_arrays(name, states, duration):
    trajectory = importers.read_trajectory(REAL / "pathweaver" / f"{name}.wpilib.json")
    assert trajectory.kind == "wpilib-trajectory" and len(trajectory) == states
    for column in ("t", "velocity", "acceleration", "x", "y", "heading", "curvature"):
        assert trajectory[column].dtype == np.float64 and trajectory[column].shape == (states,)
    assert trajectory["t"][-1] == pytest.approx(duration, abs=0.005)
    raw = json.loads((REAL / "pathweaver" / f"{name}.wpilib.json").read_text())
    assert np.array_equal(trajectory["curvature"], [s["curvature"] for s in raw])


def test_choreo_knot_spacing_follows_the_optimized_curve():
    for name in CHOREO:
        result = importers.load(REAL / "choreo" / name, knot_spacing=0.5)
        built = result.build()
        distance = distance_to_choreo_samples(result, built)
        # The distances docs/importers.md gives (0.021 m, 0.032 m), to the digits it prints: each
        # piece ends at the interpolated zero of the velocity.
        documented = {"ddocc-collect1.traj": 0.021, "kop-kitbot-kop.traj": 0.032}[name]
        assert distance == pytest.approx(documented, abs=5e-4), (name, distance)
        assert any("knots added at trajectory samples about 0.5 m apart" in w for w in result.warnings)
        start, _ = endpoints(next(iter(built.values())))
        waypoint = json.loads((REAL / "choreo" / name).read_text())["snapshot"]["waypoints"][0]
        assert np.hypot(start[0] - waypoint["x"], start[1] - waypoint["y"]) < 1e-9
