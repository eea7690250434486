"""The ``tread`` command: plan, plot and simulate routes from route files.

Data goes to files or stdout, diagnostics to stderr. Exit status: 0 on success, 1 on bad input
(one ``error: ...`` line naming the file and the field), 2 on usage errors. ``--debug`` shows
tracebacks. A command writes its files together at the end (tread.io.Outputs): a failed command
changes no file. Its work is bounded (the limits below and tread.route's; docs/formats.md).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import re
import sys

from . import __version__

DT_RANGE = (1e-4, 1.0)
"""The range of --dt (plan: the files' sample period; sim: the controller period), s."""
MAX_SAMPLES = 200_000
"""Most samples in one trajectory file (plan) or ticks in one simulation (sim): duration / dt."""
KNOT_SPACING_RANGE = (1e-3, 1e3)
"""The range of import --knot-spacing, m."""
FIELD_HEIGHT_RANGE = (1e-3, 1e3)
"""The range of import --field-height, m."""
FULL_SPEED_RANGE = (1e-3, 100.0)
"""The range of import --full-speed, m/s."""
_SETTLE_TIME = 3.0  # s simulated after the trajectory's end (tread.simulate's default)


class CommandError(Exception):
    """A failure to report as ``error: ...`` with exit status 1."""


def _safe_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_") or "path"


def _note(message: str) -> None:
    print(message, file=sys.stderr)


def _check_range(option: str, value: float | None, bounds: tuple[float, float], unit: str) -> None:
    """CommandError unless value is None or finite and within bounds (inclusive)."""
    lo, hi = bounds
    if value is not None and not (math.isfinite(value) and lo <= value <= hi):
        raise CommandError(f"{option} must be finite and in [{lo:g}, {hi:g}] {unit}, got {value:g}")


def _check_count(where: str, duration: float, dt: float, what: str) -> None:
    """CommandError if duration / dt exceeds MAX_SAMPLES (checked before the work is done)."""
    count = duration / dt
    if not count <= MAX_SAMPLES:
        raise CommandError(f"{where}: {duration:.6g} s at --dt {dt:g} s is {count:.6g} {what}; at most "
                           f"{MAX_SAMPLES} (use a larger --dt)")


def _field_size(option: str, text: str):
    """The tread.FieldSize of a LENGTH,WIDTH option value (meters). Raises CommandError."""
    from . import _core

    parts = text.split(",")
    try:
        length, width = (float(p) for p in parts)
    except ValueError:
        raise CommandError(f"{option} must be LENGTH,WIDTH of the field in meters (e.g. 16.54,8.07), "
                           f"got {text!r}") from None
    try:
        return _core.FieldSize(length, width)
    except ValueError as error:
        raise CommandError(f"{option}: {error}") from None


def _load_route(args, route_file):
    """The route of route_file, on the other alliance's side with --mirror or --flip."""
    from .route import load_route

    route = load_route(route_file)
    if getattr(args, "mirror", None):
        return route.mirrored(_field_size("--mirror", args.mirror))
    if getattr(args, "flip", None):
        return route.flipped(_field_size("--flip", args.flip))
    return route


def _add_symmetry(parser) -> None:
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--mirror", metavar="LENGTH,WIDTH", help="the route on the other alliance's side, mirrored "
                       "about the field's centre line x = LENGTH/2 (field size in meters, origin in a corner)")
    group.add_argument("--flip", metavar="LENGTH,WIDTH", help="the route on the other alliance's side, rotated 180 "
                       "degrees about the field's centre (field size in meters, origin in a corner)")


def _write_route_paths(route_file: pathlib.Path, out: pathlib.Path, fmt: str, only: str | None,
                       plot: bool, outputs, args=None) -> list[pathlib.Path]:
    """Build every path of a route file; stage samples (and a plot) in outputs. Returns the files."""
    from .path_export import path_to_csv, path_to_json

    route = _load_route(args, route_file)
    specs = [route.path(only)] if only else route.paths
    built = {spec.name: spec.build() for spec in specs}  # build all before writing anything
    stem = _safe_name(route_file.stem)
    written = []
    for name, path in built.items():
        target = out / f"{stem}.{_safe_name(name)}.{fmt}"
        text = path_to_csv(path) if fmt == "csv" else path_to_json(path, name)
        written.append(outputs.write_text(target, text))
    if plot:
        from . import plot as plots

        unit = route.raw.get("units", {}).get("length", "m")
        fig = plots.plot_paths(built, title=f"{route_file.name}: paths colored by curvature", length_unit=unit)
        written.append(outputs.save_figure(fig, out / f"{stem}.paths.png", dpi=110))
        plots.close(fig)
    return written


