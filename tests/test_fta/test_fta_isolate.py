"""The forked child that makes the exact BDD's time limit hard (:mod:`safety.fta.isolate`)."""

from __future__ import annotations

import os
import time

import pytest

from safety.fta.isolate import ChildError, DeadlineError, can_fork, run_forked

pytestmark = pytest.mark.skipif(not can_fork(), reason="no os.fork on this platform")

#: How far past its deadline a killed child may return [s]: fork, kill and reap, on a
#: loaded 2-core machine.
KILL_SLACK = 1.0


def test_result_comes_back_from_the_child() -> None:
    big = list(range(300_000))  # several pipe buffers' worth once pickled
    out = run_forked(lambda: (os.getpid(), [x * 2 for x in big]), time.perf_counter() + 60.0)
    pid, values = out
    assert pid != os.getpid()
    assert values[-1] == 2 * big[-1]
    assert len(values) == len(big)


def test_exception_in_the_child_is_raised_in_the_parent() -> None:
    def fail() -> None:
        raise KeyError("missing-gate")

    with pytest.raises(KeyError, match="missing-gate"):
        run_forked(fail, time.perf_counter() + 60.0)


def test_unpicklable_exception_comes_back_as_text() -> None:
    class OddError(Exception):
        def __init__(self, a: int, b: int) -> None:
            super().__init__(f"odd {a} {b}")

    def fail() -> None:
        raise OddError(1, 2)

    with pytest.raises(ChildError, match="odd 1 2"):
        run_forked(fail, time.perf_counter() + 60.0)


def test_child_is_killed_at_the_deadline() -> None:
    start = time.perf_counter()
    with pytest.raises(DeadlineError):
        run_forked(lambda: time.sleep(30.0), start + 0.2)
    assert time.perf_counter() - start < 0.2 + KILL_SLACK


def test_child_that_dies_without_a_result() -> None:
    with pytest.raises(ChildError, match="without a result"):
        run_forked(lambda: os._exit(7), time.perf_counter() + 60.0)
