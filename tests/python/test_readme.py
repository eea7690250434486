"""Every Python block of the README runs as written (with the installed package)."""

import pathlib
import re
import shutil

import pytest

from conftest import REAL, ROOT

BLOCKS = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)


def test_readme_has_python_examples():
    assert len(BLOCKS) >= 8


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_block_runs(index, tmp_path, monkeypatch):
    # The importer example names files a user would have; give it real ones.
    real = REAL
    shutil.copy(real / "jerryio" / "75409A-Automs.tarball.txt", tmp_path / "skills.txt")
    shutil.copy(real / "choreo" / "ddocc-collect1.traj", tmp_path / "auto.traj")
    monkeypatch.chdir(tmp_path)
    exec(compile(BLOCKS[index], f"README.md block {index}", "exec"), {"__name__": "__readme__"})