def _write_route_plans(route_file: pathlib.Path, out: pathlib.Path, formats: list[str], only: str | None,
                       dt: float, plot: bool, outputs, args=None) -> tuple[list[pathlib.Path], dict]:
    """Plan every path of a route file; stage trajectory files and a plot per path in outputs."""
    from .trajectory_export import to_csv, to_json, to_wpilib_json

    route = _load_route(args, route_file)
    specs = [route.path(only)] if only else route.paths
    track_width = route.robot_track_width()
    planned = {}
    for spec in specs:  # plan everything before writing anything
        path = spec.build()
        planned[spec.name] = (path, spec.plan(path, track_width))
        _check_count(spec.where, planned[spec.name][1].duration, dt, "samples")
    writers = {"csv": (".csv", lambda tr: to_csv(tr, dt)), "json": (".json", lambda tr: to_json(tr, dt)),
               "wpilib": (".wpilib.json", lambda tr: to_wpilib_json(tr, dt))}
    stem = _safe_name(route_file.stem)
    written = []
    for name, (path, trajectory) in planned.items():
        base = f"{stem}.{_safe_name(name)}"
        for fmt in formats:
            suffix, write = writers[fmt]
            written.append(outputs.write_text(out / f"{base}.trajectory{suffix}", write(trajectory)))
        if plot:
            import numpy as np

            from . import plot as plots

            samples = trajectory.sample_many(np.linspace(0.0, trajectory.duration, 800))
            fig = plots.plot_trajectory(samples, title=f"{route_file.name}: {name} "
                                        f"({trajectory.duration:.3f} s, {path.length:.3f} m)")
            written.append(outputs.save_figure(fig, out / f"{base}.trajectory.png", dpi=100))
            plots.close(fig)
    return written, planned


def _cmd_plan(args) -> int:
    from .io import Outputs

    _check_range("--dt", args.dt, DT_RANGE, "s")
    formats = args.format or ["csv", "json", "wpilib"]
    with Outputs() as outputs:
        _, planned = _write_route_plans(pathlib.Path(args.route), pathlib.Path(args.out), formats,
                                        args.path, args.dt, not args.no_plot, outputs, args)
        written = outputs.commit()
    for name, (path, trajectory) in planned.items():
        _note(f"{name}: {path.length:.3f} m in {trajectory.duration:.3f} s")
    for file in written:
        print(file)
    return 0


class _Progress:
    """A progress bar on stderr (only when stderr is a terminal; otherwise one line per item)."""

    def __init__(self, label: str):
        self.label = label
        self.tty = sys.stderr.isatty()

    def __call__(self, fraction: float) -> None:
        if self.tty:
            filled = int(30 * fraction)
            sys.stderr.write(f"\r{self.label:<28} [{'#' * filled}{'.' * (30 - filled)}] {100 * fraction:5.1f}%")
            sys.stderr.flush()

    def finish(self, text: str) -> None:
        if self.tty:
            sys.stderr.write("\r\033[K")
        _note(f"{self.label}: {text}")


def _figures(summary: dict) -> str:
    return (f"RMS cross-track {100 * summary['rms_cross_track_error']:.2f} cm, max "
            f"{100 * summary['max_cross_track_error']:.2f} cm, final {100 * summary['final_position_error']:.2f} cm "
            f"/ {summary['final_heading_error'] * 57.29578:.2f} deg, finish {summary['finish_time']:.2f} s "
            f"({summary['finish_excess']:+.2f} s vs plan)")


