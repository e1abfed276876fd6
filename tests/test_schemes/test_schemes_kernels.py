"""The compiled kernels (controllers.kernels): compiled against interpreted, and the hand-backs.

Each scheme's step is one function, compiled; its interpreted form (numba's ``py_func``) is
the reference here. What compiled code cannot do it asks for with a status (a pseudo-inverse
of a singular J, an IK solution off the closed form's regular path or outside the limits),
and the step is called again with the answer; these tests check that the compiled and the
interpreted step agree over sequences that take those hand-backs, that the IK kernel hands
the rare poses to the robot's general solver rather than answering them, and that the switch
works.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from controllers import Puma560, RobotState, Wrench
from controllers.kernels import jit
from controllers.robot.ik import WRIST_SINGULAR_EPS
from controllers.schemes import SCHEMES, make_scheme
from controllers.schemes.rotation import so3_exp, so3_log
from controllers.types import CartesianReference

pytestmark = pytest.mark.skipif(not jit.ENABLED, reason="compiled kernels are switched off")

# Same formulas in the same order for the IK: equal to a few ulps of angles ≤ 10³ rad [rad].
IK_ATOL = 1e-12
# Torques: the elimination differs from LAPACK's, |τ| ≲ 10³ N·m, cond J ≲ 10³ here [N·m], [-].
TORQUE_ATOL = 1e-8
TORQUE_RTOL = 1e-9
Q_REG = np.array([0.0, 0.80, -3.42, 0.0, 1.04, 0.0])  # the wall task's neighbourhood

angles = st.floats(-math.pi, math.pi, allow_nan=False)
joint_vec = st.tuples(*[angles] * 6).map(np.array)
unit = st.floats(-1.0, 1.0, allow_nan=False)


def test_the_kernels_thresholds_are_the_solvers() -> None:
    from controllers.kernels import ik_kernel
    from controllers.robot.ik_near import MAX_NEAR

    assert ik_kernel._WRIST_EPS == WRIST_SINGULAR_EPS
    assert ik_kernel._MAX_NEAR == MAX_NEAR


@given(q=joint_vec, dn=st.tuples(*[unit] * 6).map(np.array))
def test_ik_near_reference_equals_ik_near(q: np.ndarray, dn: np.ndarray) -> None:
    robot = Puma560()
    T = robot.fk(q)
    near = q + 0.2 * dn
    got = robot.ik_near_reference(T[:3, :3], T[:3, 3], near)
    np.testing.assert_allclose(got, robot.ik(T, near=near), atol=IK_ATOL, rtol=0.0)


@pytest.mark.parametrize(
    ("position", "near", "error"),
    [
        ([10.0, 0.0, 0.0], Q_REG, "UnreachablePose"),
        ([math.nan, 0.0, 0.0], Q_REG, "InputError"),
        (None, np.full(6, math.inf), "InputError"),
        (None, np.full(6, 2e3), "InputError"),
    ],
)
def test_ik_near_reference_refuses_bad_input_like_ik(position, near, error) -> None:  # type: ignore[no-untyped-def]
    robot = Puma560()
    T = robot.fk(Q_REG)
    p = T[:3, 3] if position is None else np.array(position)
    with pytest.raises(Exception) as info:
        robot.ik_near_reference(T[:3, :3], p, np.asarray(near, dtype=float))
    assert type(info.value).__name__ == error


@given(q=joint_vec, dn=st.tuples(*[unit] * 6).map(np.array), scale=st.sampled_from([0.0, 0.1, 3.0]))
def test_compiled_ik_equals_its_interpreted_form(
    q: np.ndarray, dn: np.ndarray, scale: float
) -> None:
    from controllers.kernels.ik_kernel import SOLVED, ik_near

    robot = Puma560()
    T = robot.fk(q)
    near = q + scale * dn
    c = np.array(robot.ik_constants)
    expected = np.full(6, 7.0)
    got = np.full(6, 7.0)
    args = (c, T[:3, :3], T[0, 3], T[1, 3], T[2, 3], near)
    assert ik_near.py_func(*args, expected) == SOLVED
    assert ik_near(*args, got) == SOLVED
    np.testing.assert_allclose(got, expected, atol=IK_ATOL, rtol=0.0)
    np.testing.assert_allclose(robot.ik(T, near=near), expected, atol=IK_ATOL, rtol=0.0)


@pytest.mark.parametrize("q5", [0.0, 1e-12, -1e-11])
def test_compiled_ik_solves_the_wrist_singularity_keeping_q4(q5: float) -> None:
    from controllers.kernels.ik_kernel import SOLVED, ik_near_flat

    robot = Puma560()
    q = np.array([0.1, 0.7, -3.0, 0.4, q5, -0.2])
    pose = robot.fk(q).ravel()
    out = np.full(6, 7.0)
    assert ik_near_flat(np.array(robot.ik_constants), pose, q, out) == SOLVED
    assert out[3] == q[3]  # the free angle kept from near
    np.testing.assert_allclose(robot.fk(out), robot.fk(q), atol=1e-9, rtol=0.0)


def test_compiled_ik_reports_unreachable_poses_with_the_miss() -> None:
    from controllers.kernels.ik_kernel import OUT_OF_REACH, ik_near_flat

    robot = Puma560()
    T = robot.fk(Q_REG)
    T[:3, 3] *= 10.0  # far out of reach
    out = np.zeros(6)
    assert ik_near_flat(np.array(robot.ik_constants), T.ravel(), Q_REG, out) == OUT_OF_REACH
    assert out[0] > 1.0  # [m]: the pose misses the workspace by metres


@given(axis=st.tuples(unit, unit, unit), angle=st.floats(0.0, math.pi, allow_nan=False))
def test_compiled_so3_log_equals_python(axis: tuple[float, float, float], angle: float) -> None:
    from controllers.kernels.servo_kernel import so3_log as so3_log_compiled

    a = np.array(axis)
    n = float(np.linalg.norm(a))
    a = a / n if n > 1e-6 else np.array([1.0, 0.0, 0.0])
    R = so3_exp(angle * a)
    expected = so3_log(R.tolist())
    got = so3_log_compiled(*R.ravel().tolist())
    # same formula per branch; near π the axis comes from square roots (≈ 1e-8 rad there)
    np.testing.assert_allclose(got, expected, atol=1e-9, rtol=0.0)


@given(q=joint_vec, b=st.tuples(*[unit] * 6).map(np.array))
def test_compiled_solve_equals_lapack(q: np.ndarray, b: np.ndarray) -> None:
    from controllers.kernels.servo_kernel import solve6

    J = Puma560().jacobian(q)
    x, A = np.zeros(6), np.zeros((6, 7))
    ok = solve6(J, b, x, A)
    if np.linalg.cond(J) > 1e8:  # near-singular: either answer may be refused
        return
    assert ok
    expected = np.linalg.solve(J, b)
    np.testing.assert_allclose(x, expected, atol=1e-9 * max(1.0, float(np.abs(expected).max())))


def test_compiled_solve_refuses_a_singular_matrix() -> None:
    from controllers.kernels.servo_kernel import solve6

    J = np.eye(6)
    J[5] = J[4]
    assert not solve6(J, np.ones(6), np.zeros(6), np.zeros((6, 7)))


def _run_pair(
    scheme: str, qs: list[np.ndarray], fx: list[float]
) -> tuple[np.ndarray, np.ndarray, int]:
    """Torques of the compiled and the interpreted step over one sequence, and the hand-backs."""
    robot = Puma560()
    a, b = make_scheme(scheme, robot), make_scheme(scheme, Puma560())
    assert a.compiled and not b.use_compiled(False)
    ta, tb = [], []
    for k, (q, f) in enumerate(zip(qs, fx, strict=True)):
        T = robot.fk(Q_REG)
        ref = CartesianReference(
            T[:3, 3] + np.array([0.01, 0.0, 0.0]), T[:3, :3], wrench=np.array([15.0, 0, 0, 0, 0, 0])
        )
        state = RobotState(k * 1e-3, q, np.full(6, 0.05))
        w = Wrench(np.array([f, 0.5, -0.3, 0.0, 0.0, 0.0]), k * 1e-3)
        ta.append(a.compute(state, ref, w))
        tb.append(b.compute(state, ref, w))
    return np.array(ta), np.array(tb), a.compiled_fallbacks


@pytest.mark.parametrize("scheme", SCHEMES)
def test_singular_and_out_of_limit_steps_hand_back_and_give_the_same_torque(scheme: str) -> None:
    # q5 = 0 (wrist singular: IK general path, J singular), a joint beyond its limit, then
    # regular steps again: the compiled step must match its interpreted form throughout,
    # including the filter/integral state it carries across the hand-back steps.
    lim = Puma560().limits
    beyond = Q_REG.copy()
    beyond[0] = float(lim.upper[0]) + 0.05
    sing = Q_REG.copy()
    sing[4] = 0.0
    qs = [Q_REG, Q_REG + 0.01, sing, beyond, Q_REG + 0.02, Q_REG + 0.03]
    fx = [0.0, -20.0, -18.0, -16.0, -15.0, 0.0]  # contact made, kept, then lost
    ta, tb, fallbacks = _run_pair(scheme, qs, fx)
    assert 1 <= fallbacks < len(qs)  # the singular J at least; the regular steps compiled
    assert np.all(np.isfinite(ta))
    np.testing.assert_allclose(ta, tb, atol=TORQUE_ATOL, rtol=TORQUE_RTOL)


def test_the_switch_turns_the_kernels_off_without_loading_numba() -> None:
    code = (
        "import sys\n"
        "from controllers import Puma560, make_scheme\n"
        "c = make_scheme('modified-hybrid', Puma560())\n"
        "Puma560().ik(Puma560().fk([0, .8, -3.4, 0, 1, 0]), near=[0, .8, -3.4, 0, 1, 0])\n"
        "print(c.compiled, 'numba' in sys.modules)\n"
    )
    env = dict(os.environ, FORCEGUARD_KERNELS="0")
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        env=env,
        timeout=120,
    )
    assert done.stdout.split() == ["False", "False"]
