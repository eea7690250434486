"""File helpers shared by every writer in tread: nothing is ever half-written.

:class:`Outputs` is a small transaction over the files one command writes: each file is staged
(written to a temporary file beside its target), and ``commit()`` renames them all into place at
the end. Until then no target changes; if anything fails, before or during the commit, every
target is left as it was (a commit that fails part-way puts back what it had replaced). A file
keeps an existing target's permission bits; a new one gets ``0o666`` less the umask, as ``open``
would give it. ``atomic_write_bytes`` and friends are the one-file case.

    from tread.io import Outputs

    with Outputs() as outputs:
        outputs.write_text("out/a.csv", "x,y\\n")
        outputs.write_text("out/b.csv", "x,y\\n")
        outputs.commit()           # both files appear together; an exception above writes neither
"""

from __future__ import annotations

import os
import pathlib
import stat
import tempfile
import uuid
from typing import Union

PathLike = Union[str, "os.PathLike[str]"]


def _umask() -> int:
    """The process umask, read without changing it where the system allows (Linux)."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)  # elsewhere: read it by setting it, then put it back at once
    os.umask(mask)
    return mask


def _mode_for(target: pathlib.Path) -> int:
    """The permission bits the target should end with: an existing file's own, else 0o666 & ~umask."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except FileNotFoundError:
        return 0o666 & ~_umask()


class Outputs:
    """The files one command writes, committed together (see the module doc).

    Use it as a context manager: leaving the block without ``commit()`` (an exception, or an
    early return) discards every staged file and any folder the staging created.
    """

    def __init__(self) -> None:
        self._staged: dict[pathlib.Path, str] = {}  # target -> temporary file beside it
        self._made_dirs: list[pathlib.Path] = []
        self._committed = False

    def __enter__(self) -> "Outputs":
        return self

    def __exit__(self, *exc) -> None:
        if not self._committed:
            self.discard()

    @property
    def targets(self) -> list[pathlib.Path]:
        """The staged targets, in staging order."""
        return list(self._staged)

    def _make_parent(self, folder: pathlib.Path) -> None:
        missing = []
        while not folder.exists():
            missing.append(folder)
            if folder.parent == folder:
                break
            folder = folder.parent
        for path in reversed(missing):
            path.mkdir(exist_ok=True)
            self._made_dirs.append(path)

    def write_bytes(self, path: PathLike, data: bytes) -> pathlib.Path:
        """Stage data for path (written on commit). Returns the target path."""
        if self._committed:
            raise RuntimeError("these outputs are already committed")
        target = pathlib.Path(path)
        self._make_parent(target.parent)
        fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
        try:
            os.fchmod(fd, _mode_for(target))
            with os.fdopen(fd, "wb") as handle:
                handle.write(data)
                handle.flush()
                os.fsync(handle.fileno())
        except BaseException:
            _unlink(tmp_name)
            raise
        previous = self._staged.pop(target, None)
        if previous is not None:
            _unlink(previous)
        self._staged[target] = tmp_name
        return target

    def write_text(self, path: PathLike, text: str) -> pathlib.Path:
        """Stage text (UTF-8) for path; see write_bytes."""
        return self.write_bytes(path, text.encode("utf-8"))

    def save_figure(self, figure, path: PathLike, **savefig_kwargs) -> pathlib.Path:
        """Stage a matplotlib figure (rendered to memory first) for path."""
        import io

        buffer = io.BytesIO()
        fmt = pathlib.Path(path).suffix.lstrip(".") or "png"
        figure.savefig(buffer, format=fmt, **savefig_kwargs)
        return self.write_bytes(path, buffer.getvalue())

    def commit(self) -> list[pathlib.Path]:
        """Rename every staged file into place; returns the targets. If a rename fails, the
        targets already replaced get their old content back (and new ones are removed)."""
        if self._committed:
            return self.targets
        backups: list[tuple[pathlib.Path, str | None]] = []  # target, its old content's hard link
        try:
            for target, tmp_name in self._staged.items():
                backups.append((target, _keep_old(target)))
                os.replace(tmp_name, target)
        except BaseException:
            for target, backup in reversed(backups):
                if backup is not None:
                    os.replace(backup, target)
                else:
                    _unlink(target)
            backups.clear()
            self.discard()
            raise
        finally:
            for _, backup in backups:
                if backup is not None:
                    _unlink(backup)
        self._committed = True
        return self.targets

    def discard(self) -> None:
        """Remove every staged temporary file and the folders staging created (when empty)."""
        for tmp_name in self._staged.values():
            _unlink(tmp_name)
        self._staged.clear()
        for folder in reversed(self._made_dirs):
            try:
                folder.rmdir()
            except OSError:
                pass
        self._made_dirs.clear()


def _keep_old(target: pathlib.Path) -> str | None:
    """A hard link to the target's current content (None when there is no target), so a failed
    commit can put it back."""
    if not target.exists():
        return None
    backup = str(target.parent / f".{target.name}.{uuid.uuid4().hex[:12]}.old")
    try:
        os.link(target, backup)
    except OSError:  # a file system without hard links: keep a copy instead
        import shutil

        shutil.copy2(target, backup)
    return backup


def _unlink(name: PathLike) -> None:
    try:
        os.unlink(name)
    except FileNotFoundError:
        pass


def atomic_write_bytes(path: PathLike, data: bytes) -> pathlib.Path:
    """Write data to path atomically: a temporary file in the same folder, then a rename.

    A failure at any point leaves an existing file at path exactly as it was. The file keeps an
    existing file's permission bits, or gets 0o666 less the umask. Returns the path written.
    """
    with Outputs() as outputs:
        target = outputs.write_bytes(path, data)
        outputs.commit()
    return target


def atomic_write_text(path: PathLike, text: str) -> pathlib.Path:
    """Write text (UTF-8) to path atomically; see atomic_write_bytes."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_save_figure(figure, path: PathLike, **savefig_kwargs) -> pathlib.Path:
    """Save a matplotlib figure atomically (rendered to memory first, then written)."""
    with Outputs() as outputs:
        target = outputs.save_figure(figure, path, **savefig_kwargs)
        outputs.commit()
    return target
