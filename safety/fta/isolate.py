"""Run a computation in a forked child process that can be stopped at a deadline.

One CUDD operation cannot be interrupted from Python (the BDD builder reads the clock only
between gates), so a wall-time limit on an expensive BDD attempt is made hard by running it
in a child process (``os.fork``: the child shares the parent's memory copy-on-write, nothing
is re-imported) that is killed when the deadline passes. The child sends its result back
pickled through a pipe. Where ``fork`` does not exist (Windows) the computation runs
in-process and the limit stays soft.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import select
import signal
import sys
import time
import traceback
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")

#: Bytes read from the pipe per call.
_CHUNK = 1 << 20


class DeadlineError(Exception):
    """The child process was still running at the deadline and was killed."""


class ChildError(Exception):
    """The child process died or failed without a result (the message says how)."""


def can_fork() -> bool:
    """Whether computations can be isolated in a forked child on this platform."""
    return hasattr(os, "fork") and sys.platform != "win32"


def run_forked(fn: Callable[[], T], deadline: float) -> T:
    """``fn()`` computed in a forked child, killed at ``deadline`` (``time.perf_counter``).

    An exception raised by ``fn`` in the child is re-raised in the parent when it pickles
    (its class and arguments); otherwise :class:`ChildError` carries its text.

    Raises:
        DeadlineError: The deadline passed first (the child is killed and reaped).
        ChildError: The child died without a result (e.g. killed by the kernel for memory).
    """
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child (coverage is not collected after fork)
        os.close(read_fd)
        status = 0
        try:
            try:
                payload = pickle.dumps(("ok", fn()), protocol=pickle.HIGHEST_PROTOCOL)
            except BaseException as exc:  # everything goes back to the parent
                try:
                    payload = pickle.dumps(("raise", exc), protocol=pickle.HIGHEST_PROTOCOL)
                    pickle.loads(payload)  # an exception that cannot be rebuilt: send its text
                except Exception:
                    text = "".join(traceback.format_exception_only(type(exc), exc)).strip()
                    payload = pickle.dumps(("text", text))
            view = memoryview(payload)
            while view:
                view = view[os.write(write_fd, view) :]
        except BaseException:  # the parent sees a truncated pipe
            status = 1
        finally:
            os._exit(status)
    os.close(write_fd)
    chunks: list[bytes] = []
    try:
        while True:
            left = deadline - time.perf_counter()
            if left <= 0.0:
                raise DeadlineError
            ready, _, _ = select.select([read_fd], [], [], left)
            if not ready:
                raise DeadlineError
            chunk = os.read(read_fd, _CHUNK)
            if not chunk:
                break
            chunks.append(chunk)
    except BaseException:
        _kill(pid)
        raise
    finally:
        os.close(read_fd)
    _, status = os.waitpid(pid, 0)
    data = b"".join(chunks)
    if not data:
        raise ChildError(f"the child process ended without a result (wait status {status})")
    tag, value = pickle.loads(data)  # our own child's bytes
    if tag == "ok":
        return value  # type: ignore[no-any-return]
    if tag == "raise":
        raise value
    raise ChildError(str(value))


def _kill(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError):  # it may have ended just now
        os.kill(pid, signal.SIGKILL)
    os.waitpid(pid, 0)


__all__ = ["ChildError", "DeadlineError", "can_fork", "run_forked"]
