"""The ``tread`` command on bad data: one line naming the file and the field, exit status 1, no
traceback (only with --debug), bounded time and memory, and no file changed by a failed command.

Each case runs the command in a subprocess under a memory cap and a time limit, so a crash, a
runaway allocation or a hang fails the test instead of the machine.
"""

import json
import os
import resource
import subprocess
import sys

import pytest
from conftest import REAL

QUINTIC = {"name": "a", "builder": "quintic", "waypoints": [[0, 0, 0], [2, 1, 0]]}
LIMITS = {"max_velocity": 2.0, "max_acceleration": 2.0, "track_width": 0.5, "max_wheel_speed": 2.5}
MEMORY_CAP = 3 * 2**30  # bytes of address space for one command


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def tread(*args, timeout=60, cwd=None):
    """Run ``tread ARGS`` in a subprocess; (exit status, stdout, stderr)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    done = subprocess.run([sys.executable, "-c", "import sys; from tread.cli import main; sys.exit(main())", *args],
                          capture_output=True, text=True, timeout=timeout, env=env, cwd=cwd,
                          preexec_fn=_limit_memory)
    return done.returncode, done.stdout, done.stderr


def route_text(paths, **extra):
    return json.dumps({"format": "tread-route", "version": 1, "paths": paths, **extra})


def write(tmp_path, text, name="r.json"):
    file = tmp_path / name
    file.write_bytes(text if isinstance(text, bytes) else text.encode())
    return file


def assert_one_line_error(status, err, *names):
    """exit 1, a single 'error: ...' line that names each of names, and no traceback."""
    assert status == 1, err
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err[:2000]
    assert len(lines[0]) < 600, f"{len(lines[0])} characters"
    for name in names:
        assert name in lines[0], (name, lines[0])
    return lines[0]


# --- tracebacks on bad data ----------------------------------------------------------------------

def test_a_400_digit_integer_is_an_error_naming_file_and_field(tmp_path):
    # was: OverflowError (int too large to convert to float) with a traceback
    text = route_text([QUINTIC]).replace("[2, 1, 0]", "[2, 1" + "0" * 400 + ", 0]")
    status, _, err = tread("path", str(write(tmp_path, text)), "--out", str(tmp_path / "out"))
    assert_one_line_error(status, err, "r.json", "paths[0]", "waypoints[1][1]")


def test_an_integer_over_4300_digits_names_the_file_and_field(tmp_path):
    # was: "error: Exceeds the limit (4300 digits) for integer string conversion ..." naming nothing
    text = route_text([QUINTIC]).replace("[2, 1, 0]", "[2, 1" + "0" * 5000 + ", 0]")
    status, _, err = tread("path", str(write(tmp_path, text)), "--out", str(tmp_path / "out"))
    line = assert_one_line_error(status, err, "r.json", "paths[0]", "waypoints[1][1]", "finite")
    assert "Exceeds the limit" not in line


def test_json_nested_2000_deep_is_an_error_not_a_recursion_error(tmp_path):
    # was: RecursionError with a traceback
    text = route_text([QUINTIC]).replace('"version": 1', '"version": 1, "description": '
                                         + "[" * 2000 + "]" * 2000)
    status, _, err = tread("path", str(write(tmp_path, text)), "--out", str(tmp_path / "out"))
    line = assert_one_line_error(status, err, "r.json")
    assert "nested" in line


def test_a_wrong_type_in_the_follower_section_names_the_field(tmp_path):
    # was: TypeError from the bindings with a traceback
    robot = {"follower": {"along_track_gain": "far"}}
    text = route_text([QUINTIC], constraints=LIMITS, robot=robot)
    status, _, err = tread("sim", str(write(tmp_path, text)), "--out", str(tmp_path / "out"), "--no-plot")
    assert_one_line_error(status, err, "r.json", "robot", "follower")


def test_an_unknown_follower_field_names_the_field(tmp_path):
    robot = {"follower": {"no_such_gain": 1.0}}
    text = route_text([QUINTIC], constraints=LIMITS, robot=robot)
    status, _, err = tread("sim", str(write(tmp_path, text)), "--out", str(tmp_path / "out"), "--no-plot")
    assert_one_line_error(status, err, "r.json", "robot", "follower", "no_such_gain")


def test_an_infinite_wheel_gain_names_the_file_and_the_robot_section(tmp_path):
    # was: "error: wheel_pid.kp must be finite ..." without the file or the section
    robot = {"wheel_pid": {"kp": 1e400}}
    text = route_text([QUINTIC], constraints=LIMITS, robot=robot)
    status, _, err = tread("sim", str(write(tmp_path, text)), "--out", str(tmp_path / "out"), "--no-plot")
    assert_one_line_error(status, err, "r.json", "robot", "wheel_pid.kp")


def test_a_non_utf8_route_file_names_the_file_and_the_byte(tmp_path):
    # was: "error: 'utf-8' codec can't decode byte 0xff in position 0 ..." naming no file
    file = write(tmp_path, b"\xff\xfe" + route_text([QUINTIC]).encode("utf-16-le"))
    status, _, err = tread("path", str(file), "--out", str(tmp_path / "out"))
    line = assert_one_line_error(status, err, "r.json", "UTF-8", "byte 0")
    assert "codec" not in line


def test_a_megabyte_value_is_not_echoed_in_full(tmp_path):
    text = route_text([dict(QUINTIC, builder="x" * 1_000_000)])
    status, _, err = tread("path", str(write(tmp_path, text)), "--out", str(tmp_path / "out"))
    line = assert_one_line_error(status, err, "r.json", "paths[0].builder")
    assert "characters" in line  # says how long the cut value was


def test_a_megabyte_path_name_is_not_echoed_in_full(tmp_path):
    text = route_text([dict(QUINTIC, name="n" * 1_000_000, waypoints=[[0, 0, 0], [0, 0, 0]])])
    status, _, err = tread("path", str(write(tmp_path, text)), "--out", str(tmp_path / "out"))
    assert_one_line_error(status, err, "r.json", "paths[0]")


def test_a_missing_path_name_is_one_line(tmp_path):
    status, _, err = tread("path", str(write(tmp_path, route_text([QUINTIC]))), "--path", "zz" * 30_000,
                           "--out", str(tmp_path / "out"))
    assert_one_line_error(status, err, "r.json", "no path named")


def test_debug_shows_the_traceback_of_a_data_error(tmp_path):
    text = route_text([QUINTIC]).replace("[2, 1, 0]", "[2, 1" + "0" * 400 + ", 0]")
    status, _, err = tread("--debug", "path", str(write(tmp_path, text)), "--out", str(tmp_path / "out"))
    assert status != 0 and "Traceback" in err


# --- bounded work ----------------------------------------------------------------------------------

@pytest.mark.parametrize("command", ["plan", "sim"])
@pytest.mark.parametrize("dt", ["1e-9", "1e-300", "0", "-1", "nan", "inf", "1e10"])
def test_a_dt_outside_its_range_fails_fast_naming_the_option(tmp_path, command, dt):
    # was: MemoryError (plan --dt 1e-9), "Maximum allowed size exceeded" (plan --dt 1e-300)
    route = write(tmp_path, route_text([QUINTIC], constraints=LIMITS))
    status, _, err = tread(command, str(route), "--out", str(tmp_path / "out"), "--no-plot", f"--dt={dt}",
                           timeout=30)
    assert_one_line_error(status, err, "--dt")
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").iterdir())


def test_import_with_a_tiny_knot_spacing_fails_fast(tmp_path):
    # was: never finishes
    source = REAL / "choreo" / "kop-kitbot-kop.traj"
    status, _, err = tread("import", str(source), "--knot-spacing", "1e-9", timeout=30)
    assert_one_line_error(status, err, "--knot-spacing")


def test_a_100000_waypoint_path_fails_fast_naming_the_limit(tmp_path):
    # was: 282 s and 8.4 GB in tread plan
    waypoints = [[0.01 * i, 0.0, 0.0] for i in range(100_000)]
    route = write(tmp_path, route_text([dict(QUINTIC, waypoints=waypoints)], constraints=LIMITS))
    status, _, err = tread("plan", str(route), "--out", str(tmp_path / "out"), "--no-plot", timeout=30)
    line = assert_one_line_error(status, err, "r.json", "paths[0]", "waypoints")
    assert "100000" in line and "at most" in line


def test_100000_paths_fail_fast_naming_the_limit(tmp_path):
    # was: 63 s of schema validation
    paths = [dict(QUINTIC, name=f"p{i}") for i in range(100_000)]
    route = write(tmp_path, route_text(paths, constraints=LIMITS))
    status, _, err = tread("path", str(route), "--out", str(tmp_path / "out"), "--no-plot", timeout=30)
    line = assert_one_line_error(status, err, "r.json", "paths")
    assert "100000" in line and "at most" in line


def test_a_file_over_the_size_limit_fails_before_parsing(tmp_path):
    route = write(tmp_path, route_text([QUINTIC], description="d" * (9 * 2**20)))
    status, _, err = tread("path", str(route), "--out", str(tmp_path / "out"), timeout=30)
    assert_one_line_error(status, err, "r.json", "bytes")


# --- a failed command changes no file ----------------------------------------------------------------

def test_failed_sim_keeps_the_existing_telemetry(tmp_path):
    # was: tread sim --dt 1e10 replaced r.a.telemetry.csv, then failed
    out = tmp_path / "out"
    out.mkdir()
    good, bad = dict(QUINTIC), dict(QUINTIC, name="b", waypoints=[[0, 0, 0], [0, 0, 0]])
    route = write(tmp_path, route_text([good, bad], constraints=LIMITS))
    (out / "r.a.telemetry.csv").write_text("old")
    status, _, err = tread("sim", str(route), "--out", str(out), "--no-plot")
    assert_one_line_error(status, err, "r.json", "paths[1]")
    assert (out / "r.a.telemetry.csv").read_text() == "old"
    assert sorted(p.name for p in out.iterdir()) == ["r.a.telemetry.csv"]


def test_failed_sim_with_a_huge_dt_keeps_the_existing_telemetry(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "r.a.telemetry.csv").write_text("old")
    route = write(tmp_path, route_text([QUINTIC], constraints=LIMITS))
    status, _, err = tread("sim", str(route), "--out", str(out), "--dt", "1e10")
    assert_one_line_error(status, err, "--dt")
    assert (out / "r.a.telemetry.csv").read_text() == "old"
    assert sorted(p.name for p in out.iterdir()) == ["r.a.telemetry.csv"]


def test_failed_plan_after_some_files_changes_none(tmp_path):
    """The second path's plan fails: the first path's trajectory files are not written either."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "r.a.trajectory.csv").write_text("old")
    bad = dict(QUINTIC, name="b", constraints={"end_velocity": 50.0})
    route = write(tmp_path, route_text([QUINTIC, bad], constraints=LIMITS))
    status, _, err = tread("plan", str(route), "--out", str(out))
    assert_one_line_error(status, err, "r.json", "paths[1]", "end_velocity")
    assert sorted(p.name for p in out.iterdir()) == ["r.a.trajectory.csv"]
    assert (out / "r.a.trajectory.csv").read_text() == "old"


