"""PathWeaver imports: WPILib's geometry (checked against robotpy-wpimath and the real exported
trajectories), and the project's units and field from pathweaver.json."""

import json
import math

import numpy as np
import pytest

import tread
from tread import importers
from tread.importers.pathweaver import read_rows

wpimath_spline = pytest.importorskip("wpimath.spline")

FT = 0.3048
PATHS = ("frc6391-Barrel1", "frc6391-Bounce2")


def real(name):
    from conftest import REAL

    return REAL / "pathweaver" / name


def wpilib_points(rows, offset, scale=1.0, per_segment=200):
    """Points of WPILib's splines from PathWeaver's control vectors (tangents negated when reversed),
    in meters: robotpy-wpimath's SplineHelper.quinticSplinesFromControlVectors."""
    sign = -1.0 if rows[0]["reversed"] else 1.0
    vectors = [wpimath_spline.Spline5.ControlVector((r["x"] * scale, sign * r["tangent_x"] * scale, 0.0),
                                                    (r["y"] * scale + offset, sign * r["tangent_y"] * scale, 0.0))
               for r in rows]
    points = []
    for spline in wpimath_spline.SplineHelper.quinticSplinesFromControlVectors(vectors):
        for u in np.linspace(0.0, 1.0, per_segment + 1):
            pose = spline.getPoint(float(u))
            pose = pose[0] if isinstance(pose, tuple) else pose
            points.append((pose.X(), pose.Y()))
    return np.array(points)


def max_distance(path, points):
    return max(path.closest(float(x), float(y)).distance for x, y in points)


@pytest.mark.parametrize("name", PATHS)
def test_a_pathweaver_import_is_wpilibs_spline_within_a_millimetre(name):
    file = real(f"{name}.path")
    result = importers.load(file)
    (path,) = result.build().values()
    rows = read_rows(file.read_text(), str(file))
    curve = wpilib_points(rows, result.metadata["y_offset"])
    distance = max_distance(path, curve)
    assert distance < 1e-3, distance
    # The route's spline is WPILib's polynomial, parameter for parameter.
    entry = result.raw["paths"][0]
    flip = math.pi if entry.get("reversed") else 0.0
    spline = tread.QuinticHermiteSpline.through([(x, y, h + flip) for x, y, h in entry["waypoints"]],
                                                interior="wpilib", tangent_lengths=entry["tangent_lengths"])
    ours = np.array([[spline.evaluate(k, u).position.x, spline.evaluate(k, u).position.y]
                     for k in range(spline.segment_count) for u in np.linspace(0.0, 1.0, 201)])
    assert np.max(np.hypot(*(ours - curve).T)) < 1e-9


@pytest.mark.parametrize("name", PATHS)
def test_a_pathweaver_import_holds_every_state_of_its_exported_trajectory_within_a_millimetre(name):
    trajectory = importers.read_trajectory(real(f"{name}.wpilib.json"))
    (path,) = importers.load(real(f"{name}.path")).build().values()
    distance = max_distance(path, zip(trajectory["x"], trajectory["y"]))
    assert distance < 1e-3, distance


def test_the_warning_shows_the_curvature_slope_jumps_at_interior_waypoints():
    result = importers.load(real("frc6391-Barrel1.path"))
    (warning,) = [w for w in result.warnings if w.startswith("interior waypoints:")]
    assert "at each of the 10 interior waypoints the curvature falls to 0 (between waypoints it reaches" in warning
    assert "waypoint " in warning and "1/m^2" in warning and "\"interior\": \"c2\"" in warning
    (path,) = result.build().values()
    # The curvature is 0 at each interior waypoint: WPILib's zero second derivative.
    for s in path.knot_s[1:-1]:
        assert abs(path.sample_at_distance(float(s)).curvature) < 1e-6


def project(tmp_path, unit, game, rows_text, export_unit="Always Meters"):
    folder = tmp_path / "PathWeaver"
    (folder / "Paths").mkdir(parents=True)
    (folder / "pathweaver.json").write_text(json.dumps(
        {"lengthUnit": unit, "exportUnit": export_unit, "maxVelocity": 10.0, "maxAcceleration": 6.0,
         "trackWidth": 2.0, "gameName": game, "outputDir": ".."}, indent=2))
    file = folder / "Paths" / "Barrel1"
    file.write_text(rows_text)
    return file


def in_feet(text):
    """The CSV with its four numbers per row in feet (a PathWeaver project kept in feet)."""
    lines = text.splitlines()
    out = [lines[0]]
    for line in lines[1:]:
        cells = line.split(",")
        out.append(",".join([repr(float(c) / FT) for c in cells[:4]] + cells[4:]))
    return "\n".join(out) + "\n"


def test_a_project_in_feet_is_read_in_feet_and_placed_on_its_field(tmp_path):
    text = real("frc6391-Barrel1.path").read_text()
    file = project(tmp_path, "Foot", "Barrel Racing Path", in_feet(text))
    result = importers.load(file)
    assert result.metadata["y_offset"] == pytest.approx(15 * FT, abs=1e-12)
    assert any(w.startswith("lengths in feet, as pathweaver.json declares (lengthUnit)") for w in result.warnings)
    (path,) = result.build().values()
    trajectory = importers.read_trajectory(real("frc6391-Barrel1.wpilib.json"))
    assert max_distance(path, zip(trajectory["x"], trajectory["y"])) < 1e-3
    assert path.length == pytest.approx(importers.load(real("frc6391-Barrel1.path")).build()["frc6391-Barrel1"].length,
                                        rel=1e-9)


