"""The guard's fast paths give what the straightforward paths give.

1. Per monitor: ``quick`` (None for a pass, the verdict built only on demand by ``passed``)
   against ``check``, on random observation sequences (stateful monitors fed the same
   sequence twice, in two instances).
2. The guard's own model evaluation (the default: its own copy of the model, FK/Jacobian/RNEA)
   against ``share_model=True`` (the controller's model terms reused), on a recorded
   closed-loop run with a random fault-like perturbation: the same safe states, events and
   verdicts at every step, the same torques until a reaction begins.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import CartesianReference, Puma560, RobotState, Wrench
from controllers.schemes import make_scheme
from monitors import (
    GuardInputError,
    ObservationBuilder,
    Reaction,
    SafeState,
    default_monitors,
    guard,
)

ROBOT = Puma560()
DT = 1e-3  # control period [s]
Q0 = np.array([0.0, 0.80, -3.42, 0.0, 1.04, 0.0])  # a regular wall-pressing pose [rad]
#: Shared and independent model evaluations are the same Pinocchio model by different
#: algorithms (CRBA + NLE vs RNEA): only round-off separates the measured values.
MEASURED_ATOL = 1e-9  # [unit of each monitor's value: N, N·m, m, rad, m/s]
MEASURED_RTOL = 1e-9  # [-]
TORQUE_ATOL = 1e-9  # [N·m] the same controller calls, round-off only
TORQUE_RTOL = 1e-9  # [-]


def _rot(axis: int, a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    i, j = [k for k in range(3) if k != axis]
    r = np.eye(3)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


step = st.fixed_dictionaries(
    {
        "dq_scale": st.sampled_from([0.0, 0.3, 1.0, 3.0]),
        "dq_seed": st.integers(0, 2**16),
        "q_jump": st.sampled_from([0.0, 0.0, 0.001, 0.05, 0.3, 2.0]),
        "force": st.floats(-600.0, 600.0),
        "repeat_force": st.booleans(),
        "moment": st.floats(-60.0, 60.0),
        "ref_offset": st.floats(-0.1, 0.1),
        "ref_tilt": st.floats(-0.8, 0.8),
        "stale": st.booleans(),
        "gap": st.sampled_from([1, 1, 1, 2, 25]),
        "tau": st.floats(-400.0, 400.0),
    }
)


@settings(deadline=None)
@given(steps=st.lists(step, min_size=2, max_size=12))
def test_quick_and_passed_give_what_check_gives(steps):
    builder = ObservationBuilder(ROBOT, DT)
    plain, fast = default_monitors(ROBOT), default_monitors(ROBOT)
    t, q, force = 0.0, Q0.copy(), np.array([-15.0, 0.0, 0.0])
    T0 = ROBOT.fk(Q0)
    for k, s in enumerate(steps):
        t += s["gap"] * DT
        rng = np.random.default_rng(s["dq_seed"])
        q = q + s["q_jump"] * rng.uniform(-1.0, 1.0, 6)
        dq = s["dq_scale"] * rng.uniform(-1.0, 1.0, 6)
        if not s["repeat_force"]:
            force = np.array([s["force"], 0.1 * k, 0.0])
        w = Wrench([*force, s["moment"], 0.0, 0.0], stamp=t - (0.01 if s["stale"] else 0.0))
        ref = CartesianReference(
            T0[:3, 3] + np.array([0.0, s["ref_offset"], 0.0]),
            T0[:3, :3] @ _rot(k % 3, s["ref_tilt"]),
            wrench=[15.0, 0, 0, 0, 0, 0],
        )
        obs = builder.build(RobotState(t, q, dq), ref, w)
        builder.tau_applied = np.full(6, s["tau"])
        builder.tau_request = [s["tau"] * (k % 2 + 0.5)] * 6
        assert obs.finite
        for a, b in zip(plain, fast, strict=True):
            expected = a.check(obs)
            quick = b.quick(obs)  # type: ignore[attr-defined]
            got = b.passed(obs) if quick is None else quick  # type: ignore[attr-defined]
            assert got == expected, (a.monitor_id, k)
            if quick is None:
                assert expected.reaction == Reaction.PASS, (a.monitor_id, expected)


# ---- the guard: shared model terms vs the guard's own evaluation -----------------------


@functools.cache
def recorded() -> list[tuple[Any, Any, Any]]:
    """The controller inputs of 0.9 s of the nominal modified-hybrid task (it makes contact)."""
    from sim.plant import Plant, PlantConfig
    from sim.replay import record_inputs
    from sim.task import make_task

    plant, task = Plant(PlantConfig()), make_task("modified-hybrid")
    plant.reset(task.q0)
    inputs: list[tuple[Any, Any, Any]] = list(
        record_inputs(plant, make_scheme("modified-hybrid", ROBOT), task, 0.9)
    )
    return inputs


#: After a reaction began the two modes' controllers differ slightly (see GuardConfig): these
#: monitors judge the controller's output (the torque request, the residual's applied torque).
_OUTPUT_DEPENDENT = frozenset({"torque_limit", "sensor_sanity"})


def _perturbed(inputs, kind: str, k0: int, size: float):
    """The inputs with a fault-like change from step ``k0`` on."""
    out = []
    for k, (s, r, w) in enumerate(inputs):
        if k >= k0:
            v = w.vector.copy()
            if kind == "force_bias":
                v[0] -= size * 200.0
            elif kind == "spike" and k == k0:
                v[0] -= 100.0
            elif kind == "nan" and k == k0:
                v[2] = math.nan
            elif kind == "speed":
                s = RobotState(s.t, s.q, s.dq * (1.0 + 10.0 * size))
            elif kind == "reference_jump":
                r = CartesianReference(
                    r.position + np.array([0.0, 0.1 * size, 0.0]),
                    r.rotation,
                    r.velocity,
                    r.acceleration,
                    r.wrench,
                )
            w = Wrench(v, stamp=(w.stamp - 0.02) if kind == "stale" else w.stamp)
        out.append((s, r, w))
    return out


@settings(deadline=None, max_examples=12)
@given(
    kind=st.sampled_from(
        ["none", "force_bias", "spike", "nan", "speed", "reference_jump", "stale"]
    ),
    k0=st.integers(100, 850),
    size=st.floats(0.05, 1.0),
)
def test_shared_model_terms_give_the_same_verdicts_reactions_and_events(kind, k0, size):
    inputs = _perturbed(recorded(), kind, k0, size)
    own = guard(make_scheme("modified-hybrid", ROBOT), default_monitors(ROBOT), kinematics=ROBOT)
    shared = guard(
        make_scheme("modified-hybrid", ROBOT),
        default_monitors(ROBOT),
        kinematics=ROBOT,
        share_model=True,
    )
    assert shared.shares_model and not own.shares_model
    reacted = False
    t_react = math.inf
    for s, r, w in inputs:
        a = shared.compute(s, r, w)
        b = own.compute(s, r, w)
        assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
        assert shared.safe_state == own.safe_state, s.t
        same = [
            (v.monitor_id, v.reaction, v.measured)
            for v in shared.verdicts
            if not reacted or v.monitor_id not in _OUTPUT_DEPENDENT
        ]
        ref = [
            (v.monitor_id, v.reaction, v.measured)
            for v in own.verdicts
            if not reacted or v.monitor_id not in _OUTPUT_DEPENDENT
        ]
        assert [x[:2] for x in same] == [x[:2] for x in ref], s.t
        np.testing.assert_allclose(
            [x[2] for x in same], [x[2] for x in ref], atol=MEASURED_ATOL, rtol=MEASURED_RTOL
        )
        if not reacted:  # the same controller calls until a reaction begins (see GuardConfig)
            if shared.safe_state == SafeState.RUN:
                np.testing.assert_allclose(a, b, atol=TORQUE_ATOL, rtol=TORQUE_RTOL)
            else:
                reacted, t_react = True, s.t

    def events(g):
        return [
            (e.t, e.monitor_id, e.reaction)
            for e in g.events
            if e.t <= t_react or e.monitor_id not in _OUTPUT_DEPENDENT
        ]

    assert events(shared) == events(own)
    if kind in ("spike", "nan", "stale"):
        assert shared.events, kind  # the perturbation is a fault the monitors see


class _Counting:
    """The Puma's model, counting the guard's own evaluations of it."""

    def __init__(self) -> None:
        self.calls = 0
        self.limits, self.description = ROBOT.limits, ROBOT.description
        self.jacobian, self.ik, self.elbow_position = ROBOT.jacobian, ROBOT.ik, ROBOT.elbow_position
        self.ik_near_reference = ROBOT.ik_near_reference
        self.name, self.family, self.gravity = ROBOT.name, ROBOT.family, ROBOT.gravity
        self.mass_matrix, self.nonlinear_effects = ROBOT.mass_matrix, ROBOT.nonlinear_effects

    def fk(self, q):
        self.calls += 1
        return ROBOT.fk(q)

    def fk_jacobian(self, q):
        self.calls += 1
        return ROBOT.fk_jacobian(q)

    def inverse_dynamics(self, q, dq, ddq):
        self.calls += 1
        return ROBOT.inverse_dynamics(q, dq, ddq)

    def compiled_model(self):
        """The compiled model, counting the steps it evaluates the model itself."""
        from controllers.kernels.model_kernel import H_SHARED

        model = ROBOT.compiled_model()
        observe = model.observe

        def counted(*args):
            hist = args[7]
            if hist[H_SHARED] == 0.0:  # not the controller's terms: its own FK, J, RNEA
                self.calls += 1
            return observe(*args)

        model.observe = counted
        return model


class _StaleTerms:
    """A controller whose published terms belong to another state (a copy of q)."""

    def __init__(self) -> None:
        self.inner = make_scheme("modified-hybrid", ROBOT)

    @property
    def step_terms(self):
        t = self.inner.step_terms
        if t is None:
            return None
        return type(
            "T", (), {"q": t.q.copy(), "dq": t.dq, "T": t.T, "J": t.J, "M": t.M, "nle": t.nle}
        )

    def compute(self, s, r, w):
        return self.inner.compute(s, r, w)

    def reset(self) -> None:
        self.inner.reset()


@pytest.mark.parametrize(
    ("make", "share", "evaluates"),
    [
        (lambda: make_scheme("modified-hybrid", ROBOT), False, True),  # the default: own model
        (lambda: make_scheme("modified-hybrid", ROBOT), True, False),  # opt-in: terms reused
        (_StaleTerms, True, True),  # terms not of this state: identity check fails
    ],
)
def test_the_guard_evaluates_its_own_model_unless_sharing_is_opted_in(make, share, evaluates):
    kin = _Counting()
    g = guard(make(), default_monitors(kin), kinematics=kin, share_model=share)
    assert g.model is not kin and isinstance(g.model, _Counting)  # the guard's own copy
    for s, r, w in recorded()[:50]:
        g.compute(s, r, w)
    assert g.events == []
    assert kin.calls == 0  # never the model it was given (the controller's)
    # own evaluation (FK, Jacobian, RNEA and IK in one compiled call) at every step
    assert g.model.calls == (50 if evaluates else 0)


def test_sharing_needs_a_controller_that_publishes_its_terms():
    class Plain:
        def compute(self, s, r, w):
            return np.zeros(6)

        def reset(self) -> None:
            pass

    with pytest.raises(GuardInputError, match="step_terms"):
        guard(Plain(), [], kinematics=ROBOT, share_model=True)
