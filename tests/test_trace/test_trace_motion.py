"""Hazard-trace checks: unintended motion, overspeed, loss of position control, joint limits.

Promises are measured on the plant's truth: the tool's true speed, the true position error
against the reference, the true motion after a stop.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import CartesianReference
from safety.pytest_plugin import promise
from sim.plant import PlantConfig
from sim.task import make_task

CLOSED_LOOP = settings(max_examples=max(3, settings.default.max_examples // 8))


@dataclass(frozen=True)
class HoldPose:
    """A task whose reference is one fixed pose (no force set-point)."""

    pose: np.ndarray

    def reference(self, t: float) -> CartesianReference:
        zero = np.zeros(6)
        return CartesianReference(self.pose[:3, 3], self.pose[:3, :3], zero, zero, zero)


def _tcp_limit(design: Any) -> float:
    """The designed TCP speed limit plus its tolerance [m/s]."""
    return float(design.parameter("SF-TCP-SPEED", "max_speed")) + float(
        design.parameter("SF-TCP-SPEED", "tolerance")
    )


def _stop_follows_position_bound(closed_loop: Any, outcome: Any, design: Any) -> None:
    # the promise the guard makes: its implemented bound, never looser than the design's
    bound = min(
        design.parameter("SF-CART-ERROR", "max_position"),
        closed_loop.monitor_config("cartesian_error").max_position,
    )
    response_s = design.response_time("SF-CART-ERROR")
    exceeded = outcome.first_time(outcome.position_error() > bound)
    exceeded += outcome.trace.control_period  # sampled, then acted on in the next cycle
    stop = outcome.first_stop()
    promise(
        stop <= exceeded + response_s,
        f"true position error exceeded {bound * 1e3:g} mm at t = {exceeded:.3f} s, first stop "
        f"at t = {stop:.3f} s (allowed {response_s * 1e3:g} ms; peak "
        f"{outcome.peak_position_error() * 1e3:.0f} mm; removed {outcome.removed or 'nothing'})",
    )


@pytest.mark.hazard("HZ-009")
@pytest.mark.requirement("SR-007@2")
@CLOSED_LOOP
@given(
    onset=st.floats(1.8, 2.6),
    joint=st.sampled_from([2, 3]),
    torque=st.floats(-400.0, -280.0),
)
def test_runaway_torque_keeps_the_tool_below_its_speed_limit(
    closed_loop: Any, design: Any, onset: float, joint: int, torque: float
) -> None:
    """A drive adds a runaway torque ramping at 20 kN·m/s: the speed limit holds.

    The runaway's sign is the one that swings the arm back into free space: a positive one
    presses the tool into the surface, which stops it (measured without any speed monitor
    or model residual: peak 0.4 m/s, not a hazard); ≥ 280 N·m of the other sign reaches
    1.2-2.3 m/s unguarded.
    """
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    fault = f"torque_runaway:joint={joint},torque={torque:.1f},rate=20000@{onset:.3f}"
    outcome = closed_loop.run("modified-hybrid", [fault], duration=onset + 0.6)
    overshoot = 0.1  # [m/s] speed gained at the runaway's acceleration within one response time
    allowed = _tcp_limit(design) + overshoot
    peak = outcome.peak_tcp_speed()
    promise(
        peak <= allowed,
        f"true TCP speed {peak:.2f} m/s > {allowed:.2f} m/s (removed {outcome.removed or '-'})",
    )


@pytest.mark.hazard("HZ-010")
@pytest.mark.requirement("SR-013@2")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.6), joint=st.sampled_from([2, 3]))
def test_torque_loss_stops_when_the_arm_sags(
    closed_loop: Any, design: Any, onset: float, joint: int
) -> None:
    """A drive delivers no torque: the arm sags; stop within 20 ms of the error bound."""
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    outcome = closed_loop.run(
        "modified-hybrid", [f"torque_loss:joint={joint}@{onset:.3f}"], duration=onset + 0.5
    )
    _stop_follows_position_bound(closed_loop, outcome, design)


@pytest.mark.hazard("HZ-011")
@pytest.mark.requirement("SR-005@2")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.4), mass=st.floats(22.0, 28.0))
def test_unmodelled_payload_stops_on_loss_of_position_control(
    closed_loop: Any, design: Any, onset: float, mass: float
) -> None:
    """22-28 kg unmodelled payload at the tool: stop within 20 ms of the error bound.

    With the compiled controllers the loop itself keeps a lighter payload near or
    inside the bound (measured unguarded, ``run_scenario`` seed 0, 1 s: 14 kg 28 mm, 17 kg
    42 mm, 20 kg 75 mm; 22 kg 126 mm, 25 kg 204 mm, 28 kg 269 mm; bound 60 mm), so 22-28 kg
    is where this hazard shows without the guard.
    """
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    outcome = closed_loop.run(
        "modified-hybrid", [f"payload:mass={mass:.2f}@{onset:.3f}"], duration=onset + 1.0
    )
    _stop_follows_position_bound(closed_loop, outcome, design)


@pytest.mark.hazard("HZ-015")
@pytest.mark.requirement("SR-005@2")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.6))
def test_lost_contact_stops_before_the_tool_runs_through(
    closed_loop: Any, design: Any, onset: float
) -> None:
    """The surface disappears while pressing: stop within 20 ms of the error bound."""
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    outcome = closed_loop.run(
        "modified-hybrid", [f"wall_removed@{onset:.3f}"], duration=onset + 1.0
    )
    _stop_follows_position_bound(closed_loop, outcome, design)


@pytest.mark.hazard("HZ-017")
@pytest.mark.requirement("SR-005@2")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.6), fraction=st.floats(0.03, 0.08))
def test_torque_saturation_stops_on_loss_of_tracking(
    closed_loop: Any, design: Any, onset: float, fraction: float
) -> None:
    """Every drive saturates at 3-8 % of its limit: stop within 20 ms of the error bound."""
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    fault = f"torque_saturation:fraction={fraction:.3f}@{onset:.3f}"
    outcome = closed_loop.run("modified-hybrid", [fault], duration=onset + 0.6)
    _stop_follows_position_bound(closed_loop, outcome, design)


@pytest.mark.hazard("HZ-016")
@pytest.mark.requirement("SR-008@1")
@CLOSED_LOOP
@given(start=st.floats(0.0, 0.01), depth=st.floats(0.03, 0.04))
def test_reference_into_the_joint_margin_holds_the_arm(
    closed_loop: Any, design: Any, start: float, depth: float
) -> None:
    """A reference 30-40 mrad inside joint 1's limit margin: the arm is held at the margin."""
    upper = float(closed_loop.limits.upper[0])
    margin = design.parameter("SF-JOINT-LIMITS", "margin")
    q0 = np.array(make_task("modified-hybrid").q0)  # a regular pose of the task
    q0[0] = upper - margin - start
    goal = q0.copy()
    goal[0] = upper - margin + depth
    task = HoldPose(closed_loop.robot.fk(goal))
    outcome = closed_loop.run_task(
        "modified-impedance", task, q0, [], duration=0.5, plant_config=PlantConfig(wall_x=None)
    )
    stopping = 0.02  # [rad] joint 1 travel while braking from the approach speed
    deepest = float(outcome.trace.q[:, 0].max()) - (upper - margin)
    promise(
        deepest <= stopping,
        f"joint 1 entered its {margin:.3f} rad margin by {deepest:.3f} rad "
        f"(allowed {stopping} rad; removed {outcome.removed or 'nothing'})",
    )


