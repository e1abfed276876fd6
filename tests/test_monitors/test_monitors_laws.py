"""Per monitor: a violation is detected within the stated latency, and never in the nominal
envelope below limit − tolerance; inside the tolerance band the monitor asks to reduce."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from monitors import (
    CartesianErrorMonitor,
    ContactForceMonitor,
    ElbowSpeedMonitor,
    FiniteValuesMonitor,
    ForceRateMonitor,
    IkJumpMonitor,
    JointErrorMonitor,
    JointLimitsConfig,
    JointLimitsMonitor,
    JointSpeedConfig,
    JointSpeedMonitor,
    Monitor,
    Observation,
    Reaction,
    SensorSanityMonitor,
    SingularityMonitor,
    TcpSpeedMonitor,
    TorqueLimitConfig,
    TorqueLimitMonitor,
    WatchdogMonitor,
    WorkspaceMonitor,
)

DT = 1e-3  # control period [s]


@dataclass
class Law:
    """How to put the measured value ``v`` of one monitor into an observation."""

    name: str
    make: Callable[[Any], Monitor]
    put: Callable[[Observation, float, Any], Observation]
    limit: float
    tol: float
    stop: Reaction
    above: bool = True  # False: the value must stay above the limit
    vmax: float = math.inf  # largest representable value (angles wrap at π)


def _force(o, v, r):
    return o._replace(force=[-v, 0.0, 0.0], force_norm=v, force_prev=[-v, 0.0, 0.0])


def _cart_pos(o, v, r):
    # (the observation computes the pose error: tests/test_monitors/test_monitors_observation.py)
    return o._replace(position_error=v)


def _cart_rot(o, v, r):
    return o._replace(orientation_error=v)


def _joint_err(o, v, r):
    ik = list(o.q)
    ik[2] += v
    return o._replace(ik_reference=ik)


def _joint_speed(o, v, r):
    return o._replace(dq=[0.0, v, 0.0, 0.0, 0.0, 0.0])


def _joint_lim(o, v, r):
    q = list(o.q)
    q[1] = float(r.limits.lower[1]) + v
    return o._replace(q=q)


def _torque(o, v, r):
    return o._replace(tau_request=[0.0, v * float(r.limits.torque[1]), 0.0, 0.0, 0.0, 0.0])


def _wrist(o, v, r):
    q = list(o.q)
    q[4] = math.asin(min(1.0, v))
    return o._replace(q=q)


def _ws(o, v, r):
    p = list(o.tool_position)
    p[2] = v
    return o._replace(tool_position=p)


LAWS = [
    Law("contact_force", lambda r: ContactForceMonitor(), _force, 110.0, 25.0, Reaction.STOP1),
    Law("cartesian_position", lambda r: CartesianErrorMonitor(), _cart_pos, 0.06, 0.02,
        Reaction.STOP0),
    Law("cartesian_orientation", lambda r: CartesianErrorMonitor(), _cart_rot,
        math.radians(25), math.radians(3), Reaction.STOP0, vmax=3.1),
    Law("joint_error", lambda r: JointErrorMonitor(), _joint_err, 0.35, math.radians(5),
        Reaction.STOP0, vmax=3.1),
    Law("joint_speed", lambda r: JointSpeedMonitor(JointSpeedConfig(tuple(r.limits.velocity))),
        _joint_speed, 2.5, math.radians(1.15), Reaction.STOP0),
    Law("tcp_speed", lambda r: TcpSpeedMonitor(), lambda o, v, r: o._replace(tcp_speed=v),
        1.0, 0.05, Reaction.STOP0),
    Law("elbow_speed", lambda r: ElbowSpeedMonitor(), lambda o, v, r: o._replace(elbow_speed=v),
        1.0, 0.05, Reaction.STOP0),
    Law("joint_limits",
        lambda r: JointLimitsMonitor(JointLimitsConfig(tuple(r.limits.lower),
                                                       tuple(r.limits.upper))),
        _joint_lim, math.radians(5), math.radians(5), Reaction.STOP0, above=False),
    Law("singularity_wrist", lambda r: SingularityMonitor(), _wrist,
        math.sin(math.radians(5)), 0.5 * math.sin(math.radians(5)), Reaction.STOP2, above=False),
    Law("workspace_floor", lambda r: WorkspaceMonitor(), _ws, 0.0, 0.04, Reaction.STOP1,
        above=False),
]  # fmt: skip


def _run(mon: Monitor, obs: Observation, cycles: int) -> list[Reaction]:
    """Feed the same situation for ``cycles`` steps (time advancing)."""
    out = []
    for k in range(cycles):
        o = obs._replace(t=obs.t + k * DT, stamp=obs.t + k * DT)
        out.append(mon.check(o).reaction)
    return out


def _cycles(mon: Monitor) -> int:
    return max(1, round(mon.latency(DT) / DT))


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.name)
@given(u=st.floats(0.0, 1.0))
def test_nominal_envelope_never_trips(law, u, robot, base_obs):
    mon = law.make(robot)
    v = u * (law.limit - law.tol) if law.above else law.limit + law.tol + u * 0.3
    reactions = _run(mon, law.put(base_obs, v, robot), _cycles(mon) + 2)
    assert set(reactions) == {Reaction.PASS}, (v, reactions)


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.name)
@given(u=st.floats(0.02, 0.98))
def test_tolerance_band_reduces(law, u, robot, base_obs):
    mon = law.make(robot)
    v = law.limit - law.tol + u * law.tol if law.above else law.limit + u * law.tol
    verdict = mon.check(law.put(base_obs, v, robot))
    assert verdict.reaction == Reaction.LIMIT, (v, verdict)
    assert 0.0 < verdict.scale <= 1.0
    assert verdict.monitor_id == mon.monitor_id


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.name)
@given(over=st.floats(1e-3, 10.0))
def test_violation_detected_within_latency(law, over, robot, base_obs):
    mon = law.make(robot)
    if law.above:
        v = min(law.limit * (1.0 + over), law.vmax)
    else:
        v = law.limit - min(over, 0.999) * max(law.limit, 0.02) - 1e-3
    reactions = _run(mon, law.put(base_obs, v, robot), _cycles(mon))
    assert reactions[-1] == law.stop, (v, reactions)
    verdict = mon.check(law.put(base_obs, v, robot)._replace(t=base_obs.t + 1.0))
    assert verdict.reaction == law.stop
    assert verdict.reason


def test_finite_values_stops_category_0(base_obs):
    mon = FiniteValuesMonitor()
    assert mon.check(base_obs).reaction == Reaction.PASS
    bad = mon.check(base_obs._replace(finite=False, nonfinite="wrench"))
    assert bad.reaction == Reaction.STOP0
    assert "wrench" in bad.reason


@given(missed=st.integers(0, 200))
def test_watchdog_tolerates_twenty_missed_cycles(missed, base_obs):
    v = WatchdogMonitor().check(base_obs._replace(missed=missed))
    assert v.reaction == (Reaction.PASS if missed <= 20 else Reaction.STOP0)


@given(jump=st.floats(0.0, 6.0))
def test_ik_jump_detects_branch_flips(jump, base_obs):
    prev = list(base_obs.ik_reference)
    prev[3] -= jump
    prev[5] += jump
    v = IkJumpMonitor().check(base_obs._replace(ik_reference_prev=prev))
    assert v.reaction == (Reaction.PASS if jump <= 0.05 else Reaction.STOP2)


def test_unreachable_reference_holds(base_obs):
    v = JointErrorMonitor().check(base_obs._replace(ik_reference=None, ik_problem="unreachable"))
    assert v.reaction == Reaction.STOP2


def test_contact_force_per_axis(base_obs):
    from monitors import ContactForceConfig

    mon = ContactForceMonitor(ContactForceConfig(max_axis=(110.0, 30.0, 110.0)))
    o = base_obs._replace(force=[-15.0, 40.0, 0.0], force_norm=math.hypot(15, 40))
    v = mon.check(o)
    assert v.reaction == Reaction.STOP1
    assert v.limit == 30.0
    assert "F_y" in v.reason


class TestSensorSanity:
    def _seq(self, base_obs, forces, stamps=None):
        mon = SensorSanityMonitor()
        out, prev = [], None
        for k, f in enumerate(forces):
            t = base_obs.t + k * DT
            stamp = t if stamps is None else stamps[k]
            o = base_obs._replace(
                t=t, stamp=stamp, force=list(f), force_norm=float(np.linalg.norm(f)),
                force_prev=prev,
            )  # fmt: skip
            out.append(mon.check(o))
            prev = list(f)
        return mon, out

    def test_nominal_contact_with_small_noise_passes(self, base_obs):
        rng = np.random.default_rng(0)
        forces = [[-15.0 + rng.normal(0, 0.3), rng.normal(0, 0.3), 0.0] for _ in range(300)]
        _, out = self._seq(base_obs, forces)
        assert {v.reaction for v in out} == {Reaction.PASS}

    def test_free_space_zeros_are_not_frozen(self, base_obs):
        _, out = self._seq(base_obs, [[0.0, 0.0, 0.0]] * 100)
        assert {v.reaction for v in out} == {Reaction.PASS}

    def test_frozen_in_contact_within_latency(self, base_obs):
        mon, out = self._seq(base_obs, [[-14.0, 0.5, 0.0]] * 12)
        first = next(k for k, v in enumerate(out) if v.reaction == Reaction.STOP1)
        assert first + 1 <= round(mon.latency(DT) / DT)
        assert "frozen" in out[first].reason

    def test_stale_within_deadline(self, base_obs):
        stamps = [base_obs.t] * 10
        _, out = self._seq(base_obs, [[-15.0 + 0.01 * k, 0, 0] for k in range(10)], stamps)
        first = next(k for k, v in enumerate(out) if v.reaction == Reaction.STOP1)
        assert first == 6  # age 6 ms > 5 ms deadline
        assert "old" in out[first].reason

    def test_spike_and_range_and_noise(self, base_obs):
        _, out = self._seq(base_obs, [[-15.0, 0, 0], [-15.0, 80.0, 0], [-15.0, 0.5, 0]])
        assert out[1].reaction == Reaction.PASS
        assert out[2].reaction == Reaction.STOP1 and "spike" in out[2].reason
        # a real impact that stays is not a spike, nor one that peaks for one sample
        _, out = self._seq(base_obs, [[0.0, 0, 0], [0.0, 0, 0], [-92.0, 0, 0], [-12.0, 0, 0]])
        assert {v.reaction for v in out} == {Reaction.PASS}
        # a spike in free space that comes back to 0 is one
        _, out = self._seq(base_obs, [[0.0, 0, 0], [0.0, 0, 0], [-92.0, 0, 0], [0.0, 0, 0]])
        assert out[3].reaction == Reaction.STOP1 and "spike" in out[3].reason
        _, out = self._seq(base_obs, [[0.0, 0, 0], [-80.0, 0, 0], [-90.0, 0, 0], [-95.0, 0, 0]])
        assert {v.reaction for v in out} == {Reaction.PASS}
        _, out = self._seq(base_obs, [[-600.0, 0, 0]])
        assert out[0].reaction == Reaction.STOP1 and "range" in out[0].reason
        rng = np.random.default_rng(1)
        forces = [[-15.0 + rng.normal(0, 8.0), rng.normal(0, 8.0), 0.0] for _ in range(80)]
        mon, out = self._seq(base_obs, forces)
        first = next(k for k, v in enumerate(out) if v.reaction == Reaction.STOP1)
        assert first + 1 <= round(mon.latency(DT) / DT)


@given(rate=st.floats(0.0, 100_000.0))
def test_force_rate_ramp(rate, base_obs):
    """A force ramp at ``rate`` [N/s]: graded UR-style once the window is full."""
    mon = ForceRateMonitor()
    n = round(mon.latency(DT) / DT)
    out = []
    for k in range(n + 3):
        f = 15.0 + rate * k * DT
        out.append(mon.check(base_obs._replace(t=k * DT, force=[-f, 0.0, 0.0], force_norm=f)))
    if rate <= 15_000.0 * (1 - 1e-9):
        assert {v.reaction for v in out} == {Reaction.PASS}
    elif rate > 20_000.0 * (1 + 1e-9):
        assert out[n - 1].reaction == Reaction.STOP1
    elif 15_000.0 * (1 + 1e-9) < rate <= 20_000.0 * (1 - 1e-9):
        assert out[n - 1].reaction == Reaction.LIMIT


@given(ratio=st.floats(0.0, 5.0), cycles=st.integers(1, 400))
def test_torque_saturation_tolerated_for_the_stated_cycles(ratio, cycles, robot, base_obs):
    mon = TorqueLimitMonitor(TorqueLimitConfig(tuple(robot.limits.torque)))
    tau = [0.0, ratio * float(robot.limits.torque[1]), 0.0, 0.0, 0.0, 0.0]
    out = [mon.check(base_obs._replace(tau_request=tau)).reaction for _ in range(cycles)]
    if ratio <= 1.0 or cycles <= 200:
        assert set(out) == {Reaction.PASS}
    else:
        assert out[200] == Reaction.STOP1 and set(out[:200]) == {Reaction.PASS}
        assert round(mon.latency(DT) / DT) >= 200 + 1
