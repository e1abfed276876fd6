"""The guard: reactions, latching, reset, events, strict mode, never an exception or NaN out."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from controllers import CartesianReference, RobotState, Wrench
from monitors import (
    REDUCED_TCP_SPEED,
    CellInputs,
    FiniteValuesMonitor,
    GuardInputError,
    MonitorTripped,
    Reaction,
    SafeState,
    default_monitors,
    guard,
)

DT = 1e-3  # control period [s]
POS_ATOL = 1e-9  # [m] hold-pose arithmetic is exact up to round-off


class StubController:
    """Returns ``torque``; or raises / returns NaN when told to. Records what it receives."""

    config = "stub-config"

    def __init__(self) -> None:
        self.torque = np.array([0.0, 30.0, 5.0, 0.0, 0.0, 0.0])
        self.mode = "ok"
        self.refs: list[CartesianReference] = []
        self.wrenches: list[Wrench] = []
        self.resets = 0

    def compute(self, state, reference, wrench):
        self.refs.append(reference)
        self.wrenches.append(wrench)
        if self.mode == "raise":
            raise RuntimeError("boom")
        if self.mode == "nan":
            return np.full(6, np.nan)
        return self.torque.copy()

    def reset(self) -> None:
        self.resets += 1


class Rig:
    def __init__(self, robot, q0, ref0, inputs=None, **kw):
        self.ctl = StubController()
        self.g = guard(
            self.ctl,
            default_monitors(robot, inputs=inputs),
            kinematics=robot,
            model_residual=False,
            **kw,
        )
        self.q0, self.ref, self.t = q0, ref0, 0.0
        self.dq = np.zeros(6)
        self.fx = -15.0

    def go(self, fx: float, per_step: float = 10.0):
        """Ramp the sensed F_x to ``fx`` at ``per_step`` N per cycle (10 kN/s: no rate trip)."""
        n = max(1, math.ceil(abs(fx - self.fx) / per_step))
        for k in range(1, n + 1):
            tau = self.step(force=(self.fx + (fx - self.fx) * k / n, 0.0, 0.0))
        self.fx = fx
        return tau

    def step(self, force=None, vector=None, stale=False):
        self.t += DT
        w = np.zeros(6) if vector is None else np.asarray(vector, float)
        if vector is None:
            w[:3] = (self.fx, 0.0, 0.0) if force is None else force
            w[1] += 1e-3 * math.sin(1e3 * self.t)  # a live sensor never repeats exactly
        stamp = 0.0 if stale else self.t
        return self.g.compute(RobotState(self.t, self.q0, self.dq), self.ref, Wrench(w, stamp))


@pytest.fixture
def rig(robot, q0, ref0):
    return Rig(robot, q0, ref0)


def test_nominal_passes_the_controller_through(rig):
    for _ in range(50):
        tau = rig.step()
    np.testing.assert_allclose(tau, rig.ctl.torque, atol=0, rtol=0)
    assert rig.g.safe_state == SafeState.RUN and rig.g.events == []
    assert rig.g.config == "stub-config"
    assert rig.g.verdicts[0].monitor_id == "finite_values"
    assert len(rig.g.verdicts) == 17


def test_nan_input_is_category_0_at_once(rig):
    rig.step()
    tau = rig.step(vector=[np.nan] * 6)
    assert np.all(tau == 0.0)
    assert rig.g.safe_state == SafeState.STOP0
    assert not rig.g.torque_enabled and rig.g.brakes_engaged
    assert rig.g.events[-1].monitor_id == "finite_values"
    assert rig.g.events[-1].reaction == Reaction.STOP0


@pytest.mark.parametrize("mode", ["raise", "nan"])
def test_controller_failure_is_category_0_never_an_exception(rig, mode):
    rig.step()
    rig.ctl.mode = mode
    tau = rig.step()
    assert np.all(np.isfinite(tau)) and np.all(tau == 0.0)
    assert rig.g.safe_state == SafeState.STOP0
    assert rig.g.events[-1].reason


def test_contact_force_stop1_releases_then_removes_torque(rig):
    rig.step()
    rig.go(-150.0)
    assert rig.g.safe_state == SafeState.STOP1
    hold = rig.ctl.refs[-1]
    assert np.all(hold.velocity == 0) and np.all(hold.wrench == 0)
    # in contact: the hold moves along the sensed force (−X, away from the wall) at 0.25 m/s,
    # one step per cycle since the trip (at most 5 cycles of the ramp to −150 N)
    moved = rig.ref.position - hold.position
    np.testing.assert_allclose(moved[1:], 0.0, atol=1e-6, rtol=0)
    assert 0.25 * DT * 0.99 <= moved[0] <= 5 * 0.25 * DT * 1.01
    assert rig.g.torque_enabled
    for _ in range(40):  # at rest (dq = 0): standstill after 20 ms
        rig.go(-1.0)  # the force released
    assert not rig.g.torque_enabled and rig.g.brakes_engaged
    assert np.all(rig.step() == 0.0)
    assert rig.g.safe_state == SafeState.STOP1


def test_stop_latches_and_reset_is_refused_while_the_cause_persists(rig):
    rig.step()
    rig.go(-150.0)
    assert not rig.g.reset()
    assert rig.g.safe_state == SafeState.STOP1
    rig.go(-150.0)
    assert not rig.g.reset()
    rig.go(-15.0)  # cause gone, still latched
    assert rig.g.safe_state == SafeState.STOP1
    assert rig.g.reset()
    assert rig.g.safe_state == SafeState.RUN and rig.g.torque_enabled
    assert rig.ctl.resets == 1
    rig.step()
    assert rig.g.safe_state == SafeState.RUN


def test_stop_demand_latches_and_reset_waits_for_its_withdrawal(robot, q0, ref0):
    inputs = CellInputs()
    rig = Rig(robot, q0, ref0, inputs=inputs)
    rig.step()
    inputs.stop_demand = True
    rig.step()
    assert rig.g.safe_state == SafeState.STOP1
    assert rig.g.events[-1].monitor_id == "stop_input"
    assert not rig.g.reset()  # the door is still open
    inputs.stop_demand = False
    for _ in range(30):
        rig.step()
    assert rig.g.safe_state == SafeState.STOP1  # closing the door restarts nothing
    assert rig.g.reset()
    rig.step()
    assert rig.g.safe_state == SafeState.RUN


def test_presence_selects_the_reduced_speed(robot, q0, ref0):
    inputs = CellInputs()
    rig = Rig(robot, q0, ref0, inputs=inputs)
    rig.dq = np.array([0.0, 0.6, 0.0, 0.0, 0.0, 0.0])  # a TCP speed between 0.25 and 1 m/s
    rig.step()
    speed = {v.monitor_id: v.measured for v in rig.g.verdicts}["tcp_speed"]
    assert REDUCED_TCP_SPEED < speed < 0.95, speed
    assert rig.g.safe_state == SafeState.RUN
    inputs.presence = True
    rig.step()
    assert rig.g.safe_state == SafeState.STOP0
    assert rig.g.events[-1].monitor_id == "reduced_speed"


def test_limit_scales_the_force_set_point_and_is_released(rig):
    rig.step()
    rig.go(-100.0)  # inside 85..110 N band
    assert rig.g.safe_state == SafeState.LIMIT
    rig.step()
    np.testing.assert_allclose(rig.ctl.refs[-1].wrench[0], 7.5, atol=1e-12, rtol=0)
    rig.go(-15.0)
    for _ in range(120):
        rig.step()
    assert rig.g.safe_state == SafeState.RUN
    np.testing.assert_allclose(rig.ctl.refs[-1].wrench[0], 15.0, atol=1e-12, rtol=0)
    assert [e.reaction for e in rig.g.events] == [Reaction.LIMIT]


def test_limit_rate_limits_a_reference_step(robot, q0, ref0):
    rig = Rig(robot, q0, ref0)
    rig.step()
    rig.go(-100.0)
    jumped = CartesianReference(
        ref0.position + np.array([0, 0.005, 0]), ref0.rotation, wrench=ref0.wrench
    )
    rig.ref = jumped
    rig.go(-100.0)
    moved = np.linalg.norm(rig.ctl.refs[-1].position - ref0.position)
    # reduced speed 0.25 m/s × factor 0.5 × 1 ms
    np.testing.assert_allclose(moved, 0.25 * 0.5 * DT, atol=1e-12, rtol=1e-9)


def test_most_severe_reaction_wins(rig):
    rig.step()
    # 100 N (LIMIT) and a stale sample (sensor_sanity STOP1) at once.
    rig.go(-100.0)
    rig.t += 0.01
    rig.step(stale=True)
    reactions = {v.monitor_id: v.reaction for v in rig.g.verdicts}
    assert reactions["contact_force"] == Reaction.LIMIT
    assert reactions["sensor_sanity"] == Reaction.STOP1
    assert rig.g.safe_state == SafeState.STOP1
    # distrusted sensor: the hold is fed a zero wrench
    assert np.all(rig.ctl.wrenches[-1].vector == 0.0)


def test_escalation_only_upwards_until_reset(rig):
    rig.step()
    rig.go(-150.0)
    assert rig.g.safe_state == SafeState.STOP1
    rig.go(-100.0)  # a LIMIT verdict cannot lower a stop
    assert rig.g.safe_state == SafeState.STOP1
    rig.step(vector=[np.nan] * 6)
    assert rig.g.safe_state == SafeState.STOP0


def test_events_written_as_json_lines(rig, tmp_path):
    rig.step()
    rig.go(-100.0)
    rig.go(-150.0)
    path = rig.g.write_events(tmp_path / "events.jsonl")
    lines = [json.loads(x) for x in path.read_text().splitlines()]
    assert [x["reaction"] for x in lines] == ["LIMIT", "STOP1"]
    assert lines[1]["monitor_id"] == "contact_force"
    assert 110.0 < lines[1]["measured"] <= 150.0
    assert lines[1]["limit"] == 110.0
    assert set(lines[0]) == {"t", "monitor_id", "measured", "limit", "reaction", "reason"}


def test_strict_mode_raises(robot, q0, ref0):
    rig = Rig(robot, q0, ref0, strict=True)
    rig.step()
    rig.go(-100.0)  # a LIMIT does not raise
    with pytest.raises(MonitorTripped) as info:
        rig.go(-150.0)
    assert info.value.event.monitor_id == "contact_force"
    assert rig.g.safe_state == SafeState.STOP1


def test_output_is_clipped_to_the_torque_limits(rig, robot):
    rig.ctl.torque = np.array([500.0, -500.0, 0.0, 0.0, 0.0, 1e6])
    tau = rig.step()
    tmax = robot.limits.torque
    np.testing.assert_allclose(tau, [tmax[0], -tmax[1], 0.0, 0.0, 0.0, tmax[5]], atol=0, rtol=0)


def test_finite_check_is_added_first(robot, ref0):
    mons = [m for m in default_monitors(robot) if m.monitor_id != "finite_values"][::-1]
    g = guard(StubController(), mons, kinematics=robot, model_residual=False)
    assert isinstance(g.monitors[0], FiniteValuesMonitor)
    assert len(g.monitors) == len(default_monitors(robot))
    assert all(math.isfinite(x) and x > 0 for x in g.latencies().values())


def test_bad_arguments_are_refused(robot):
    with pytest.raises(GuardInputError, match="kinematics"):
        guard(StubController(), [], kinematics=object())  # type: ignore[arg-type]
    with pytest.raises(GuardInputError, match="controller"):
        guard(object(), [], kinematics=robot, model_residual=False)  # type: ignore[arg-type]
    with pytest.raises(GuardInputError, match="duplicate"):
        guard(
            StubController(),
            [FiniteValuesMonitor(), FiniteValuesMonitor()],
            kinematics=robot,
            model_residual=False,
        )


def test_stop2_holds_under_control_and_monitors_standstill(rig, robot, q0):
    rig.step()
    far = CartesianReference(
        rig.ref.position + np.array([0.0, 0.03, 0.0]), rig.ref.rotation, wrench=rig.ref.wrench
    )
    rig.ref = far  # a 3 cm reference step: IK jump
    rig.go(-1.0)
    assert rig.g.safe_state == SafeState.STOP2
    assert [e.monitor_id for e in rig.g.events] == ["ik_jump"]
    hold = rig.ctl.refs[-1]
    assert np.all(hold.velocity == 0) and np.all(hold.wrench == 0)
    # at the stop pose, moved away from the wall while the sensed force was above 2 N
    np.testing.assert_allclose(hold.position, robot.fk(q0)[:3, 3], atol=1e-3, rtol=0)
    assert hold.position[0] < robot.fk(q0)[0, 3]
    for _ in range(100):
        rig.step()
    assert rig.g.safe_state == SafeState.STOP2 and rig.g.torque_enabled  # power kept
    # the joint state drifts 0.1 rad away from the stop pose: stop monitoring → category 0
    rig.q0 = q0 + np.array([0.0, 0.1, 0.0, 0.0, 0.0, 0.0])
    rig.step()
    assert rig.g.safe_state == SafeState.STOP0 and not rig.g.torque_enabled
    assert "not holding" in rig.g.events[-1].reason
