"""File helpers shared by every writer in tread: nothing is ever half-written."""

from __future__ import annotations

import os
import pathlib
import tempfile
from typing import Union

PathLike = Union[str, "os.PathLike[str]"]


def atomic_write_bytes(path: PathLike, data: bytes) -> pathlib.Path:
    """Write data to path atomically: a temporary file in the same folder, then a rename.

    A failure at any point leaves an existing file at path exactly as it was.
    Returns the path written.
    """
    target = pathlib.Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp_name, target)
    except BaseException:
        try:
            os.unlink(tmp_name)
        except FileNotFoundError:
            pass
        raise
    return target


def atomic_write_text(path: PathLike, text: str) -> pathlib.Path:
    """Write text (UTF-8) to path atomically; see atomic_write_bytes."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_save_figure(figure, path: PathLike, **savefig_kwargs) -> pathlib.Path:
    """Save a matplotlib figure atomically (rendered to memory first, then written)."""
    import io

    buffer = io.BytesIO()
    fmt = pathlib.Path(path).suffix.lstrip(".") or "png"
    figure.savefig(buffer, format=fmt, **savefig_kwargs)
    return atomic_write_bytes(path, buffer.getvalue())
