"""Every Python block of docs/routines.md runs as written."""

import re

import pytest

from conftest import ROOT

BLOCKS = re.findall(r"```python\n(.*?)```", (ROOT / "docs" / "routines.md").read_text(), flags=re.S)


def test_routines_guide_has_python_examples():
    assert len(BLOCKS) >= 3


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_routines_block_runs(index):
    exec(compile(BLOCKS[index], f"docs/routines.md block {index}", "exec"), {"__name__": "__docs__"})
