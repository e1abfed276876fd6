"""The observation builder: the guard's own compiled model against Pinocchio's, the residual."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from controllers import CartesianReference, Puma560, RobotState, Wrench
from monitors import ObservationBuilder

DT = 1e-3  # [s]
ROBOT = Puma560()
#: The residual is exact arithmetic on the same model: only round-off remains [N·m].
RESIDUAL_ATOL = 1e-7
R_WALL = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])

#: The guard's compiled model and Pinocchio are two implementations of the same rigid-body
#: model: poses, Jacobians and points agree to round-off of lengths ≲ 1 m [m], [-].
KINEMATICS_ATOL = 1e-12
angles = st.lists(st.floats(-3.0, 3.0), min_size=6, max_size=6)


@given(q=angles, dq=angles)
def test_own_model_matches_pinocchio(q, dq):
    qa, dqa = np.array(q), np.array(dq)
    ref = CartesianReference(ROBOT.fk(qa)[:3, 3], ROBOT.fk(qa)[:3, :3])
    o = ObservationBuilder(ROBOT, DT).build(RobotState(0.0, qa, dqa), ref, Wrench())
    T, J = ROBOT.fk_jacobian(qa)
    np.testing.assert_allclose(o.tool_pose, T, atol=KINEMATICS_ATOL, rtol=0)
    np.testing.assert_allclose(o.tool_jacobian, J, atol=KINEMATICS_ATOL, rtol=0)
    np.testing.assert_allclose(
        o.elbow_position, ROBOT.elbow_position(qa), atol=KINEMATICS_ATOL, rtol=0
    )
    np.testing.assert_allclose(o.tool_twist, J @ dqa, atol=KINEMATICS_ATOL, rtol=0)


@given(
    dq=st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6),
    tau=st.lists(st.floats(-20.0, 20.0), min_size=6, max_size=6),
    fx=st.floats(-50.0, 50.0),
    bias=st.floats(-40.0, 40.0),
)
def test_residual_is_zero_when_sensor_actuators_and_model_agree(dq, tau, fx, bias):
    """One exact step of M q̈ + h = τ + Jᵀ F (q held): r = 0, and a sensor bias shows as −JᵀΔF."""
    q = np.array([0.0, 0.8, -3.4, 0.1, 1.0, 0.0])
    dq0, tau0 = np.array(dq), np.array(tau)
    F = np.array([fx, 0.0, 0.0, 0.0, 0.0, 0.0])
    M, J = ROBOT.mass_matrix(q), ROBOT.jacobian(q)
    ddq = np.linalg.solve(M, tau0 + J.T @ F - ROBOT.nonlinear_effects(q, dq0))
    dq1 = dq0 + ddq * DT
    ref = CartesianReference(ROBOT.fk(q)[:3, 3], ROBOT.fk(q)[:3, :3])
    b = ObservationBuilder(ROBOT, DT)
    b.build(RobotState(0.0, q, dq0), ref, Wrench(F, 0.0))
    b.tau_applied = tau0
    # the model is evaluated at q̇_k: correct for the velocity terms with h(q, q̇1) − h(q, q̇0)
    h_shift = ROBOT.nonlinear_effects(q, dq1) - ROBOT.nonlinear_effects(q, dq0)
    sensed = F + np.array([bias, 0.0, 0.0, 0.0, 0.0, 0.0])
    o = b.build(RobotState(DT, q, dq1), ref, Wrench(sensed, DT))
    assert o.residual is not None
    expected = h_shift - J.T @ (sensed - F)
    np.testing.assert_allclose(o.residual, expected, atol=RESIDUAL_ATOL, rtol=1e-9)
    assert o.residual_scale == pytest.approx(float(np.abs(J.T @ sensed).max()), abs=1e-9)


def test_observation_shares_kinematics_and_counts_missed_cycles():
    q = np.array([0.0, 0.8, -3.4, 0.1, 1.0, 0.0])
    dq = np.array([0.1, -0.2, 0.3, 0.0, 0.1, 0.0])
    T = ROBOT.fk(q)
    ref = CartesianReference(T[:3, 3], T[:3, :3])
    b = ObservationBuilder(ROBOT, DT)
    first = b.build(RobotState(0.0, q, dq), ref, Wrench(np.zeros(6), 0.0))
    assert first.missed == 0 and first.force_prev is None and first.elbow_speed == 0.0
    o = b.build(RobotState(0.025, q, dq), ref, Wrench(np.ones(6), 0.025))
    assert o.missed == 24 and o.dt == pytest.approx(0.025, abs=1e-15)
    twist = ROBOT.jacobian(q) @ dq
    np.testing.assert_allclose(o.tool_twist, twist, atol=KINEMATICS_ATOL, rtol=0)
    assert o.tcp_speed == pytest.approx(float(np.linalg.norm(twist[:3])), abs=KINEMATICS_ATOL)
    np.testing.assert_allclose(o.ik_reference, q, atol=1e-9, rtol=0)
    assert o.force_norm == pytest.approx(math.sqrt(3.0), abs=1e-15)
    bad = b.build(RobotState(0.026, q, np.full(6, np.nan)), ref, Wrench(np.zeros(6), 0.026))
    assert not bad.finite and bad.nonfinite == "dq"


def test_unreachable_reference_is_reported_not_raised():
    q = np.array([0.0, 0.8, -3.4, 0.1, 1.0, 0.0])
    far = CartesianReference(np.array([3.0, 0.0, 0.6]), R_WALL)
    o = ObservationBuilder(ROBOT, DT).build(RobotState(0.0, q, np.zeros(6)), far, Wrench())
    assert o.ik_reference is None and "IK" in o.ik_problem


#: acos((tr − 1)/2) at θ ≥ 0.01 rad: round-off of the trace (≈ 1e-16) / sin θ ≤ 1e-13 rad.
ANGLE_ATOL = 1e-9  # [rad]
POSITION_ATOL = 1e-12  # [m] a difference and a norm of values ≈ 1 m


@given(
    q=angles,
    axis=st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3).filter(
        lambda v: math.hypot(*v) > 0.1
    ),
    theta=st.floats(0.01, 3.0),
    offset=st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3),
)
def test_pose_error_is_the_distance_and_the_rotation_angle_to_the_reference(q, axis, theta, offset):
    """The reference is the tool pose turned by θ about an axis and moved by an offset."""
    q = np.array(q)
    T = ROBOT.fk(q)
    k = np.array(axis) / np.linalg.norm(axis)
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    turn = np.eye(3) + math.sin(theta) * K + (1.0 - math.cos(theta)) * (K @ K)  # Rodrigues
    ref = CartesianReference(T[:3, 3] + np.array(offset), T[:3, :3] @ turn)
    o = ObservationBuilder(ROBOT, DT).build(RobotState(0.0, q, np.zeros(6)), ref, Wrench())
    assert o.position_error == pytest.approx(
        float(np.linalg.norm(offset)), abs=POSITION_ATOL, rel=1e-12
    )
    assert o.orientation_error == pytest.approx(theta, abs=ANGLE_ATOL, rel=1e-9)
    np.testing.assert_allclose(o.tool_rotation, T[:3, :3], atol=1e-15, rtol=0)
    np.testing.assert_allclose(o.tool_position, T[:3, 3], atol=1e-15, rtol=0)


@given(dq=st.lists(st.floats(-0.5, 0.5), min_size=6, max_size=6), dp=st.floats(-0.02, 0.02))
def test_ik_of_the_reference_reused_from_the_hybrid_in_contact_equals_its_own(dq, dp):
    # The modified hybrid in contact solves IK(X_D) near q and publishes it in step_terms
    # (ik_reference_of = the reference object): the observation takes it instead of solving
    # again, and it must be the answer the observation would compute itself.
    from controllers import make_scheme

    q = np.array([0.0, 0.80, -3.42, 0.0, 1.04, 0.0])
    T = ROBOT.fk(q)
    ref = CartesianReference(
        T[:3, 3] + np.array([0.002, dp, -dp]), T[:3, :3], wrench=np.array([15.0, 0, 0, 0, 0, 0])
    )
    c = make_scheme("modified-hybrid", ROBOT)
    state = RobotState(0.0, q, np.array(dq))
    c.compute(state, ref, Wrench(np.array([-20.0, 0, 0, 0, 0, 0]), 0.0))  # contact made
    terms = c.step_terms
    assert c.in_contact and terms is not None and terms.ik_reference_of is ref
    reused = ObservationBuilder(ROBOT, DT).build(state, ref, Wrench(), terms)
    own = ObservationBuilder(ROBOT, DT).build(state, ref, Wrench())
    assert reused.ik_reference == own.ik_reference  # the same compiled solver, same inputs
    other = CartesianReference(ref.position, ref.rotation, wrench=ref.wrench)  # equal, not it
    assert ObservationBuilder(ROBOT, DT).build(state, other, Wrench(), terms).ik_reference == (
        own.ik_reference
    )
