"""The cases tests/python/test_fuzz_python.py runs in a child process (see fuzz_worker.py).

Each returns a small picklable summary; the parent asserts the properties on it (finite
outputs from accepted input) and on the exception the child reports (its type).
"""

from __future__ import annotations

import contextlib
import io
import math
import pathlib
import tempfile

import numpy as np


def _finite(*arrays) -> bool:
    return all(bool(np.all(np.isfinite(np.asarray(a, dtype=np.float64)))) for a in arrays)


def path_builder(builder: str, points: list, kwargs: dict) -> dict:
    import tread

    path = getattr(tread.Path, builder)(points, **kwargs)
    return {"finite": _finite(path.s, path.x, path.y, path.heading, path.curvature, [path.length])}


def curve_evaluate(kind: str, points: list, segment: int, u: float) -> dict:
    import tread

    curve = (tread.CubicBezierChain.from_points(points) if kind == "bezier"
             else tread.QuinticHermiteSpline.through(points))
    d = curve.evaluate(segment, u)
    return {"finite": _finite([d.position.x, d.position.y]), "segments": curve.segment_count()}


def trajectory(poses: list, constraints: dict) -> dict:
    import tread

    path = tread.Path.quintic(poses)
    traj = tread.Trajectory.generate(path, tread.Constraints(**constraints))
    states = traj.sample_many(np.linspace(0.0, traj.duration, 200))
    return {"finite": _finite([traj.duration], *states.values()), "duration": traj.duration}


def route(document) -> dict:
    from tread.route import parse_route

    parsed = parse_route(document, "fuzz.json")
    track_width = parsed.robot_track_width()
    planned = 0
    for spec in parsed.paths:
        path = spec.build()
        if "max_velocity" in spec.constraints and "max_acceleration" in spec.constraints:
            spec.plan(path, track_width)
            planned += 1
    return {"paths": len(parsed.paths), "planned": planned}


def importer(name: str, data: bytes) -> dict:
    from tread import importers

    with tempfile.TemporaryDirectory() as folder:
        file = pathlib.Path(folder) / name
        file.write_bytes(data)
        result = importers.load(file)
        paths = result.build()
    return {"paths": len(paths)}


def cli(args: list[str], files: dict[str, bytes]) -> dict:
    from tread.cli import main

    with tempfile.TemporaryDirectory() as folder:
        for name, data in files.items():
            (pathlib.Path(folder) / name).write_bytes(data)
        argv = [a.replace("{dir}", folder) for a in args]
        err, out = io.StringIO(), io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            status = main(argv)
        left = sorted(p.name for p in pathlib.Path(folder).iterdir())
    return {"status": status, "stderr": err.getvalue()[-3000:], "files": left}


def finite(value: float) -> bool:
    return math.isfinite(value)