# --- file modes ------------------------------------------------------------------------------------

def test_outputs_follow_the_umask_and_keep_an_existing_mode(tmp_path):
    # was: every output 0600 (mkstemp's mode)
    out = tmp_path / "out"
    out.mkdir()
    kept = out / "r.a.csv"
    kept.write_text("old")
    kept.chmod(0o640)
    route = write(tmp_path, route_text([QUINTIC]))
    old_umask = os.umask(0o022)
    try:
        status, _, err = tread("path", str(route), "--out", str(out))
    finally:
        os.umask(old_umask)
    assert status == 0, err
    assert kept.read_text() != "old"
    assert (kept.stat().st_mode & 0o777) == 0o640
    assert ((out / "r.paths.png").stat().st_mode & 0o777) == 0o644


@pytest.mark.parametrize("kind", [AttributeError, IndexError, TypeError, RecursionError, MemoryError, ValueError])
def test_any_failure_is_one_line_naming_the_file(tmp_path, monkeypatch, capsys, kind):
    """A failure from deep inside (a bug, a binding's TypeError, a bare ValueError) is still one
    line that names the input file, exit 1; --debug shows its traceback."""
    from tread import route as route_module
    from tread.cli import main

    def broken(self):
        raise kind("boom")

    monkeypatch.setattr(route_module.PathSpec, "build", broken)
    file = write(tmp_path, route_text([QUINTIC]))
    status = main(["path", str(file), "--out", str(tmp_path / "out")])
    assert_one_line_error(status, capsys.readouterr().err, "r.json", "boom")
    with pytest.raises(kind):
        main(["--debug", "path", str(file), "--out", str(tmp_path / "out")])
    assert not (tmp_path / "out").exists()


def test_a_plan_over_the_sample_limit_fails_before_sampling(tmp_path):
    """A long path at a fine --dt: the sample count is checked before any file is made."""
    from tread.cli import MAX_SAMPLES

    waypoints = [[0, 0, 0], [500, 0, 0]]  # 500 m at 2 m/s: about 250 s
    route = write(tmp_path, route_text([dict(QUINTIC, waypoints=waypoints)], constraints=LIMITS))
    status, _, err = tread("plan", str(route), "--out", str(tmp_path / "out"), "--dt", "0.001", timeout=60)
    line = assert_one_line_error(status, err, "r.json", "paths[0]", "--dt", str(MAX_SAMPLES))
    assert "samples" in line and not (tmp_path / "out").exists()
