"""Run fuzz cases in a child process, so that a crash in the bindings (a segfault, an abort, an
out-of-memory kill) fails the one case that caused it instead of ending pytest.

``Worker().run(name, *args)`` calls ``fuzz_cases.<name>(*args)`` in the child and returns
``("ok", value)`` or ``("raised", exception type name, message)``; a child that dies raises
``WorkerCrash`` naming the case and the signal, and the next call starts a new child. The child
runs under a memory cap and each case under a time limit (a hang is a failure too).
"""

from __future__ import annotations

import os
import pickle
import struct
import subprocess
import sys

MEMORY_CAP = 2 * 2**30  # bytes of address space for the child
_HERE = os.path.dirname(os.path.abspath(__file__))

_CHILD = r"""
import os, pickle, resource, struct, sys
resource.setrlimit(resource.RLIMIT_AS, ({cap}, {cap}))
sys.path.insert(0, {here!r})
import fuzz_cases
read, write = sys.stdin.buffer, sys.stdout.buffer
sys.stdout = sys.stderr  # stray prints must not corrupt the frames
while True:
    head = read.read(4)
    if len(head) < 4:
        break
    name, args = pickle.loads(read.read(struct.unpack("<I", head)[0]))
    try:
        reply = ("ok", getattr(fuzz_cases, name)(*args))
    except BaseException as error:  # noqa: BLE001 -- reported to the parent, which judges it
        reply = ("raised", type(error).__name__, str(error)[:2000])
    data = pickle.dumps(reply)
    write.write(struct.pack("<I", len(data)) + data)
    write.flush()
"""


class WorkerCrash(AssertionError):
    """The child died while running a case."""


class Worker:
    def __init__(self, timeout: float = 60.0):
        self.timeout = timeout
        self._proc: subprocess.Popen | None = None

    def _start(self) -> subprocess.Popen:
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
        code = _CHILD.format(cap=MEMORY_CAP, here=_HERE)
        return subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, env=env)

    def run(self, name: str, *args):
        if self._proc is None or self._proc.poll() is not None:
            self._proc = self._start()
        proc = self._proc
        data = pickle.dumps((name, args))
        try:
            proc.stdin.write(struct.pack("<I", len(data)) + data)
            proc.stdin.flush()
            head = _read_exactly(proc, 4, self.timeout)
            return pickle.loads(_read_exactly(proc, struct.unpack("<I", head)[0], self.timeout))
        except (BrokenPipeError, EOFError, TimeoutError) as error:
            if isinstance(error, TimeoutError):
                proc.kill()
            status = proc.wait()
            self._proc = None
            what = "hung" if isinstance(error, TimeoutError) else f"died with status {status}"
            raise WorkerCrash(f"the child {what} running {name}{_short(args)}") from None

    def close(self) -> None:
        if self._proc is not None and self._proc.poll() is None:
            self._proc.stdin.close()
            self._proc.wait(timeout=10)
        self._proc = None


def _read_exactly(proc: subprocess.Popen, count: int, timeout: float) -> bytes:
    import select

    out = b""
    fd = proc.stdout.fileno()
    while len(out) < count:
        ready, _, _ = select.select([fd], [], [], timeout)
        if not ready:
            raise TimeoutError
        chunk = os.read(fd, count - len(out))
        if not chunk:
            raise EOFError
        out += chunk
    return out


def _short(args) -> str:
    text = repr(args)
    return text if len(text) < 600 else text[:600] + "..."
