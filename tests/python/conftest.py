import json
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# shared/ sits beside the checkout (../shared) in development and in CI; TREAD_SHARED_DIR
# points elsewhere (a git worktree, say).
SHARED = pathlib.Path(os.environ.get("TREAD_SHARED_DIR", ROOT.parent / "shared"))


@pytest.fixture(scope="session")
def scenarios():
    path = SHARED / "reference" / "scenarios.json"
    if not path.exists():
        pytest.fail(f"reference scenarios not found at {path}")
    return json.loads(path.read_text())
