"""Instructions per tick of the C++ per-tick objects, counted by callgrind (make bench runs it).

    .venv/bin/python bench/bench_ticks.py [--quick]

Builds bench/ticks (a small CMake project: the library from this checkout and the
bench/bench_*_tick.cpp programs) into build/bench-ticks, then runs bench_follower_tick under
`valgrind --tool=callgrind --instr-atstart=no`: only the tick loop is instrumented, so the
instructions collected divided by the ticks is the exact cost of one Follower::update (odometry,
pursuit, wheel loops, telemetry), independent of the machine's load. Normal ticks (the robot on
the path: the windowed closest-point search) and recovery ticks (0.4 m beside it, beyond
recovery_distance: the bounded recovery window is searched as well, every tick) on a
2,000-sample and a 100,000-sample path. "The tick's cost does not depend on the path's length"
holds when the ratio is 1.00. Also prints bench_pid_tick's wall-clock table (best of 7).
Prints a markdown section.
"""

from __future__ import annotations

import os
import pathlib
import re
import shutil
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
BUILD = ROOT / "build" / "bench-ticks"


def build() -> None:
    env = dict(os.environ)
    if shutil.which("ccache"):
        env.setdefault("CMAKE_CXX_COMPILER_LAUNCHER", "ccache")
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    subprocess.run(["cmake", "-S", str(HERE / "ticks"), "-B", str(BUILD), *generator,
                    "-DCMAKE_BUILD_TYPE=Release"], check=True, capture_output=True, env=env)
    subprocess.run(["cmake", "--build", str(BUILD), "-j", "2"], check=True, capture_output=True,
                   env=env)


def instructions(program: pathlib.Path, *args: str) -> tuple[int, str]:
    """Instructions callgrind collected (the instrumented part only) and the program's output."""
    result = subprocess.run(["valgrind", "--tool=callgrind", "--instr-atstart=no",
                             "--callgrind-out-file=/dev/null", str(program), *args],
                            check=True, capture_output=True, text=True)
    match = re.search(r"Collected\s*:\s*(\d+)", result.stderr)
    if not match:
        raise RuntimeError(f"no callgrind total in: {result.stderr[-500:]}")
    return int(match.group(1)), result.stdout.strip()


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    if not shutil.which("valgrind"):
        print("error: valgrind not found (tools/ensure-system bench installs it)", file=sys.stderr)
        return 1
    build()
    follower = BUILD / "tick_bench_follower_tick"
    ticks = 100 if quick else 300
    rows = {}
    for mode in ("normal", "recovery"):
        for samples in (2000, 100000):
            count, out = instructions(follower, str(samples), str(ticks), mode)
            recovery_ticks = int(out.split()[1])
            expected = ticks if mode == "recovery" else 0
            if recovery_ticks != expected:
                raise RuntimeError(f"{mode} run on {samples} samples had {recovery_ticks} "
                                   f"recovery ticks of {ticks}, expected {expected}")
            rows[mode, samples] = count / ticks
    lines = [
        "## C++ per-tick cost (bench_ticks.py)",
        "",
        f"Instructions per `Follower::update` counted by callgrind over {ticks} ticks (only those "
        "ticks instrumented, after 1.5 m of driving), on straight paths sampled every 5 mm, the robot driving 1 m/s. "
        "Recovery: 0.4 m beside the path, so every tick searches the bounded recovery window "
        "(1 m either side of the progress) as well as the 0.5 m forward window.",
        "",
        "| tick | 2,000-sample path (10 m) | 100,000-sample path (500 m) | ratio |",
        "|---|---|---|---|",
    ]
    for mode in ("normal", "recovery"):
        short, long = rows[mode, 2000], rows[mode, 100000]
        lines.append(f"| {mode} | {short:,.0f} | {long:,.0f} | {long / short:.2f} |")
    lines.append("")
    pid = subprocess.run([str(BUILD / "tick_bench_pid_tick")], check=True, capture_output=True,
                         text=True).stdout
    table = [line for line in pid.splitlines() if line.startswith("|")]
    lines += ["`Pid::update` in C++, wall clock, best of 7 runs of 200,000 ticks "
              "(bench_pid_tick.cpp; varies with the machine's load):", ""] + table
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
