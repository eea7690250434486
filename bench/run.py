"""Run every benchmark in bench/ (each side by side with its peer) and collect their tables.

    .venv/bin/python bench/run.py            # full runs
    .venv/bin/python bench/run.py --quick    # fewer repetitions
    .venv/bin/python bench/run.py path sim   # only bench_path.py and bench_sim.py

Each bench_<topic>.py prints a markdown section; this script prints them all and writes them to
bench/results.md. Absolute times vary between machines and runs: compare the ratios, which are
taken within one run.
"""

from __future__ import annotations

import pathlib
import platform
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    wanted = [a for a in argv if not a.startswith("-")]
    scripts = sorted(HERE.glob("bench_*.py"))
    if wanted:
        scripts = [s for s in scripts if s.stem.removeprefix("bench_") in wanted]
    sections = [f"# tread benchmarks\n\n{time.strftime('%Y-%m-%d')}, Python {platform.python_version()}, "
                f"{platform.machine()}; {'quick' if quick else 'full'} run.\n"]
    failed = []
    for script in scripts:
        print(f"running {script.name} ...", file=sys.stderr)
        args = [sys.executable, str(script)] + (["--quick"] if quick else [])
        result = subprocess.run(args, capture_output=True, text=True)
        if result.returncode != 0:
            failed.append(script.name)
            sections.append(f"## {script.name}: FAILED\n\n```\n{result.stderr[-2000:]}\n```\n")
        else:
            sections.append(result.stdout.strip() + "\n")
    report = "\n".join(sections)
    print(report)
    try:
        from tread.io import atomic_write_text
    except ImportError:
        (HERE / "results.md").write_text(report)
    else:
        atomic_write_text(HERE / "results.md", report)
    if failed:
        print(f"error: failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