def test_a_project_in_meters_takes_the_field_height_of_its_game(tmp_path):
    file = project(tmp_path, "Meter", "Rapid React", real("frc6391-Barrel1.path").read_text())
    result = importers.load(file)
    assert result.metadata["y_offset"] == pytest.approx(27 * FT, abs=1e-12)
    assert any("field height of the project's game 'Rapid React'" in w for w in result.warnings)


def test_an_unknown_game_falls_back_and_says_so(tmp_path):
    file = project(tmp_path, "Meter", "Our Practice Field", real("frc6391-Barrel1.path").read_text())
    result = importers.load(file)
    assert result.metadata.get("y_offset") is None
    assert any("'Our Practice Field' has no known field height" in w for w in result.warnings)


def test_without_a_project_file_the_assumptions_are_stated(tmp_path):
    file = tmp_path / "Barrel1"
    file.write_text(real("frc6391-Barrel1.path").read_text())
    result = importers.load(file)
    assert any("no pathweaver.json beside the Paths folder: assumed the project is in meters" in w
               for w in result.warnings)
    assert any(w.startswith("y kept as PathWeaver stores it") for w in result.warnings)


def test_a_given_length_unit_overrides_the_project_and_says_so(tmp_path):
    file = project(tmp_path, "Foot", "Barrel Racing Path", real("frc6391-Barrel1.path").read_text())
    result = importers.load(file, length_unit="m")
    assert any("length_unit 'm' given; the project file pathweaver.json declares 'foot'" in w
               for w in result.warnings)


def test_the_interior_option_is_checked():
    poses = [(0, 0, 0), (2, 1, 0.5), (4, 0, 0)]
    with pytest.raises(ValueError, match='interior must be "c2" or "wpilib", got "natural"'):
        tread.Path.quintic(poses, interior="natural")
    with pytest.raises(ValueError, match="tangent_lengths needs interior wpilib"):
        tread.Path.quintic(poses, tangent_lengths=[1, 1, 1])
    with pytest.raises(ValueError, match="not both"):
        tread.Path.quintic(poses, interior="wpilib", tangent_lengths=[1, 1, 1], tangent_scales=[1, 1, 1])
    with pytest.raises(ValueError, match=r"tangent_lengths must be empty or have one entry per waypoint \(3\), got 2"):
        tread.Path.quintic(poses, interior="wpilib", tangent_lengths=[1, 1])
    with pytest.raises(ValueError, match="tangent_length"):
        tread.Path.quintic(poses, interior="wpilib", tangent_lengths=[1, -1, 1])


def test_interior_wpilib_is_wpilibs_spline_from_waypoints():
    from wpimath.geometry import Pose2d, Rotation2d

    poses = [(0.0, 0.0, 0.0), (2.0, 1.0, 0.5), (4.0, 0.0, -0.3), (5.0, 2.0, 1.5)]
    theirs = wpimath_spline.SplineHelper.quinticSplinesFromWaypoints([Pose2d(x, y, Rotation2d(h)) for x, y, h in poses])
    ours = tread.QuinticHermiteSpline.through(poses, interior="wpilib")
    worst = 0.0
    for k, spline in enumerate(theirs):
        for u in np.linspace(0.0, 1.0, 101):
            pose = spline.getPoint(float(u))
            pose = pose[0] if isinstance(pose, tuple) else pose
            mine = ours.evaluate(k, float(u)).position
            worst = max(worst, math.hypot(mine.x - pose.X(), mine.y - pose.Y()))
    assert worst < 1e-12
    # tread's default keeps curvature continuous instead: a different curve.
    c2 = tread.QuinticHermiteSpline.through(poses)
    assert abs(c2.evaluate(0, 0.5).position.y - ours.evaluate(0, 0.5).position.y) > 1e-3


@pytest.mark.parametrize("name, project", [("frc6391-Barrel1", "frc6391-BarrelRacingPath"),
                                           ("frc6391-Bounce2", "frc6391-BouncePath")])
def test_the_real_project_files_place_the_paths_on_their_field(tmp_path, name, project):
    """The team's own pathweaver.json beside the Paths folder: the game's field height is the y offset
    the exported trajectory has, with no .wpilib.json needed."""
    folder = tmp_path / "PathWeaver"
    (folder / "Paths").mkdir(parents=True)
    from conftest import REAL

    (folder / "pathweaver.json").write_bytes((REAL / "pathweaver-projects" / f"{project}.pathweaver.json").read_bytes())
    file = folder / "Paths" / name.split("-", 1)[1]
    file.write_bytes(real(f"{name}.path").read_bytes())
    result = importers.load(file)
    assert result.metadata["y_offset"] == pytest.approx(15 * FT, abs=1e-12)
    assert result.metadata["project"]["gameName"] in ("Barrel Racing Path", "Bounce Path")
    assert not any("assumed" in w for w in result.warnings)
    (path,) = result.build().values()
    trajectory = importers.read_trajectory(real(f"{name}.wpilib.json"))
    assert max_distance(path, zip(trajectory["x"], trajectory["y"])) < 1e-3
