"""Runs tests/python/property_fuzz.py in a subprocess, so a crash in the bindings fails this test
instead of killing pytest. TREAD_FUZZ_EXAMPLES sets the examples per target (default 25)."""

import os
import pathlib
import subprocess
import sys

import pytest

pytest.importorskip("hypothesis")

SCRIPT = pathlib.Path(__file__).with_name("property_fuzz.py")


def test_every_field_and_constructor_raises_only_value_or_type_error_and_gives_finite_output(tmp_path):
    examples = os.environ.get("TREAD_FUZZ_EXAMPLES", "25")
    # Hypothesis keeps a cache directory: in tmp_path, never in the repository.
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(str(pathlib.Path(p).resolve()) for p in sys.path if p),
               HYPOTHESIS_STORAGE_DIRECTORY=str(tmp_path / "hypothesis"))
    done = subprocess.run([sys.executable, str(SCRIPT), "--examples", examples], capture_output=True, text=True,
                          timeout=1200, env=env, cwd=tmp_path)
    failing = [line for line in done.stdout.splitlines() if not line.startswith("ok  ")]
    assert done.returncode == 0, (f"exit status {done.returncode} (negative: killed by a signal)\n"
                                  + "\n".join(failing[-60:]) + "\n" + done.stderr[-3000:])