def marker_firings(markers, telemetry) -> list[tuple[str, float, float, float]]:
    """(name, time s, progress m, planned time s) of each marker as the core's schedule fires it
    over a simulation's ticks (progress: the closest point's arc length). The rest fire at the
    last tick when the run finished (done) but stopped short of them."""
    markers.reset()
    times, progress, done = telemetry["time"], telemetry["closest_s"], telemetry["done"]
    fired = []
    for k in range(len(times)):
        t, s = float(times[k]), float(progress[k])
        indices = markers.update(s, t)
        if k == len(times) - 1 and done[k]:
            indices = indices + markers.finish()
        fired += [(markers.name(i), t, s, markers.resolved(i).time) for i in indices]
    return fired


def _simulate_route(route_file: pathlib.Path, out: pathlib.Path, only: str | None, dt: float,
                    plot: bool, outputs, args=None) -> tuple[list[pathlib.Path], dict]:
    """Plan and simulate every path of a route with its robot; stage telemetry CSVs and plots."""
    from .simulate import simulate, telemetry_to_csv

    route = _load_route(args, route_file)
    robot = route.robot()
    specs = [route.path(only)] if only else route.paths
    planned = []
    for spec in specs:  # plan everything before simulating or writing anything
        path = spec.build()
        trajectory = spec.plan(path, robot.track_width)
        planned.append((spec, path, trajectory, spec.marker_schedule(trajectory)))
        _check_count(spec.where, trajectory.duration + _SETTLE_TIME, dt, "ticks")
    stem = _safe_name(route_file.stem)
    written, summaries = [], {}
    for spec, path, trajectory, markers in planned:
        progress = _Progress(f"{route_file.stem}: {spec.name}"[:60])
        result = simulate(trajectory, robot, None, dt, path=path, progress=progress, settle_time=_SETTLE_TIME)
        progress.finish(_figures(result.summary))
        fired = marker_firings(markers, result.telemetry)
        for name, t, s, planned_t in fired:
            _note(f"  marker {name!r} fired at {t:.2f} s (s = {s:.3f} m; planned {planned_t:.2f} s)")
        summaries[spec.name] = {**result.summary, "markers": fired}
        base = out / f"{stem}.{_safe_name(spec.name)}"
        written.append(outputs.write_text(f"{base}.telemetry.csv", telemetry_to_csv(result.telemetry)))
        if plot:
            from . import plot as plots

            fig = plots.plot_simulation(path, result.telemetry, title=f"{route_file.name}: {spec.name}: "
                                        f"RMS cross-track {100 * result.summary['rms_cross_track_error']:.2f} cm",
                                        markers=fired)
            written.append(outputs.save_figure(fig, f"{base}.sim.png", dpi=100))
            plots.close(fig)
    return written, summaries


def _cmd_sim(args) -> int:
    from .io import Outputs

    _check_range("--dt", args.dt, DT_RANGE, "s")
    with Outputs() as outputs:
        _simulate_route(pathlib.Path(args.route), pathlib.Path(args.out), args.path, args.dt,
                        not args.no_plot, outputs, args)
        written = outputs.commit()
    for file in written:
        print(file)
    return 0


def _cmd_path(args) -> int:
    from .io import Outputs

    with Outputs() as outputs:
        _write_route_paths(pathlib.Path(args.route), pathlib.Path(args.out), args.format, args.path,
                           not args.no_plot, outputs, args)
        written = outputs.commit()
    for file in written:
        print(file)
    return 0


def _cmd_demo(args) -> int:
    """The whole chain on the built-in routes: paths, plans, simulations, plots, figures."""
    from .io import Outputs
    from .route import builtin_routes

    out = pathlib.Path(args.out)
    rows = []
    with Outputs() as outputs:
        for name, file in builtin_routes().items():
            _write_route_paths(file, out, "csv", None, True, outputs)
            _write_route_plans(file, out, ["csv"], None, 0.01, True, outputs)
            _, summaries = _simulate_route(file, out, None, 0.01, True, outputs)
            rows += [(name, path, s) for path, s in summaries.items()]
        outputs.commit()
    print("| route | path | plan (s) | finish (s) | RMS cross-track (cm) | max (cm) | final (cm) |")
    print("|---|---|---|---|---|---|---|")
    for route, path, s in rows:
        print(f"| {route} | {path} | {s['duration']:.2f} | {s['finish_time']:.2f} | "
              f"{100 * s['rms_cross_track_error']:.2f} | {100 * s['max_cross_track_error']:.2f} | "
              f"{100 * s['final_position_error']:.2f} |")
    print(f"\nplots, trajectories and telemetry: {out.resolve()}")
    return 0


