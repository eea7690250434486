"""Trajectory generation with the path, C++ against C++, counted in instructions (callgrind).

    .venv/bin/python bench/bench_trajectory_instructions.py        (also run by make bench)

Runs the binary of bench_cpp_peers.py (tread and WPILib's libwpimath.so in one process) under
valgrind's callgrind on its trajectory row, on the 8 reference paths of tests/data/scenarios.json,
and reports the instructions of everything each library's call runs (inclusive): tread's
Path::quintic + Trajectory::generate against WPILib's TrajectoryGenerator::GenerateTrajectory
(which builds its splines too). Both get the same calls: the row's alternated batches, the same
number of each. Unlike wall time, the count does not move with the machine's load; it does not
see how fast the instructions run (WPILib's pow-heavy spline evaluation runs at a higher rate
than tread's code, so its wall-time ratio differs; bench_cpp_peers.py gives that one).
"""

from __future__ import annotations

import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import bench_cpp_peers  # noqa: E402

FUNCTIONS = {
    "tread Path::quintic": r"tread::Path::quintic\(",
    "tread Trajectory::generate": r"tread::Trajectory::generate\(",
    "WPILib TrajectoryGenerator::GenerateTrajectory": r"frc::TrajectoryGenerator::GenerateTrajectory\(",
}


def inclusive_counts(profile: pathlib.Path) -> dict[str, int]:
    text = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(profile)], capture_output=True, text=True,
                          check=True).stdout
    out: dict[str, int] = {}
    for line in text.splitlines():
        count = line.split(maxsplit=1)[0].replace(",", "") if line.strip() else ""
        if not count.isdigit():
            continue
        for name, pattern in FUNCTIONS.items():
            if re.search(pattern, line):
                out[name] = max(out.get(name, 0), int(count))
    missing = [name for name in FUNCTIONS if name not in out]
    if missing:
        raise SystemExit(f"error: callgrind_annotate shows no {', '.join(missing)}")
    return out


def main(argv: list[str]) -> int:
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        raise SystemExit("error: valgrind is not installed (tools/ensure-system bench installs it)")
    binary = bench_cpp_peers.build()
    with tempfile.TemporaryDirectory() as tmp:
        problems = pathlib.Path(tmp) / "problems.txt"
        problems.write_text(bench_cpp_peers.problems_text(bench_cpp_peers.reference_scenarios(), True))
        profile = pathlib.Path(tmp) / "callgrind.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={profile}", str(binary), str(problems),
                        "1", "trajectory"], capture_output=True, text=True, check=True)
        counts = inclusive_counts(profile)
    tread = counts["tread Path::quintic"] + counts["tread Trajectory::generate"]
    wpilib = counts["WPILib TrajectoryGenerator::GenerateTrajectory"]
    print("## Trajectory generation with the path, C++ against C++, in instructions\n")
    print("callgrind, inclusive instructions over the trajectory row of `bench_cpp_peers.py` (8 reference paths, "
          "the same alternated calls for both libraries). "
          "`python bench/bench_trajectory_instructions.py`\n")
    print("| function | instructions |")
    print("|---|---|")
    for name in FUNCTIONS:
        print(f"| {name} | {counts[name]:,} |")
    print(f"| tread, path and trajectory | {tread:,} |")
    print(f"\nWPILib / tread: {wpilib / tread:.2f}x (above 1: tread runs fewer instructions).")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
