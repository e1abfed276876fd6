"""What the compiled families (UR, OPW) share: the solver object around a compiled kernel.

A family module defines its parameters, their constants array ``c`` and one kernel
``solve(c, pose, hint, buf) -> miss`` that writes all eight solutions into ``buf[:8, :6]``
[rad] (``buf`` is (9, 7)) in the order of :data:`~controllers.robot.branch.BRANCHES`, sets
``buf[k, 6] = 1`` for each branch the pose is reached on (0 otherwise), and returns by how much
the pose misses the workspace [m] when no branch reaches it. ``hint`` (6,) [rad] fixes the
free angles at a singular pose. :func:`pose_in_frames` maps the tool pose to the family's own
frames (base and tool transforms stored in ``c``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from controllers.errors import ConfigError, InputError, UnreachablePose
from controllers.ik.compiled import Kernel, kernel
from controllers.ik.nearest import NEAREST
from controllers.robot.branch import BRANCHES, in_range
from controllers.robot.checks import MAX_ABS_ANGLE, vector6
from controllers.robot.description import JointLimits
from controllers.robot.interface import IKSolutions
from controllers.types import FloatArray

#: |sin| of the wrist's middle angle below this is the wrist singularity [-].
WRIST_SINGULAR_EPS = 1e-10
#: A pose within this of the workspace boundary is solved with the clamped value [m].
REACH_TOL = 1e-12

_TWO_PI = 2.0 * math.pi
#: Status of :func:`reference_kernel`: ``near`` not finite or beyond MAX_ABS_ANGLE.
BAD_NEAR = -2.0
#: Status of :func:`reference_kernel`: the position is not finite.
BAD_POSITION = -3.0


def check_offsets_signs(offsets: tuple[float, ...], signs: tuple[float, ...]) -> None:
    """Refuse joint offsets that are not six finite angles, or signs that are not six ±1.

    Raises:
        ConfigError: Naming ``offsets`` or ``signs``.
    """
    if len(signs) != 6 or any(s not in (1.0, -1.0) for s in signs):
        raise ConfigError("signs", signs, "must be six values ±1")
    if len(offsets) != 6 or not all(math.isfinite(o) for o in offsets):
        raise ConfigError("offsets", offsets, "must be six finite angles [rad]")


def identity4() -> FloatArray:
    """A new 4×4 identity (the default base and tool transforms of a family's parameters)."""
    return np.eye(4)


def ones6() -> tuple[float, ...]:
    """Six joint signs +1."""
    return (1.0,) * 6


def zeros6() -> tuple[float, ...]:
    """Six joint offsets 0 [rad]."""
    return (0.0,) * 6


def _pose_in_frames(c: FloatArray, at: int, pose: FloatArray) -> tuple[float, ...]:
    """F = B⁻¹·T·E⁻¹ for the pose T (4×4).

    The first three rows of B⁻¹ are in ``c[at:at+12]``, those of E⁻¹ in ``c[at+12:at+24]``.

    Returns:
        F's rotation by columns and its position: (xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz).
    """
    b00, b01, b02, b03 = c[at], c[at + 1], c[at + 2], c[at + 3]
    b10, b11, b12, b13 = c[at + 4], c[at + 5], c[at + 6], c[at + 7]
    b20, b21, b22, b23 = c[at + 8], c[at + 9], c[at + 10], c[at + 11]
    e = at + 12
    e00, e01, e02, e03 = c[e], c[e + 1], c[e + 2], c[e + 3]
    e10, e11, e12, e13 = c[e + 4], c[e + 5], c[e + 6], c[e + 7]
    e20, e21, e22, e23 = c[e + 8], c[e + 9], c[e + 10], c[e + 11]
    t00, t01, t02, t03 = pose[0, 0], pose[0, 1], pose[0, 2], pose[0, 3]
    t10, t11, t12, t13 = pose[1, 0], pose[1, 1], pose[1, 2], pose[1, 3]
    t20, t21, t22, t23 = pose[2, 0], pose[2, 1], pose[2, 2], pose[2, 3]
    # M = B⁻¹·T
    m00 = b00 * t00 + b01 * t10 + b02 * t20
    m01 = b00 * t01 + b01 * t11 + b02 * t21
    m02 = b00 * t02 + b01 * t12 + b02 * t22
    m03 = b00 * t03 + b01 * t13 + b02 * t23 + b03
    m10 = b10 * t00 + b11 * t10 + b12 * t20
    m11 = b10 * t01 + b11 * t11 + b12 * t21
    m12 = b10 * t02 + b11 * t12 + b12 * t22
    m13 = b10 * t03 + b11 * t13 + b12 * t23 + b13
    m20 = b20 * t00 + b21 * t10 + b22 * t20
    m21 = b20 * t01 + b21 * t11 + b22 * t21
    m22 = b20 * t02 + b21 * t12 + b22 * t22
    m23 = b20 * t03 + b21 * t13 + b22 * t23 + b23
    # F = M·E⁻¹, by columns
    return (
        m00 * e00 + m01 * e10 + m02 * e20,
        m10 * e00 + m11 * e10 + m12 * e20,
        m20 * e00 + m21 * e10 + m22 * e20,
        m00 * e01 + m01 * e11 + m02 * e21,
        m10 * e01 + m11 * e11 + m12 * e21,
        m20 * e01 + m21 * e11 + m22 * e21,
        m00 * e02 + m01 * e12 + m02 * e22,
        m10 * e02 + m11 * e12 + m12 * e22,
        m20 * e02 + m21 * e12 + m22 * e22,
        m00 * e03 + m01 * e13 + m02 * e23 + m03,
        m10 * e03 + m11 * e13 + m12 * e23 + m13,
        m20 * e03 + m21 * e13 + m22 * e23 + m23,
    )


#: The frame change of every family's pose (``POSE_IN_FRAMES.py_func`` the reference).
POSE_IN_FRAMES = kernel(_pose_in_frames)


def _near_builder(solve: Callable[..., float], nearest: Callable[..., int]) -> Callable[..., float]:
    def solve_near(c: FloatArray, pose: FloatArray, near: FloatArray, buf: FloatArray) -> float:
        for i in range(6):
            if not abs(near[i]) <= MAX_ABS_ANGLE:  # (NaN fails too)
                return BAD_NEAR
        miss = solve(c, pose, near, buf)
        if nearest(buf, near) < 0:
            return miss
        return -1.0

    return solve_near


def near_kernel(solve: Kernel) -> Kernel:
    """The one-call kernel ``solve_near(c, pose, near, buf) -> status`` (row 8 of buf).

    The status is −1 when solved, the miss [m] (≥ 0) when no branch reaches the pose,
    :data:`BAD_NEAR` when ``near`` is not finite or exceeds
    :data:`~controllers.robot.checks.MAX_ABS_ANGLE`.
    """
    return Kernel(_near_builder, (solve, NEAREST))


def _reference_builder(solve_near: Callable[..., float]) -> Callable[..., float]:
    def solve_near_reference(
        c: FloatArray,
        R: FloatArray,
        p: FloatArray,
        near: FloatArray,
        pose: FloatArray,
        buf: FloatArray,
    ) -> float:
        for i in range(3):
            if not math.isfinite(p[i]):
                return BAD_POSITION
            pose[i, 0] = R[i, 0]
            pose[i, 1] = R[i, 1]
            pose[i, 2] = R[i, 2]
            pose[i, 3] = p[i]
        return solve_near(c, pose, near, buf)  # (which checks near)

    return solve_near_reference


def reference_kernel(solve_near: Kernel) -> Kernel:
    """The hot path's kernel ``solve_near_reference(c, R, p, near, pose, buf) -> status``.

    The nearest solution (``solve_near``) of T = [R, p; 0, 1] for a rotation R already known
    to be one, written into row 8 of ``buf``; ``pose`` is a 4×4 scratch whose last row is
    (0, 0, 0, 1). Returns −1 when solved, the miss [m] (≥ 0) when no branch reaches the pose,
    :data:`BAD_NEAR` when ``near`` is not finite or exceeds
    :data:`~controllers.robot.checks.MAX_ABS_ANGLE`, :data:`BAD_POSITION` when ``p`` is not
    finite.
    """
    return Kernel(_reference_builder, (solve_near,))


class CompiledSolver:
    """A closed-form solver of one arm: parameters, the compiled kernels, a scratch buffer.

    Args:
        family: The family's name.
        params: The family's parameters (with ``constants()``, ``geometry()``, ``offsets``
            and ``signs``).
        solve: The family's ``solve`` kernel.
        near: The family's ``solve_near`` kernel.
        reference: The family's ``solve_near_reference`` kernel (:func:`reference_kernel`).
        limits: The arm's joint limits (for the representation of :meth:`solutions`).
    """

    def __init__(
        self,
        family: str,
        params: Any,
        solve: Kernel,
        near: Kernel,
        reference: Kernel,
        limits: JointLimits,
    ) -> None:
        self.family = family
        self.params = params
        self.constants = np.ascontiguousarray(params.constants(), dtype=np.float64)
        self._solve_kernel = solve
        self._near_kernel = near
        self._solve: Any = None
        self._near: Any = None
        #: The ``solve_near_reference`` kernel (the family's identity for compiled callers).
        self.reference = reference
        self._reference: Any = None
        self._pose = np.eye(4)  # the reference's pose (rows 0-2 rewritten, row 3 kept)
        self._lower = np.asarray(limits.lower, dtype=np.float64)
        self._upper = np.asarray(limits.upper, dtype=np.float64)
        self._buf = np.zeros((9, 7))
        self._row = self._buf[8, :6]  # the row the near kernels write (a view of _buf)

    def parameters(self) -> dict[str, object]:
        """The family's lengths [m], offsets [rad] and signs by name."""
        out: dict[str, object] = dict(self.params.geometry())
        out["offsets"] = [float(x) for x in self.params.offsets]
        out["signs"] = [float(x) for x in self.params.signs]
        return out

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["_solve"] = state["_near"] = state["_reference"] = (
            None  # compiled functions are rebuilt on demand
        )
        del state["_row"]  # (a view: made again of the copied buffer)
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._row = self._buf[8, :6]

    def solutions(self, pose: FloatArray, hint: FloatArray) -> IKSolutions:
        """Every solution of the pose (4×4, checked) with its branch label.

        Raises:
            UnreachablePose: If no branch reaches the pose.
        """
        if self._solve is None:
            self._solve = self._solve_kernel.compiled()
        buf = np.zeros((9, 7))
        miss = self._solve(self.constants, pose, hint, buf)
        keep = buf[:8, 6] != 0.0
        if not keep.any():
            raise UnreachablePose(miss, "no IK branch reaches the pose")
        q = in_range(buf[:8, :6][keep], self._lower, self._upper)
        return IKSolutions(q, tuple(b for b, k in zip(BRANCHES, keep, strict=True) if k))

    def near(self, pose: FloatArray, near: FloatArray) -> FloatArray:
        """The solution nearest ``near`` (6,) [rad] as near + Δ, Δ wrapped; the pose checked.

        Raises:
            UnreachablePose: If no branch reaches the pose.
            InputError: If ``near`` is not finite or exceeds MAX_ABS_ANGLE.
        """
        kern = self._near
        if kern is None:
            kern = self._near = self._near_kernel.compiled()
        status = kern(self.constants, pose, near, self._buf)
        if status == -1.0:
            return self._row.copy()
        if status == BAD_NEAR:
            vector6(near, "near", MAX_ABS_ANGLE)  # raises, naming the element
        raise UnreachablePose(status, "no IK branch reaches the pose")

    def near_reference(self, R: FloatArray, p: FloatArray, near: FloatArray) -> list[float]:
        """The solution nearest ``near`` of T = [R, p; 0, 1], R known to be a rotation.

        Args:
            R: (3, 3) float64, a rotation matrix (not checked again).
            p: (3,) float64 [m].
            near: (6,) float64 [rad].

        Returns:
            6 floats [rad] (near + Δ, Δ wrapped), a new list.

        Raises:
            UnreachablePose: If no branch reaches the pose.
            InputError: If ``p`` or ``near`` is not finite, or ``near`` exceeds
                :data:`~controllers.robot.checks.MAX_ABS_ANGLE`.
        """
        kern = self._reference
        if kern is None:
            kern = self._reference = self.reference.compiled()
        buf = self._buf
        status = kern(self.constants, R, p, near, self._pose, buf)
        if status == -1.0:
            sol: list[float] = self._row.tolist()
            return sol
        if status == BAD_NEAR:
            raise InputError(
                "near", f"has an element that is not finite or exceeds {MAX_ABS_ANGLE:g}"
            )
        if status == BAD_POSITION:
            raise InputError("position", "is not finite")
        raise UnreachablePose(status, "no IK branch reaches the pose")


__all__ = [
    "BAD_NEAR",
    "BAD_POSITION",
    "POSE_IN_FRAMES",
    "REACH_TOL",
    "WRIST_SINGULAR_EPS",
    "CompiledSolver",
    "check_offsets_signs",
    "identity4",
    "near_kernel",
    "ones6",
    "reference_kernel",
    "zeros6",
]