def _cmd_import(args) -> int:
    from .importers import import_command

    _check_range("--knot-spacing", args.knot_spacing, KNOT_SPACING_RANGE, "m")
    _check_range("--field-height", args.field_height, FIELD_HEIGHT_RANGE, "m")
    _check_range("--full-speed", args.full_speed, FULL_SPEED_RANGE, "m/s")
    text = import_command(args.file, args.out, field_height=args.field_height,
                          length_unit=args.length_unit, knot_spacing=args.knot_spacing,
                          full_speed=args.full_speed)
    if args.out:
        print(args.out)
    else:
        sys.stdout.write(text)
    return 0


def _cmd_export(args) -> int:
    """Write the route as a C++ header and/or LemLib text, atomically, after checking it."""
    from .cpp_export import export_cpp, identifier
    from .io import Outputs
    from .lemlib_export import export_lemlib

    if not args.cpp and not args.jerryio:
        raise CommandError("--cpp FILE.hpp or --jerryio FILE.txt must be given (the format to export)")
    route_file = pathlib.Path(args.route)
    route = _load_route(args, route_file)
    texts = {}  # everything is made before anything is written
    if args.cpp:
        texts[args.cpp] = export_cpp(route, args.namespace or identifier(route_file.stem))
    if args.jerryio:
        texts[args.jerryio] = export_lemlib(route, args.path)
    with Outputs() as outputs:
        for target, text in texts.items():
            outputs.write_text(target, text)
        written = outputs.commit()
    for file in written:
        print(file)
    return 0


def _cmd_edit(args) -> int:
    try:
        from .editor import serve
    except ImportError as error:
        raise CommandError(f"tread edit needs starlette and uvicorn ({error.name} is missing): "
                           "pip install starlette uvicorn") from None
    if args.port is not None and not 0 <= args.port <= 65535:
        raise CommandError(f"--port must be in [0, 65535], got {args.port}")
    try:
        serve(args.route, port=args.port or 0, open_browser=not args.no_browser)
    except KeyboardInterrupt:
        pass
    return 0


