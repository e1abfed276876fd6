"""The compiled model (the guard's own channel) against Pinocchio's, on every built-in arm.

Two implementations of one rigid-body model from one description: the forward kinematics, the
Jacobian, the elbow point, the recursive Newton–Euler torques and the IK of a reference must
agree to round-off; the interpreted kernel (``py_func``) is the compiled one's reference.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import robot, robot_names
from controllers.kernels import jit
from controllers.kernels import model_kernel as mk

ARMS = {name: robot(name) for name in robot_names()}
#: Poses, Jacobians and points: round-off of lengths ≲ 1.5 m and unit rotations [m], [-].
KINEMATICS_ATOL = 1e-12
#: Torques: |τ| ≲ 10³ N·m of sums of products over six links [N·m].
TORQUE_ATOL = 1e-9
TORQUE_RTOL = 1e-12
#: IK: the same compiled closed form on the same floats [rad].
IK_ATOL = 1e-12

unit = st.floats(-1.0, 1.0, allow_nan=False)
vec6 = st.tuples(*[unit] * 6).map(np.array)


def _observe(arm, q, dq, ddq, wrench, tau, shared=False, fn=None):  # type: ignore[no-untyped-def]
    model = arm.compiled_model()
    T_ref = arm.fk(q + 0.01)
    hist = np.zeros(mk.HIST)
    hist[mk.H_DQ_PREV : mk.H_DQ_PREV + 6] = dq - ddq * 1e-3
    hist[mk.H_TAU : mk.H_TAU + 6] = tau
    hist[mk.H_INV_DT] = 1e3
    hist[mk.H_RESIDUAL] = 1.0
    if shared:
        hist[mk.H_SHARED] = 1.0
        T, J = arm.fk_jacobian(q)
        M, nle = arm.mass_matrix(q), arm.nonlinear_effects(q, dq)
    else:
        T, J, M, nle = np.empty((4, 4)), np.empty((6, 6)), np.zeros((6, 6)), np.zeros(6)
    out = np.empty(mk.OUT)
    R, p = np.ascontiguousarray(T_ref[:3, :3]), np.ascontiguousarray(T_ref[:3, 3])
    status = (fn or model.observe)(
        model.mp, model.ikp, q, dq, wrench, R, p, hist, T, J, M, nle, out
    )
    return status, T, J, out, (R, p), hist


@pytest.mark.parametrize("name", sorted(ARMS))
@settings(max_examples=40, deadline=None)
@given(u=vec6, dq=vec6, ddq=vec6, w=vec6, tau=vec6)
def test_compiled_model_agrees_with_pinocchio(name, u, dq, ddq, w, tau):  # type: ignore[no-untyped-def]
    arm = ARMS[name]
    lo, hi = arm.limits.lower, arm.limits.upper
    q = lo + (hi - lo) * (0.1 + 0.4 * (u + 1.0))  # inside the limits
    ddq, w, tau = 3.0 * ddq, 20.0 * w, 10.0 * tau
    status, T, J, out, (R, p), hist = _observe(arm, q, dq, ddq, w, tau)
    T0, J0 = arm.fk_jacobian(q)
    np.testing.assert_allclose(T, T0, atol=KINEMATICS_ATOL, rtol=0)
    np.testing.assert_allclose(J, J0, atol=KINEMATICS_ATOL, rtol=0)
    np.testing.assert_allclose(
        out[mk.O_ELBOW : mk.O_ELBOW + 3], arm.elbow_position(q), atol=KINEMATICS_ATOL, rtol=0
    )
    accel = (dq - (dq - ddq * 1e-3)) * 1e3  # the kernel's own Δq̇/Δt
    expected = arm.inverse_dynamics(q, dq, accel) - tau - J0.T @ w
    got = out[mk.O_RESIDUAL : mk.O_RESIDUAL + 6]
    np.testing.assert_allclose(got, expected, atol=TORQUE_ATOL, rtol=TORQUE_RTOL)
    assert out[mk.O_SCALE] == pytest.approx(np.abs(J0.T @ w).max(), abs=TORQUE_ATOL)
    np.testing.assert_array_equal(hist[mk.H_DQ_PREV : mk.H_DQ_PREV + 6], dq)  # kept for the next
    assert status == mk.IK_SOLVED
    np.testing.assert_allclose(
        out[mk.O_IK : mk.O_IK + 6], arm.ik_near_reference(R, p, q), atol=IK_ATOL, rtol=0
    )


@pytest.mark.parametrize("name", ["puma560", "ur5e", "kr6r700sixx"])
def test_shared_terms_give_the_same_residual_and_the_interpreted_kernel_the_same_answer(name):  # type: ignore[no-untyped-def]
    arm = ARMS[name]
    rng = np.random.default_rng(3)
    q = rng.uniform(arm.limits.lower, arm.limits.upper) * 0.5
    dq, ddq, w, tau = (rng.normal(size=6) for _ in range(4))
    _, _, _, own, _, _ = _observe(arm, q, dq, ddq, w, tau)
    _, _, _, shared, _, _ = _observe(arm, q, dq, ddq, w, tau, shared=True)
    np.testing.assert_allclose(shared, own, atol=TORQUE_ATOL, rtol=TORQUE_RTOL)
    if not jit.ENABLED:
        pytest.skip("compiled kernels are switched off: the kernel is its interpreted form")
    _, _, _, interp, _, _ = _observe(arm, q, dq, ddq, w, tau, fn=mk.observe.py_func)
    np.testing.assert_allclose(interp, own, atol=TORQUE_ATOL, rtol=TORQUE_RTOL)


def test_an_unreachable_reference_is_asked_of_the_robot() -> None:
    arm = ARMS["ur5e"]
    model = arm.compiled_model()
    q = np.full(6, 0.3)
    hist = np.zeros(mk.HIST)
    out = np.empty(mk.OUT)
    far = np.array([10.0, 0.0, 0.0])  # [m]: out of reach
    args = (model.mp, model.ikp, q, np.zeros(6), np.zeros(6), np.eye(3), far, hist)
    status = model.observe(*args, np.empty((4, 4)), np.empty((6, 6)), np.zeros((6, 6)),
                           np.zeros(6), out)  # fmt: skip
    assert status == mk.IK_ASK
