import pytest

from tread.io import atomic_write_text


def test_atomic_write_creates_and_replaces(tmp_path):
    target = tmp_path / "sub" / "out.txt"
    atomic_write_text(target, "one")
    atomic_write_text(target, "two")
    assert target.read_text() == "two"
    assert [p.name for p in target.parent.iterdir()] == ["out.txt"]


def test_failed_write_leaves_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"
    target.write_text("old")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr("tread.io.os.replace", broken_replace)
    with pytest.raises(OSError):
        atomic_write_text(target, "new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


# --- Outputs: the files of one command, committed together ----------------------------------------

from tread.io import Outputs  # noqa: E402


def test_outputs_write_nothing_until_commit(tmp_path):
    with Outputs() as outputs:
        outputs.write_text(tmp_path / "a.txt", "a")
        outputs.write_text(tmp_path / "b.txt", "b")
        assert sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith(".")) == []
        assert outputs.commit() == [tmp_path / "a.txt", tmp_path / "b.txt"]
    assert (tmp_path / "a.txt").read_text() == "a" and (tmp_path / "b.txt").read_text() == "b"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.txt"]


def test_outputs_left_without_commit_write_nothing_and_remove_new_folders(tmp_path):
    (tmp_path / "a.txt").write_text("old")
    with pytest.raises(RuntimeError):
        with Outputs() as outputs:
            outputs.write_text(tmp_path / "a.txt", "new")
            outputs.write_text(tmp_path / "new" / "deeper" / "b.txt", "b")
            raise RuntimeError("a later step failed")
    assert (tmp_path / "a.txt").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_a_commit_that_fails_part_way_puts_back_what_it_replaced(tmp_path, monkeypatch):
    import os

    (tmp_path / "a.txt").write_text("old a")
    real_replace = os.replace
    calls = []

    def replace_then_fail(src, dst):
        calls.append(dst)
        if len(calls) == 2:  # the second file's rename fails (disk full, a folder in the way ...)
            raise OSError("disk full")
        real_replace(src, dst)

    monkeypatch.setattr("tread.io.os.replace", replace_then_fail)
    with Outputs() as outputs:
        outputs.write_text(tmp_path / "a.txt", "new a")
        outputs.write_text(tmp_path / "b.txt", "new b")
        monkeypatch.setattr("tread.io.os.replace", replace_then_fail)
        with pytest.raises(OSError):
            outputs.commit()
    monkeypatch.setattr("tread.io.os.replace", real_replace)
    assert (tmp_path / "a.txt").read_text() == "old a"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_staging_a_target_twice_keeps_the_last(tmp_path):
    with Outputs() as outputs:
        outputs.write_text(tmp_path / "a.txt", "first")
        outputs.write_text(tmp_path / "a.txt", "second")
        outputs.commit()
    assert (tmp_path / "a.txt").read_text() == "second"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_a_new_file_follows_the_umask(tmp_path, umask, mode):
    import os

    old = os.umask(umask)
    try:
        atomic_write_text(tmp_path / "a.txt", "x")
    finally:
        os.umask(old)
    assert ((tmp_path / "a.txt").stat().st_mode & 0o777) == mode


def test_a_replaced_file_keeps_its_mode(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("old")
    target.chmod(0o640)
    atomic_write_text(target, "new")
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640