def _cmd_schema(args) -> int:
    import json

    from .route import schema

    print(json.dumps(schema(), indent=2))
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="tread", description="Plan, simulate and plot robot motion.")
    parser.add_argument("--version", action="version", version=f"tread {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    path = commands.add_parser("path", help="build a route file's paths; write samples and a curvature plot")
    path.add_argument("route", help="route file (JSON, see docs/formats.md)")
    path.add_argument("--out", default="tread-out", help="output folder (default: tread-out)")
    path.add_argument("--format", choices=("csv", "json"), default="csv", help="sample file format")
    path.add_argument("--path", help="only the path with this name")
    path.add_argument("--no-plot", action="store_true", help="skip the PNG")
    _add_symmetry(path)
    path.set_defaults(run=_cmd_path)

    plan = commands.add_parser("plan", help="plan a route file's time-optimal trajectories; write them and plots")
    plan.add_argument("route", help="route file with a constraints section (docs/formats.md)")
    plan.add_argument("--out", default="tread-out", help="output folder (default: tread-out)")
    plan.add_argument("--format", action="append", choices=("csv", "json", "wpilib"),
                      help="trajectory file format; repeat for several (default: all three)")
    plan.add_argument("--dt", type=float, default=0.01, help="sample period of the files, s, 1e-4 to 1 (default 0.01)")
    plan.add_argument("--path", help="only the path with this name")
    plan.add_argument("--no-plot", action="store_true", help="skip the PNGs")
    _add_symmetry(plan)
    plan.set_defaults(run=_cmd_plan)

    sim = commands.add_parser("sim", help="plan and simulate a route file with its robot; write telemetry and plots")
    sim.add_argument("route", help="route file with constraints (and optionally a robot section)")
    sim.add_argument("--out", default="tread-out", help="output folder (default: tread-out)")
    sim.add_argument("--dt", type=float, default=0.01, help="controller period, s, 1e-4 to 1 (default 0.01)")
    sim.add_argument("--path", help="only the path with this name")
    sim.add_argument("--no-plot", action="store_true", help="skip the PNGs")
    _add_symmetry(sim)
    sim.set_defaults(run=_cmd_sim)

    demo = commands.add_parser("demo", help="plan, simulate and plot the built-in routes; print tracking figures")
    demo.add_argument("--out", default="tread-demo", help="output folder (default: tread-demo)")
    demo.set_defaults(run=_cmd_demo)

    imp = commands.add_parser("import", help="convert a PathPlanner, path.jerryio, Choreo or PathWeaver file "
                              "to a route file")
    imp.add_argument("file", help="the other tool's path file (format detected from its content)")
    imp.add_argument("--out", help="route file to write (atomically); default: stdout")
    imp.add_argument("--field-height", type=float,
                     help="PathWeaver: field height (m, 0.001 to 1000) added to y (default: from pathweaver.json's game)")
    imp.add_argument("--length-unit", choices=("m", "ft", "in", "cm"), default=None,
                     help="PathWeaver: its length unit (default: pathweaver.json's lengthUnit, else m)")
    imp.add_argument("--full-speed", type=float,
                     help="path.jerryio: m/s at the file's top speed (127, or 600 for v0.1; 0.001 to 100): "
                     "speeds become limits")
    imp.add_argument("--knot-spacing", type=float, help="Choreo: add trajectory samples as knots every this many m "
                     "(0.001 to 1000)")
    imp.set_defaults(run=_cmd_import)

    export = commands.add_parser("export", help="write a route as a C++ header of constant data for the robot, "
                                 "or a path as LemLib / path.jerryio text")
    export.add_argument("route", help="route file (JSON, see docs/formats.md)")
    export.add_argument("--cpp", metavar="FILE.hpp", help="the header to write (atomically; nothing if the route is invalid)")
    export.add_argument("--namespace", help="C++ namespace of the data (default: from the route file's name)")
    export.add_argument("--jerryio", metavar="FILE.txt", help="LemLib path text of one bezier path (atomically)")
    export.add_argument("--path", help="--jerryio: the path to write (default: the route's only path)")
    _add_symmetry(export)
    export.set_defaults(run=_cmd_export)

    edit = commands.add_parser("edit", help="edit a route in the browser: live plan, simulate, save, import")
    edit.add_argument("route", nargs="?", help="route file to open (default: a new route.json in this folder)")
    edit.add_argument("--port", type=int, help="port on 127.0.0.1 (default: a free one)")
    edit.add_argument("--no-browser", action="store_true", help="print the URL without opening a browser")
    edit.set_defaults(run=_cmd_edit)

    schema = commands.add_parser("schema", help="print the route file JSON Schema")
    schema.set_defaults(run=_cmd_schema)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command with argv (default: sys.argv[1:]); return the exit status."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:  # argparse: --help/--version exit 0, usage errors exit 2
        return int(exit_.code or 0)
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    try:
        return args.run(args)
    except Exception as error:  # noqa: BLE001 -- every failure is one line unless --debug
        if args.debug:
            raise
        print(f"error: {_describe_error(error, args)}", file=sys.stderr)
        return 1


def _describe_error(error: Exception, args) -> str:
    """One line for an error: the message of an expected one (it names the file and field), or
    the kind of an unexpected one with the input it came from."""
    from .route import _one_line

    source = getattr(args, "route", None) or getattr(args, "file", None)
    if isinstance(error, (ValueError, KeyError, CommandError)):
        message = str(error.args[0]) if isinstance(error, KeyError) and error.args else str(error)
        if source and str(source) not in message and not message.startswith("--"):
            message = f"{source}: {message}"  # a message from deeper down that does not say where
    elif isinstance(error, OSError):
        name = error.filename if error.filename is not None else ""
        message = f"{name}: {error.strerror or error}" if name else str(error)
    else:
        kind = "out of memory" if isinstance(error, MemoryError) else type(error).__name__
        message = (f"{source or 'tread ' + args.command}: {kind}: {error} (an internal error; --debug shows "
                   "the traceback)")
    return _one_line(message, 500)


if __name__ == "__main__":
    sys.exit(main())
