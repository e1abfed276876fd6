"""The two-channel mode's channel checks, value in, value out, and the guard's outputs.

Hand-made readings: the encoder cross-check (wrapped angles), the outputs' read-back, the
force cross-check on a static pose (J^T F against g(q) − τ), and the guard switching a fake
plant's STO and brakes (one channel, both, and the heartbeat).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from controllers import CartesianReference, Puma560, RobotState, Wrench
from monitors import GuardInputError, InvalidLimit, Reaction, guard
from monitors.actuators import RUNNING_2, STOPPED_1, STOPPED_2, SafeOutputs
from monitors.cross_encoder import EncoderCrossConfig, EncoderCrossMonitor
from monitors.cross_force import ForceCrossMonitor
from monitors.drive_feedback import DriveFeedbackMonitor
from monitors.observation import Observation, ObservationBuilder
from monitors.second_channel import SafetyReadings

LIMIT = EncoderCrossConfig().max_discrepancy  # [rad]
#: Noise-free static readings: the cross residual is round-off only [N·m].
STATIC_ATOL = 1e-6


def _readings(q: np.ndarray, tau: np.ndarray | None = None, **kw: Any) -> SafetyReadings:
    fields: dict[str, object] = {
        "t": 0.0, "q": q, "dq": np.zeros(6), "tau": np.zeros(6) if tau is None else tau,
        "powered": True, "sto_open": (False, False), "brakes_applied": (False, False),
    }  # fmt: skip
    fields.update(kw)
    return SafetyReadings(**fields)  # type: ignore[arg-type]


def _state(q: np.ndarray, t: float = 0.0) -> RobotState:
    return RobotState(t, q, np.zeros(6))


@given(
    q=st.lists(st.floats(-math.pi, math.pi), min_size=6, max_size=6),
    joint=st.integers(0, 5),
    gap=st.floats(0.0, 0.1),
    turns=st.integers(-2, 2),
)
def test_encoder_cross_trips_above_the_limit_whole_turns_aside(
    q: list[float], joint: int, gap: float, turns: int, base_obs: Observation
) -> None:
    m = EncoderCrossMonitor()
    a = np.array(q)
    b = a.copy()
    b[joint] += gap + 2.0 * math.pi * turns  # the same angle, whole turns apart
    m.feed(_state(a), _readings(b), RUNNING_2)
    v = m.check(base_obs)
    assert (v.reaction == Reaction.STOP0) == (v.measured > LIMIT)
    assert v.measured == pytest.approx(gap, abs=1e-9)
    assert (m.quick(base_obs) is None) == (v.reaction == Reaction.PASS)


def test_encoder_cross_treats_nan_as_a_discrepancy(base_obs: Observation) -> None:
    m = EncoderCrossMonitor()
    q = np.zeros(6)
    bad = q.copy()
    bad[3] = np.nan
    m.feed(_state(q), _readings(bad), RUNNING_2)
    assert m.check(base_obs).reaction == Reaction.STOP0


@pytest.mark.parametrize(
    ("sent", "fields", "words"),
    [
        (RUNNING_2, {"powered": False}, "drive power lost"),
        (STOPPED_2, {"powered": False, "sto_open": (False, True),
                     "brakes_applied": (True, True)}, "STO channel A"),
        (STOPPED_2, {"powered": False, "sto_open": (True, True),
                     "brakes_applied": (True, False)}, "brake channel B"),
        (STOPPED_1, {"powered": True, "sto_open": (False, False),
                     "brakes_applied": (True, False)}, "STO channel A"),
    ],
)  # fmt: skip
def test_drive_feedback_stops_on_an_output_that_did_not_switch(
    sent: SafeOutputs, fields: dict[str, Any], words: str, base_obs: Observation
) -> None:
    m = DriveFeedbackMonitor()
    m.feed(_state(np.zeros(6)), _readings(np.zeros(6), **fields), sent)
    v = m.check(base_obs)
    assert v.reaction == Reaction.STOP0 and words in v.reason
    ok = _readings(np.zeros(6), powered=False, sto_open=(True, True), brakes_applied=(True, True))
    m.feed(_state(np.zeros(6)), ok, STOPPED_2)
    assert m.quick(base_obs) is None


def test_force_cross_passes_a_consistent_static_pose_and_stops_a_biased_torque(
    robot: Puma560, q0: np.ndarray, ref0: CartesianReference
) -> None:
    builder = ObservationBuilder(robot, 1e-3, residual=False)
    f = np.array([-15.0, 0, 0, 0, 0, 0])
    m = ForceCrossMonitor(robot)
    # at rest: M q̈ + C q̇ + g − τ = g(q) − τ must equal Jᵀ F
    tau = robot.gravity(q0) - f.dot(robot.jacobian(q0))
    verdicts = []
    for k, bias in enumerate((0.0, 0.0, 30.0, 30.0, 30.0)):
        t = k * 1e-3
        m.feed(_state(q0, t), _readings(q0, tau + np.array([0, bias, 0, 0, 0, 0]), t=t), RUNNING_2)
        obs = builder.build(_state(q0, t), ref0, Wrench(f, stamp=t))
        verdicts.append(m.check(obs))
    assert verdicts[1].reaction == Reaction.PASS and verdicts[1].measured < STATIC_ATOL
    assert [v.reaction for v in verdicts[2:]] == [Reaction.PASS, Reaction.PASS, Reaction.STOP1]
    assert verdicts[-1].measured == pytest.approx(30.0, abs=STATIC_ATOL)


class _Drives:
    """A fake plant: records the outputs and heartbeats, reads back what it was sent."""

    def __init__(self, q: np.ndarray) -> None:
        self.q = q
        self.sent: list[SafeOutputs] = []
        self.beats = 0

    def actuate(self, outputs: SafeOutputs) -> None:
        self.sent.append(outputs)

    def heartbeat(self) -> None:
        self.beats += 1

    def safety_readings(self) -> SafetyReadings:
        off = bool(self.sent) and not self.sent[-1].power
        return _readings(self.q, powered=not off, sto_open=(off, off),
                         brakes_applied=(off, off))  # fmt: skip


def test_the_guard_switches_sto_and_brakes_itself(robot: Puma560, q0: np.ndarray) -> None:
    from controllers import make_scheme
    from monitors.two_channel import channel_monitors

    ref = CartesianReference(position=robot.fk(q0)[:3, 3], rotation=robot.fk(q0)[:3, :3])
    drives = _Drives(q0)
    g = guard(make_scheme("modified-hybrid", robot), channel_monitors(robot), kinematics=robot,
              actuators=drives, channels=2, model_residual=False)  # fmt: skip
    g.compute(_state(q0), ref, Wrench())
    assert drives.sent == [RUNNING_2] and drives.beats == 1
    bad = q0.copy()
    bad[1] += 0.05  # the controller's encoder disagrees with the guard's own
    tau = g.compute(RobotState(1e-3, bad, np.zeros(6)), ref, Wrench(stamp=1e-3))
    assert drives.sent[-1] == STOPPED_2 and drives.beats == 2 and not np.any(tau)
    assert [e.monitor_id for e in g.events] == ["encoder_cross"]


def test_two_channels_need_inputs_and_their_own_model(robot: Puma560) -> None:
    from controllers import make_scheme

    ctl = make_scheme("modified-hybrid", robot)

    class OutputsOnly:
        def actuate(self, outputs: SafeOutputs) -> None:
            pass

    with pytest.raises(GuardInputError, match="safety_readings"):
        guard(ctl, [], kinematics=robot, actuators=OutputsOnly(), channels=2)
    with pytest.raises(GuardInputError, match="actuate"):
        guard(ctl, [], kinematics=robot, actuators=object())  # type: ignore[arg-type]
    with pytest.raises(InvalidLimit, match="channels"):
        guard(ctl, [], kinematics=robot, channels=3)
    with pytest.raises(InvalidLimit, match="share_model"):
        guard(ctl, [], kinematics=robot, channels=2, share_model=True)