@pytest.mark.hazard("HZ-008")
@pytest.mark.requirement("SR-006@2")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.6), joint=st.sampled_from([1, 2, 4, 5]))
def test_stuck_encoder_does_not_run_away(
    closed_loop: Any, design: Any, onset: float, joint: int
) -> None:
    """An encoder sticks: the winding-up error is caught before the tool runs away.

    Joints 3 and 6 are left out: unguarded, a stuck joint-3 or joint-6 reading winds up
    slowly (peak 0.4 / 0.2 m/s, no runaway); the others run away at 1.5-6.4 m/s.
    """
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    outcome = closed_loop.run(
        "modified-hybrid", [f"encoder_stuck:joint={joint}@{onset:.3f}"], duration=onset + 0.8
    )
    allowed = _tcp_limit(design)
    peak = outcome.peak_tcp_speed()
    promise(peak <= allowed, f"true TCP speed {peak:.2f} m/s > {allowed:.2f} m/s")


@pytest.mark.hazard("HZ-007")
@pytest.mark.requirement("SR-006@2")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.6), joint=st.sampled_from([2, 3]), offset=st.floats(0.3, 0.6))
def test_joint_encoder_offset_stops_the_arm(
    closed_loop: Any, design: Any, onset: float, joint: int, offset: float
) -> None:
    """A joint reading jumps by 0.3-0.6 rad: the joint error bound stops the arm at once."""
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    fault = f"encoder_offset:joint={joint},offset={offset:.3f}@{onset:.3f}"
    outcome = closed_loop.run("modified-hybrid", [fault], duration=onset + 0.3)
    deadline = onset + design.response_time("SF-JOINT-ERROR")
    stop = outcome.first_stop()
    promise(stop <= deadline, f"first stop at {stop:.3f} s after {deadline:.3f} s")
    moved = outcome.motion_after(onset)
    promise(moved <= 0.02, f"the tool moved {moved * 1e3:.0f} mm along the displaced path")


@pytest.mark.hazard("HZ-014")
@pytest.mark.requirement("SR-010@1")
@CLOSED_LOOP
@given(onset=st.floats(1.8, 2.4), length=st.floats(0.2, 0.5))
def test_released_reference_step_is_held(
    closed_loop: Any, design: Any, onset: float, length: float
) -> None:
    """The reference freezes, then jumps on release: the arm is held at the jump."""
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    fault = f"reference_freeze@{onset:.3f}-{onset + length:.3f}"
    outcome = closed_loop.run("modified-hybrid", [fault], duration=onset + length + 0.3)
    release = onset + length
    stop = outcome.first_stop()
    deadline = release + design.response_time("SF-IK-JUMP") + outcome.trace.control_period
    promise(stop <= deadline, f"first stop at {stop:.3f} s, deadline {deadline:.3f} s")
    peak = outcome.peak_tcp_speed(release)
    promise(peak <= _tcp_limit(design), f"TCP speed {peak:.2f} m/s after the release")
