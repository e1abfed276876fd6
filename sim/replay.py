"""Recorded controller inputs: what a controller saw in a closed-loop run, for replays.

Benchmarks time ``compute`` (or a guarded step) by replaying the distinct inputs of a real run
in order, and tests compare two implementations on them; both record them here.
"""

from __future__ import annotations

from controllers.types import CartesianReference, Controller, FloatArray, RobotState, Wrench
from sim.loop import Task, simulate
from sim.plant import Plant

#: One control step's inputs, in ``compute``'s argument order.
Step = tuple[RobotState, CartesianReference, Wrench]


class _Spy:
    """Forwards to a controller and keeps every (state, reference, wrench) it is given."""

    def __init__(self, inner: Controller) -> None:
        self.inner = inner
        self.inputs: list[Step] = []

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        self.inputs.append((state, reference, wrench))
        return self.inner.compute(state, reference, wrench)

    def reset(self) -> None:
        self.inner.reset()


def record_inputs(plant: Plant, controller: Controller, task: Task, duration: float) -> list[Step]:
    """Run ``controller`` on ``task`` for ``duration`` [s] from the plant's current state.

    Returns:
        Every (state, reference, wrench) the controller was given, in cycle order; the values
        are the loop's own (immutable, never written again).
    """
    spy = _Spy(controller)
    simulate(plant, spy, task, duration)
    return spy.inputs


__all__ = ["Step", "record_inputs"]
