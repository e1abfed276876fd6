"""The nearest-branch closed-form IK, ``ik(T, near=q)``: the hot path of the modified schemes.

Same geometry and conventions as :mod:`controllers.robot.ik`; this module adds the exact and
fast selection of the solution nearest a joint vector: the distance between joint vectors is the
Euclidean norm of the component-wise differences, each wrapped to [−π, π).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from controllers.errors import InputError, UnreachablePose
from controllers.robot.checks import ROTATION_TOL, pose_flat
from controllers.robot.ik import PumaIK, unreachable_reason
from controllers.types import FloatArray

#: Largest accepted magnitude of a ``near`` element [rad] (larger is refused as corrupt).
MAX_NEAR = 1.0e3
_array = np.array
_empty = np.empty
_F64 = np.float64


_KERNELS: list[Any] = []


def _kernels() -> Any:
    """:mod:`controllers.kernels.ik_kernel`, imported on first use (it loads numba)."""
    if not _KERNELS:
        from controllers.kernels import ik_kernel

        _KERNELS.append(ik_kernel)
    return _KERNELS[0]


class NearestIK(PumaIK):
    """:class:`PumaIK` plus :meth:`solve_near`: the input checks around the compiled solver.

    The solver is :func:`controllers.kernels.ik_kernel.ik_near` (regular, boundary and singular
    poses alike); with the kernels off (``FORCEGUARD_KERNELS=0``) the same function runs
    interpreted.
    """

    def solve_near(self, pose: list[float], near: list[float], checked: bool = True) -> list[float]:
        """The solution nearest ``near`` in wrapped distance, expressed as near + Δ (Δ wrapped).

        ``pose`` (16 floats, row-major) and ``near`` are validated here (InputError naming
        ``T`` or ``near``), so callers may pass unchecked ``tolist()`` output; with
        ``checked=False`` the pose is not checked to be a rigid transform (≈ 0.5 µs): only for
        a pose known to be one (e.g. from the model's own forward kinematics). A non-finite
        position or ``near`` is refused either way.

        Raises:
            UnreachablePose: If the pose is out of reach.
        """
        if checked:
            self._check(pose, near)
        out = _empty(6)
        status = _kernels().ik_near_flat(self._c, _array(pose, _F64), _array(near, _F64), out)
        return self._answer(status, out, pose, near)

    def solve_near_pose(self, T: FloatArray, near: FloatArray) -> FloatArray:
        """:meth:`solve_near` of a checked pose (4×4 float64) and ``near`` (6,): a new array.

        Raises:
            UnreachablePose: If the pose is out of reach.
        """
        out = _empty(6)
        status = _kernels().ik_near_pose(self._c, T, near, out)
        if status == 0:
            return out
        return _array(self._answer(status, out, T.ravel().tolist(), near.tolist()))

    def solve_near_arrays(self, R: FloatArray, p: FloatArray, near: FloatArray) -> list[float]:
        """:meth:`solve_near` of a pose given as arrays (the hot path's form).

        Args:
            R: Rotation, (3, 3) float64, known to be a rotation (not checked).
            p: Position, (3,) float64 [m].
            near: (6,) float64 [rad].

        Raises:
            UnreachablePose: If the pose is out of reach.
            InputError: If ``p`` or ``near`` is not finite (or ``near`` exceeds MAX_NEAR).
        """
        out = _empty(6)
        status = _kernels().ik_near_rp(self._c, R, p, near, out)
        if status == 0:
            sol: list[float] = out.tolist()
            return sol
        pose = np.eye(4)
        pose[:3, :3] = R
        pose[:3, 3] = p
        return self._answer(status, out, pose.ravel().tolist(), near.tolist())

    def _answer(
        self, status: int, out: FloatArray, pose: list[float], near: list[float]
    ) -> list[float]:
        """The compiled solver's result: the solution, or the error its status means."""
        if status == 0:  # ik_kernel.SOLVED
            sol: list[float] = out.tolist()
            return sol
        if status == 1:  # ik_kernel.GENERAL: a bad position or near
            self._check(pose, near)
            raise InputError("T", "has a position that is not finite")  # pragma: no cover
        raise UnreachablePose(float(out[0]), unreachable_reason(status))

    def _check(self, pose: list[float], near: list[float]) -> None:
        """The input checks of :meth:`solve_near` (InputError naming ``T`` or ``near``)."""
        r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz, w0, w1, w2, w3 = pose
        n0, n1, n2, n3, n4, n5 = near
        # the pose checks of checks.pose_flat, inlined (this is the hot path)
        tol = ROTATION_TOL
        if not (
            px - px == 0.0
            and py - py == 0.0
            and pz - pz == 0.0
            and w0 == 0.0
            and w1 == 0.0
            and w2 == 0.0
            and w3 == 1.0
            and -tol <= r00 * r00 + r10 * r10 + r20 * r20 - 1.0 <= tol
            and -tol <= r01 * r01 + r11 * r11 + r21 * r21 - 1.0 <= tol
            and -tol <= r00 * r01 + r10 * r11 + r20 * r21 <= tol
            and -tol <= r10 * r21 - r20 * r11 - r02 <= tol
            and -tol <= r20 * r01 - r00 * r21 - r12 <= tol
            and -tol <= r00 * r11 - r10 * r01 - r22 <= tol
        ):
            pose_flat(np.array(pose).reshape(4, 4), "T")  # raises with the details
        B = MAX_NEAR
        if not (
            -B <= n0 <= B
            and -B <= n1 <= B
            and -B <= n2 <= B
            and -B <= n3 <= B
            and -B <= n4 <= B
            and -B <= n5 <= B
        ):
            raise InputError("near", f"has an element that is not finite or exceeds {B:g}")


__all__ = ["MAX_NEAR", "NearestIK"]
