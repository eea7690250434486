"""The repository stands alone: no code, test, benchmark or doc reads a folder beside the checkout
or an absolute path of a developer's machine. CI also runs `make test` in a fresh clone with
nothing beside it (.ci/run); this test names the offending line before that run fails."""

import re

from conftest import DATA, ROOT

# Split so that this file does not match itself.
OUTSIDE = re.compile("|".join([r"\.\./" + "shared", "shared/" + "reference", "TREAD_" + "SHARED", "/" + r"work/"]))
TEXT = {".py", ".cpp", ".hpp", ".h", ".cmake", ".txt", ".md", ".toml", ".json", ".sh", ".ts", ".yml", ""}


def tracked_files():
    skip = {".git", ".venv", "build", "node_modules", "__pycache__", ".pytest_cache"}
    for path in ROOT.rglob("*"):
        parts = set(path.relative_to(ROOT).parts)
        if parts & skip or not path.is_file() or path.suffix not in TEXT:
            continue
        if DATA in path.parents:
            continue  # the data's own README describes where it was copied from
        yield path


def test_nothing_reads_outside_the_repository():
    offending = []
    for path in tracked_files():
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line):
                offending.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()}")
    assert offending == []


def test_the_data_the_tests_read_is_in_the_repository():
    assert (DATA / "scenarios.json").is_file()
    assert (DATA / "real" / "SOURCES.md").is_file()
    for tool in ("choreo", "jerryio", "pathplanner", "pathweaver"):
        assert any((DATA / "real" / tool).iterdir()), tool
