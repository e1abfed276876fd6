"""Hazard-trace checks of the cell's inputs: the protective-stop latch and the reduced speed.

The inputs are the cell's (:class:`monitors.CellInputs` on the plant), switched by the fault
kinds ``stop_demand`` (a guard door opened, then closed) and ``presence`` (a person in the
working area). Promises are measured on the plant's truth (the tool's true motion and speed).
"""

from __future__ import annotations

from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from monitors import GuardConfig
from monitors.presets import REDUCED_TCP_SPEED, UR_TOLERANCE_TOOL_SPEED
from safety.pytest_plugin import promise

CLOSED_LOOP = settings(max_examples=max(3, settings.default.max_examples // 8))

#: Tool motion allowed after the stop demand is withdrawn, until the reset [m]: the guard's
#: stop-monitoring bound around the stop pose (``GuardConfig.hold_tolerance``; SR-020's
#: acceptance). The controlled stop may still be settling (measured: the modified hybrid's
#: hold drifts at 12-15 mm/s in free space until the category-1 timeout removes torque),
#: but it does not resume the task (the circle, 0.24 m/s, leaves this bound in 0.2 s).
RESTART_MOTION = GuardConfig().hold_tolerance


@pytest.mark.hazard("HZ-024")
@pytest.mark.requirement("SR-020@1")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.4), length=st.floats(0.3, 0.6))
def test_withdrawn_stop_demand_does_not_restart_the_arm(
    closed_loop: Any, onset: float, length: float
) -> None:
    """The guard door is opened while circling, then closed: the arm stays stopped.

    Unguarded (or with the stop input removed) the task's reference carries on and the arm
    never stops; with the guard the stop latches and the arm does not resume the task when
    the door closes.
    """
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    release = round(onset + length, 3)
    outcome = closed_loop.run(
        "modified-hybrid", [f"stop_demand@{onset:.3f}-{release:.3f}"], duration=release + 0.5
    )
    moved = outcome.motion_after(release)
    promise(
        moved <= RESTART_MOTION,
        f"the tool moved {moved * 1e3:.0f} mm after the stop demand was withdrawn at "
        f"{release:.3f} s without a reset (allowed {RESTART_MOTION * 1e3:g} mm; first stop "
        f"{outcome.first_stop():.3f} s; removed {outcome.removed or 'nothing'})",
    )
    promise(
        outcome.guard.safe_state.name.startswith("STOP"),
        f"the guard left its stop by itself: {outcome.guard.safe_state.name}",
    )


#: Speed the tool may gain above the reduced limit within the detecting cycle and the stop's
#: first cycles [m/s]: UR e-Series tool-speed tolerance.
REDUCED_OVERSHOOT = UR_TOLERANCE_TOOL_SPEED


@pytest.mark.hazard("HZ-002")
@pytest.mark.requirement("SR-007@2")
@CLOSED_LOOP
@given(scheme=st.sampled_from(["modified-hybrid", "modified-admittance"]))
def test_person_present_keeps_the_approach_at_reduced_speed(closed_loop: Any, scheme: str) -> None:
    """A person is in the working area from the start: the approach stays at 250 mm/s.

    The task's approach to the surface reaches 0.51 m/s at full speed (measured unguarded);
    with the presence input on the guard stops it once the TCP exceeds the reduced speed,
    so the tool never meets the surface (or a hand on it) faster than that.
    """
    outcome = closed_loop.run(scheme, ["presence@0"], duration=0.6)
    allowed = REDUCED_TCP_SPEED + REDUCED_OVERSHOOT
    peak = outcome.peak_tcp_speed()
    promise(
        peak <= allowed,
        f"true TCP speed {peak:.3f} m/s > {allowed:.3f} m/s with a person present "
        f"(removed {outcome.removed or 'nothing'})",
    )
