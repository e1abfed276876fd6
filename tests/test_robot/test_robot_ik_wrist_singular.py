"""UR and OPW IK at and around the wrist singularity (sin q5 → 0): every pose that FK makes is
solved, exactly, from any nearby hint, including with the arm stretched (q3 = 0)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import robot
from controllers.errors import UnreachablePose

from .conftest import pose_error, wrapped

# FK residual of an IK solution [m, rad]: the IK suite's bound (double precision gives ~1e-15).
RESIDUAL_TOL = 1e-9
# How far the hint lies from the configuration that made the pose, per joint [rad].
HINT_SPREAD = 0.3
# The nearest solution may move the free wrist angle to where the arm reaches, and the
# shoulder and wrist-2 angles follow the pose; it stays this close to the hint on joints 1
# and 5, whose values the pose fixes up to the hint's spread [rad].
NEAR_SLACK = HINT_SPREAD + 1e-6
# sin q5 at the poses tried: exactly singular, below and above the solvers' singular
# threshold (WRIST_SINGULAR_EPS = 1e-10) and clearly regular.
Q5_NEAR_ZERO = (0.0, 1e-13, -1e-11, 1e-9, -1e-7, 1e-4)

ARMS = {name: robot(name) for name in ("ur5", "ur5e", "ur10e", "kr6r700sixx")}


def _configs(name: str) -> st.SearchStrategy[tuple[np.ndarray, np.ndarray]]:
    lim = ARMS[name].limits
    lo = np.maximum(lim.lower, -np.pi) + HINT_SPREAD
    hi = np.minimum(lim.upper, np.pi) - HINT_SPREAD
    joint = [st.floats(float(a), float(b)) for a, b in zip(lo, hi, strict=True)]
    noise = st.floats(-HINT_SPREAD, HINT_SPREAD)
    return st.tuples(
        st.tuples(*joint),
        st.sampled_from(Q5_NEAR_ZERO),
        st.booleans(),
        st.sampled_from((0.0, np.pi)) if name.startswith("ur") else st.just(0.0),
        st.tuples(*[noise] * 6),
    ).map(
        lambda t: (
            np.array([*t[0][:2], 0.0 if t[2] else t[0][2], t[0][3], t[3] + t[1], t[0][5]]),
            np.array(t[4]),
        )
    )


@pytest.mark.parametrize("name", ARMS)
@settings(max_examples=80, deadline=None)
@given(data=st.data())
def test_robot_ik_wrist_singular_pose_solved_from_a_near_hint(name, data) -> None:
    """FK(q) at (or next to) a wrist singularity, stretched or not, is solved near q + noise."""
    arm = ARMS[name]
    q, noise = data.draw(_configs(name))
    T = arm.fk(q)
    hint = q + noise
    sol = arm.ik(T, near=hint)
    dp, dr = pose_error(arm.fk(sol), T)
    assert dp <= RESIDUAL_TOL and dr <= RESIDUAL_TOL, (q, hint, sol)
    assert np.abs(wrapped(sol - hint))[[0, 4]].max() <= NEAR_SLACK + abs(noise[[0, 4]]).max()
    for q_i in arm.ik(T).q:
        dp, dr = pose_error(arm.fk(q_i), T)
        assert dp <= RESIDUAL_TOL and dr <= RESIDUAL_TOL


@pytest.mark.parametrize("name", ["ur5", "ur5e", "ur10e"])
def test_robot_ik_ur_stretched_singular_wrist_reached_from_either_side(name) -> None:
    """q = (0, 0, 0, −1, 0, 0): the wrist singular and the arm stretched. Whichever way the
    hint's q6 leans, the free q6 is moved to where the planar arm reaches, not refused."""
    arm = ARMS[name]
    q = np.array([0.0, 0.0, 0.0, -1.0, 0.0, 0.0])
    T = arm.fk(q)
    for q6 in (-0.3, -0.01, 0.0, 0.01, 0.3):
        hint = q.copy()
        hint[5] = q6
        try:
            sol = arm.ik(T, near=hint)
        except UnreachablePose as exc:  # pragma: no cover - the failure being shown
            pytest.fail(f"hint q6 = {q6}: {exc}")
        dp, dr = pose_error(arm.fk(sol), T)
        assert dp <= RESIDUAL_TOL and dr <= RESIDUAL_TOL
