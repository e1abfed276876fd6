"""The task's batched references: bitwise the per-call ones; the loop's use of them is exact."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import sim.loop
from controllers import make_scheme
from controllers.types import CartesianReference
from sim.loop import REFERENCE_BLOCK, Trace, simulate
from sim.plant import Plant
from sim.task import CircleTask, make_task

_FIELDS = ("position", "rotation", "velocity", "acceleration", "wrench")
_TRACE_ARRAYS = (
    "t", "q", "dq", "tau", "tool_pos", "tool_rot", "wrench_true", "wrench_sensed", "ref_pos",
    "ref_rot", "ref_wrench", "delivered",
)  # fmt: skip
_TASKS = {family: make_task(family) for family in ("impedance", "admittance", "hybrid")}
# The approach start (a found site's): the same tasks with a 0.5 s approach.
_TASKS.update({f"{f}-approach": make_task(f, approach=0.5) for f in list(_TASKS)})


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


# Times around the settle/ramp boundaries (1 s, 1.5 s) and beyond one revolution, plus the
# plant's own clock values (sums of 0.5 ms steps, not multiples of 1 ms).
_times = st.lists(
    st.one_of(
        st.floats(-0.5, 10.0, allow_nan=False),
        st.sampled_from(
            [
                0.0,
                0.5,
                1.0,
                1.5,
                np.nextafter(0.5, 0.0),
                np.nextafter(1.0, 2.0),
                np.nextafter(1.5, 0.0),
            ]
        ),
    ),
    max_size=40,
)


@given(family=st.sampled_from(sorted(_TASKS)), times=_times)
def test_references_are_bitwise_the_per_call_references(family: str, times: list[float]) -> None:
    task = _TASKS[family]
    batch = task.references(times)
    assert len(batch) == len(times)
    for t, got in zip(times, batch, strict=True):
        want = task.reference(t)
        for name in _FIELDS:
            g, w = getattr(got, name), getattr(want, name)
            assert _same_bits(g, w), (t, name, g, w)
            assert not g.flags.writeable, name


def test_references_on_the_plant_clock_over_a_whole_run() -> None:
    task = _TASKS["hybrid"]
    t, times = 0.0, []
    for _ in range(round(task.nominal_duration / 1e-3)):
        times.append(t)
        t += 5e-4
        t += 5e-4
    batch = task.references(times)
    for name in ("position", "velocity", "acceleration"):
        got = np.array([getattr(r, name) for r in batch])
        want = np.array([getattr(task.reference(t), name) for t in times])
        assert _same_bits(got, want), name


class _PerCall:
    """The same task without its batch form: the loop calls ``reference(t)`` every cycle."""

    def __init__(self, task: CircleTask) -> None:
        self._task = task

    def reference(self, t: float) -> CartesianReference:
        return self._task.reference(t)


class _Counting:
    """The task with its batch form, counting the blocks and the single references asked for."""

    def __init__(self, task: CircleTask, drop: int = 0) -> None:
        self._task, self._drop, self.blocks, self.calls = task, drop, 0, 0

    def reference(self, t: float) -> CartesianReference:
        self.calls += 1
        return self._task.reference(t)

    def references(self, times: list[float]) -> list[CartesianReference]:
        self.blocks += 1
        return self._task.references(times)[self._drop :]


def _run(task: Any, duration: float) -> Trace:
    plant = Plant()
    plant.reset(_TASKS["hybrid"].q0)
    return simulate(plant, make_scheme("modified-hybrid", plant.robot), task, duration)


def _assert_same_trace(a: Trace, b: Trace) -> None:
    assert len(a) == len(b)
    for name in _TRACE_ARRAYS:
        assert _same_bits(np.asarray(getattr(a, name)), np.asarray(getattr(b, name))), name


def test_loop_with_blocks_runs_exactly_as_per_call() -> None:
    duration = (2 * REFERENCE_BLOCK + 10) * 1e-3  # three blocks, the last one short
    task = _Counting(_TASKS["hybrid"])
    _assert_same_trace(_run(task, duration), _run(_PerCall(_TASKS["hybrid"]), duration))
    assert (task.blocks, task.calls) == (3, 0)  # the clock prediction held every cycle


def test_loop_falls_back_to_per_call_off_the_predicted_clock(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    duration = 0.05
    expected = _run(_PerCall(_TASKS["hybrid"]), duration)

    def skewed(t: float, h: float, substeps: int, count: int) -> list[float]:
        # The block starts at t (the cycle asking); the later entries are off the plant's clock.
        return [t] + [t + k * substeps * h + 1e-9 for k in range(1, count)]

    monkeypatch.setattr(sim.loop, "_cycle_times", skewed)
    task = _Counting(_TASKS["hybrid"])
    got = _run(task, duration)
    # The first block was asked; its second entry did not match: per call from then on.
    assert (task.blocks, task.calls) == (1, len(got) - 1)
    _assert_same_trace(got, expected)


def test_a_short_batch_is_refused() -> None:
    with pytest.raises(ValueError, match="references for"):
        _run(_Counting(_TASKS["hybrid"], drop=1), 0.01)


def test_approach_goes_from_the_start_pose_to_the_start_point_smoothly() -> None:
    """With ``approach`` > 0 the reference starts at the robot's start pose (standoff, tilt) and
    reaches the start point at ``approach`` with zero velocity; it is continuous on the way."""
    from sim.task import initial_pose

    task = _TASKS["hybrid-approach"]
    T0 = initial_pose(task.start_pose(), task.standoff, task.tilt_deg, task.tilt_axis)
    first, last = task.reference(0.0), task.reference(task.approach)
    np.testing.assert_allclose(first.position, T0[:3, 3], atol=1e-15, rtol=0.0)
    np.testing.assert_allclose(first.rotation, T0[:3, :3], atol=1e-15, rtol=0.0)
    np.testing.assert_allclose(last.position, task.start_pose()[:3, 3], atol=1e-15, rtol=0.0)
    end = task.reference(np.nextafter(task.approach, 0.0))
    assert np.abs(end.velocity).max() < 1e-9 and np.abs(first.velocity).max() == 0.0
    # the velocity is the derivative of the position (central differences, 1 µs)
    h, t = 1e-6, 0.2
    dp = (task.reference(t + h).position - task.reference(t - h).position) / (2 * h)
    np.testing.assert_allclose(task.reference(t).velocity[:3], dp, atol=1e-6, rtol=1e-6)
