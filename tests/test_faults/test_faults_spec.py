"""Fault specs, the registry, and what each fault does to the hook values (no physics)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from controllers import CartesianReference, Puma560, RobotState, Wrench
from sim.faults import FAULT_KINDS, Fault, FaultSet, FaultSpecError, parse_fault_spec

DT = 1e-3
W0 = np.array([-15.0, 1.0, 2.0, 0.1, 0.2, 0.3])
Q0 = np.array([0.0, 0.8, -3.4, 0.0, 1.0, 0.0])
R = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
EXACT = {"atol": 0.0, "rtol": 0.0}  # pure arithmetic on the inputs: bit-exact


def _state(t, q=Q0):
    return RobotState(t, q, np.full(6, 0.1))


def _wrench(t, v=W0):
    return Wrench(np.asarray(v, float) + t, stamp=t)


def test_grammar_and_canonical_spec():
    f = parse_fault_spec("force_gain:gain=0.2@2-4")
    assert (f.kind, dict(f.params), f.t0, f.t1) == ("force_gain", {"gain": 0.2}, 2.0, 4.0)
    assert parse_fault_spec(f.spec) == f
    g = parse_fault_spec("wall_removed@3")
    assert g.t1 == math.inf and not g.active(2.99) and g.active(1e6)
    h = parse_fault_spec("force_nan")
    assert h.t0 == 0.0 and h.active(0.0)
    assert dict(parse_fault_spec("force_bias@1-2").params) == {"fx": 40.0, "fy": 0.0, "fz": 0.0}


@pytest.mark.parametrize(
    ("spec", "field", "text"),
    [
        ("nosuch@1-2", "kind", "force_gain"),
        ("force_gain:gain=abc@1-2", "gain", "not a number"),
        ("force_gain:gian=0.2@1-2", "gian", "valid: ['gain']"),
        ("force_gain:gain=20@1-2", "gain", "[0, 10]"),
        ("encoder_offset:joint=7@1-2", "joint", "[1, 6]"),
        ("encoder_offset:joint=1.5@1-2", "joint", "integer"),
        ("force_gain:gain=0.2@4-2", "window", "T0 < T1"),
        ("force_gain:gain=0.2@x-2", "window", "seconds"),
        ("force_gain:gain@1-2", "gain", "NAME=VALUE"),
        ("", "spec", "empty"),
        ("force_gain:gain=nan@1-2", "gain", "finite"),
    ],
)
def test_bad_specs_name_the_field(spec, field, text):
    with pytest.raises(FaultSpecError) as info:
        parse_fault_spec(spec)
    assert info.value.field == field
    assert text in str(info.value)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("kind", sorted(FAULT_KINDS))
def test_every_kind_has_a_valid_example_and_help(kind):
    k = FAULT_KINDS[kind]
    f = parse_fault_spec(k.example)
    assert f.kind == kind and f.t0 > 0 and f.t1 > f.t0
    assert k.help and k.category in {
        "force_sensor",
        "encoder",
        "actuator",
        "communication",
        "environment",
        "cell",
        "model",
    }
    for p in k.params:
        assert p.lo <= p.default <= p.hi and p.unit and p.help
    d = k.to_dict()
    assert d["name"] == kind and len(d["params"]) == len(k.params)


def test_registry_covers_the_issue():
    expected = {
        "force_dropout", "force_freeze", "force_bias", "force_gain", "force_spike",
        "force_noise", "force_nan", "encoder_offset", "encoder_stuck", "torque_loss",
        "torque_saturation", "torque_runaway", "comm_delay", "packet_loss",
        "reference_freeze", "wall_shift", "wall_removed", "obstacle", "payload",
        "stop_demand", "presence",
        "encoder2_offset", "torque_sensor_bias", "sto_stuck", "brake_not_holding",
        "controller_hang", "power_loss",
    }  # fmt: skip
    assert set(FAULT_KINDS) == expected


def _measure(fs, n=20, start=0.0):
    out = []
    for k in range(n):
        t = start + k * DT
        out.append(fs.measurement(t, _state(t), _wrench(t)))
    return out


def test_dropout_holds_value_and_stamp_then_recovers():
    fs = FaultSet(["force_dropout@0.005-0.010"])
    out = _measure(fs)
    held = out[5][1]
    for k in range(5, 10):
        np.testing.assert_allclose(out[k][1].vector, held.vector, **EXACT)
        assert out[k][1].stamp == pytest.approx(0.005, abs=1e-12)
    assert out[10][1].stamp == pytest.approx(0.010, abs=1e-12)


def test_freeze_holds_value_with_fresh_stamps():
    out = _measure(FaultSet(["force_freeze@0.005-0.010"]))
    for k in range(6, 10):
        np.testing.assert_allclose(out[k][1].vector, out[5][1].vector, **EXACT)
        assert out[k][1].stamp == pytest.approx(k * DT, abs=1e-12)


@given(gain=st.floats(0.0, 10.0), fx=st.floats(-500.0, 500.0))
def test_bias_and_gain_compose_in_order(gain, fx):
    fs = FaultSet([f"force_gain:gain={gain!r}@0-1", f"force_bias:fx={fx!r}@0-1"])
    _, w = fs.measurement(0.5, _state(0.5), _wrench(0.5))
    expected = (W0 + 0.5) * gain + np.array([fx, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(w.vector, expected, atol=1e-9, rtol=1e-12)


def test_nan_noise_spike_are_seeded_and_windowed():
    _, w = FaultSet(["force_nan@0-1"]).measurement(0.5, _state(0.5), _wrench(0.5))
    assert not w.finite
    a = _measure(FaultSet(["force_noise:sigma=5@0-1"], seed=3))
    b = _measure(FaultSet(["force_noise:sigma=5@0-1"], seed=3))
    c = _measure(FaultSet(["force_noise:sigma=5@0-1"], seed=4))
    assert all(np.array_equal(x[1].vector, y[1].vector) for x, y in zip(a, b, strict=True))
    assert not all(np.array_equal(x[1].vector, y[1].vector) for x, y in zip(a, c, strict=True))
    spikes = _measure(FaultSet(["force_spike:amplitude=100,rate=1000@0-1"]), n=50)
    jumps = [np.linalg.norm(w.force - (W0[:3] + k * DT)) for k, (_, w) in enumerate(spikes)]
    assert all(j == pytest.approx(0.0, abs=1e-9) or j == pytest.approx(100.0, rel=1e-9)
               for j in jumps)  # fmt: skip
    assert sum(j > 1 for j in jumps) == 50  # rate·Δt = 1: every cycle
    outside = FaultSet(["force_noise:sigma=5@1-2"]).measurement(0.5, _state(0.5), _wrench(0.5))
    np.testing.assert_allclose(outside[1].vector, W0 + 0.5, **EXACT)


def test_encoder_offset_and_stuck():
    s, _ = FaultSet(["encoder_offset:joint=3,offset=0.2@0-1"]).measurement(
        0.1, _state(0.1), _wrench(0.1)
    )
    np.testing.assert_allclose(s.q - Q0, [0, 0, 0.2, 0, 0, 0], atol=1e-15, rtol=0)
    fs = FaultSet(["encoder_stuck:joint=1@0.005-1"])
    for k in range(10):
        t = k * DT
        s, _ = fs.measurement(t, _state(t, Q0 + t), _wrench(t))
        if k >= 5:
            assert s.q[0] == pytest.approx(0.005, abs=1e-15) and s.dq[0] == 0.0
            assert s.q[1] == pytest.approx(0.8 + t, abs=1e-15)


def test_actuator_faults():
    tau = np.array([10.0, 150.0, -50.0, 5.0, 5.0, 5.0])
    out = FaultSet(["torque_loss:joint=2@0-1"]).command(0.5, tau)
    np.testing.assert_allclose(out, [10.0, 0.0, -50.0, 5.0, 5.0, 5.0], **EXACT)
    sat_set = FaultSet(["torque_saturation:fraction=0.1@0-1"])
    sat_set.plant(0.5, SimpleNamespace(torque_limits=Puma560().limits.torque))  # type: ignore[arg-type]
    sat = sat_set.command(0.5, tau)
    assert abs(sat[1]) == pytest.approx(18.64, rel=1e-12) and sat[0] == 9.76
    run = FaultSet(["torque_runaway:joint=3,torque=100,rate=1000@0.1-1"])
    assert run.command(0.15, tau)[2] == pytest.approx(-50.0 + 50.0, abs=1e-9)
    assert run.command(0.5, tau)[2] == pytest.approx(-50.0 + 100.0, abs=1e-9)
    np.testing.assert_allclose(run.command(0.05, tau), tau, **EXACT)


def test_delay_hands_out_old_samples_with_their_stamps():
    fs = FaultSet(["comm_delay:delay=0.005@0.010-1"])
    out = _measure(fs, n=20)
    for k in range(10, 20):
        assert out[k][1].stamp == pytest.approx((k - 5) * DT, abs=1e-12)


def test_packet_loss_and_reference_freeze():
    fs = FaultSet(["packet_loss:probability=1@0.1-0.2"])
    assert fs.delivered(0.05) and not fs.delivered(0.15) and fs.delivered(0.25)
    half = FaultSet(["packet_loss:probability=0.5@0-10"], seed=1)
    lost = sum(not half.delivered(k * DT) for k in range(2000))
    assert 900 < lost < 1100
    fr = FaultSet(["reference_freeze@0.1-0.2"])
    refs = [CartesianReference([0.6, 0.1 * k, 0.6], R, velocity=[0, 1, 0, 0, 0, 0])
            for k in range(4)]  # fmt: skip
    assert fr.reference(0.05, refs[0]) is refs[0]
    held = fr.reference(0.10, refs[1])
    assert fr.reference(0.15, refs[2]) is held
    np.testing.assert_allclose(held.position, refs[1].position, **EXACT)
    assert np.all(held.velocity == 0)
    assert fr.reference(0.25, refs[3]) is refs[3]


class FakePlant:
    def __init__(self) -> None:
        self.wall_x: float | None = 0.61
        self.walls: list[float | None] = []
        self.obstacles: list[object] = []
        self.payloads: list[float] = []

    def set_wall(self, x):
        self.wall_x = x
        self.walls.append(x)

    def set_obstacle(self, center, radius=0.05):
        self.obstacles.append(None if center is None else (tuple(center), radius))

    def set_payload(self, mass):
        self.payloads.append(mass)

    def tool_pose(self):
        T = np.eye(4)
        T[:3, 3] = (0.6, 0.0, 0.6)
        return T

    def tool_velocity(self):
        return np.array([0.0, 0.2, 0.0, 0.0, 0.0, 0.0])


def test_environment_and_model_faults():
    p = FakePlant()
    fs = FaultSet(["wall_shift:dx=-0.05,speed=0.1@0.1-0.8", "payload:mass=5@0.2-0.3",
                   "obstacle:ahead=0.01,radius=0.02@0.1-0.2"])  # fmt: skip
    for k in range(1000):
        fs.plant(k * DT, p)
    walls = [w for w in p.walls if w is not None]
    assert min(walls) == pytest.approx(0.56, abs=1e-12) and walls[-1] == pytest.approx(0.61)
    assert np.all(np.diff(walls[:-1]) <= 0) and walls[1] - walls[0] > -0.1 * DT - 1e-12
    assert p.payloads == [5.0, 0.0]
    (center, radius), removed = p.obstacles
    assert removed is None and radius == 0.02
    np.testing.assert_allclose(center, (0.6, 0.03, 0.6), atol=1e-12, rtol=0)
    q = FakePlant()
    gone = FaultSet(["wall_removed@0.1-0.2"])
    for k in range(300):
        gone.plant(k * DT, q)
    assert q.walls == [None, 0.61]


def test_fault_set_repr_and_values():
    fs = FaultSet([Fault("force_gain", {"gain": 0.5}, 1.0, 2.0)], seed=9)
    assert "force_gain:gain=0.5@1-2" in repr(fs) and "seed=9" in repr(fs)
