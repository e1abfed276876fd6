"""The paper's one idea, as one seam: how the joint-space position error is formed.

Customary (seed paper eq. 12)::

    θ_ref − θ ≈ J(θ)⁻¹ (X_ref ⊖ X),   X_ref ⊖ X = [p_ref − p;  log(R_ref Rᵀ)^∨]

a first-order (linearised) map that is exact only for small errors. Modified (eq. 13)::

    θ_ref − θ = IK(X_ref) − IK(X)

exact for any error; when X is the actual tool pose, IK(X) is the measured θ itself (§4.1:
"position feedbacks are received directly from the joint transducers"), so only X_ref is
inverted. The IK solution is the one nearest the measured θ (wrapped joint distance), which
keeps the wrist from flipping by π near q5 = 0; the difference is wrapped to (−π, π].

Both laws take the same arguments, so an impedance, admittance or hybrid controller is one
class whatever the law; a reader sees here, and only here, what the paper changes.

The controllers call :meth:`ErrorLaw.error` on poses given as 16 plain floats (row-major 4×4,
``T.ravel().tolist()``): in Python, scalar arithmetic on lists is several times cheaper than
NumPy on 6-vectors. The customary law returns the Cartesian error d = X_ref ⊖ X and lets the
servo apply J⁻¹ (it is linear, so the servo folds it into the one solve it does anyway for
the velocity feed-forward); :meth:`ErrorLaw.joint_error` is the same law on arrays.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

from controllers.errors import InputError, UnreachablePose
from controllers.robot.checks import pose_flat
from controllers.robot.ik_near import MAX_NEAR
from controllers.schemes.rotation import pose_rotation_error, rotation_error
from controllers.types import FloatArray

_TWO_PI = 2.0 * math.pi


class SchemeRobot(Protocol):
    """What the schemes need from a robot model (``controllers.Puma560`` provides it).

    A model may also offer ``ik_near_list(pose, near, *, checked=True) -> list[float]``, the
    nearest solution on plain lists (16 floats, 6 floats; ``checked=False`` skips the input
    validation), and ``ik_near_solver``, the same without the model's cache, which the
    modified law then uses.
    """

    def fk(self, q: ArrayLike) -> FloatArray:
        """Tool pose, 4×4, base frame."""
        ...

    def jacobian(self, q: ArrayLike) -> FloatArray:
        """Geometric Jacobian at the tool point, 6×6, rows [v; ω], base frame."""
        ...

    def ik(self, T: ArrayLike, near: ArrayLike | None = None) -> FloatArray:
        """Closed-form IK; with ``near`` the single solution nearest it, shape (6,)."""
        ...

    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space mass matrix M(q), 6×6 [kg·m²]."""
        ...

    def nonlinear_effects(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """N = C(q, q̇) q̇ + g(q), shape (6,) [N·m]."""
        ...


class ErrorLaw(Protocol):
    """Forms the joint-space position error θ_ref − θ from a Cartesian target.

    Attributes:
        name: ``"customary"`` or ``"modified"``.
        cartesian: Whether :meth:`error` returns a Cartesian error d, the joint error being
            J⁻¹ d (customary), rather than the joint error itself (modified).
    """

    name: str
    cartesian: bool

    def error(
        self, q: list[float], X: list[float], X_ref: list[float], *, actual: bool
    ) -> list[float]:
        """The law's error on plain lists: 6 floats [rad] (or [m, rad] if ``cartesian``).

        Args:
            q: Measured joint positions, 6 floats [rad], finite (checked by the caller).
            X: The (possibly modified) measured tool pose, 16 floats (row-major 4×4): the
                model's forward kinematics at q, possibly with position elements replaced by
                finite values.
            X_ref: The target tool pose, 16 floats (row-major 4×4): a
                :class:`~controllers.types.CartesianReference`'s rotation (checked to be a
                rotation when the reference was built) and its position plus finite offsets.

        Both poses are rigid transforms with finite entries by construction and are not
        validated again here (:meth:`joint_error`, the array form, validates its inputs).
            actual: Whether ``X`` is the actual pose at ``q`` (then IK(X) = q).
        """
        ...

    def joint_error(
        self,
        q: FloatArray,
        T: FloatArray,
        T_ref: FloatArray,
        J: FloatArray,
        *,
        actual: bool,
    ) -> FloatArray:
        """Joint-space position error, shape (6,) [rad].

        Args:
            q: Measured joint positions, shape (6,) [rad].
            T: The (possibly modified) measured tool pose X, 4×4, base frame.
            T_ref: The target tool pose X_ref, 4×4, base frame.
            J: The Jacobian at q, 6×6.
            actual: Whether ``T`` is the actual pose at ``q`` (then IK(T) = q).
        """
        ...

    def reset(self) -> None:
        """Forget any remembered solution."""
        ...


def cartesian_error(T: FloatArray, T_ref: FloatArray) -> FloatArray:
    """X_ref ⊖ X = [p_ref − p; log(R_ref Rᵀ)^∨], shape (6,) [m, rad], base frame."""
    r = rotation_error(T_ref[:3, :3], T[:3, :3])
    d = T_ref[:3, 3] - T[:3, 3]
    return np.array((d[0], d[1], d[2], r[0], r[1], r[2]))


def wrap_angle(d: FloatArray) -> FloatArray:
    """Wrap joint differences to (−π, π] [rad]."""
    out: FloatArray = np.remainder(d + math.pi, _TWO_PI) - math.pi
    return out


def _inside_bounds(q: list[float], b: tuple[float, ...]) -> bool:
    """Whether lower ≤ q ≤ upper, with b = (*lower, *upper) [rad]."""
    q0, q1, q2, q3, q4, q5 = q
    return (
        b[0] <= q0 <= b[6]
        and b[1] <= q1 <= b[7]
        and b[2] <= q2 <= b[8]
        and b[3] <= q3 <= b[9]
        and b[4] <= q4 <= b[10]
        and b[5] <= q5 <= b[11]
    )


class CustomaryLaw:
    """θ_ref − θ ≈ J⁻¹ (X_ref ⊖ X) (eq. 12); a least-squares solve where J is singular."""

    name = "customary"
    cartesian = True

    def error(
        self, q: list[float], X: list[float], X_ref: list[float], *, actual: bool
    ) -> list[float]:
        """X_ref ⊖ X = [p_ref − p; log(R_ref Rᵀ)^∨], 6 floats [m, rad]; see :class:`ErrorLaw`."""
        r0, r1, r2 = pose_rotation_error(X_ref, X)
        return [X_ref[3] - X[3], X_ref[7] - X[7], X_ref[11] - X[11], r0, r1, r2]

    def joint_error(
        self,
        q: FloatArray,
        T: FloatArray,
        T_ref: FloatArray,
        J: FloatArray,
        *,
        actual: bool,
    ) -> FloatArray:
        """J⁻¹ (X_ref ⊖ X), shape (6,) [rad]; see :class:`ErrorLaw`."""
        dx = cartesian_error(T, T_ref)
        try:
            e: FloatArray = np.asarray(np.linalg.solve(J, dx), dtype=np.float64)
        except np.linalg.LinAlgError:
            e = np.asarray(np.linalg.lstsq(J, dx, rcond=None)[0], dtype=np.float64)
        return e

    def reset(self) -> None:
        """Nothing to forget."""


class ModifiedLaw:
    """θ_ref − θ = IK(X_ref) − IK(X) (eq. 13), IK(X) = θ for the actual pose.

    IK(X_ref) is the closed-form solution nearest θ (wrapped distance). When the robot model
    has joint limits and that solution lies outside them, the nearest of all the solutions
    inside the limits is used instead (plain joint distance: a joint range is an interval, so
    the straight joint path from θ stays inside it) — without this, the exact error drives a
    joint into its end stop (measured: q4 pinned at its limit from some 60° starts). Where no
    solution is inside the limits, the nearest one is kept.

    When the target is unreachable (IK has no solution) the last reachable target's joint
    solution is kept, and :attr:`ik_failures` counts the event; with none yet the error is
    zero (hold).

    Args:
        robot: The model whose closed-form IK is used (its ``limits``, when it has them).
    """

    name = "modified"
    cartesian = False

    def __init__(self, robot: SchemeRobot) -> None:
        self._robot = robot
        self._last: list[float] | None = None
        self.ik_failures = 0
        fast = getattr(robot, "ik_near_list", None)
        raw = getattr(robot, "ik_near_solver", None)
        if callable(fast):
            # the poses are valid by construction (see ErrorLaw.error): no second check
            self._ik_near: Callable[[list[float], list[float]], list[float]] = partial(
                fast, checked=False
            )
        else:
            self._ik_near = self._ik_near_arrays
        # IK(X) of the modified measured pose: nobody asks it again, so not through the cache
        self._ik_raw: Callable[[list[float], list[float], bool], list[float]] | None = (
            raw if callable(raw) else None
        )
        limits = getattr(robot, "limits", None)
        self._bounds: tuple[float, ...] | None = None
        if limits is not None:
            lo = np.asarray(limits.lower, dtype=np.float64).tolist()
            hi = np.asarray(limits.upper, dtype=np.float64).tolist()
            self._bounds = (*lo, *hi)

    @property
    def bounds(self) -> tuple[float, ...] | None:
        """The model's joint limits as (*lower, *upper) [rad], or None."""
        return self._bounds

    @property
    def ik_constants(self) -> FloatArray | None:
        """The model's closed-form IK constants for the compiled step, or None.

        ``robot.ik_constants`` (``controllers.Puma560``); None for a model without them, which
        then always takes the Python path.
        """
        c = getattr(self._robot, "ik_constants", None)
        return None if c is None else np.asarray(c, dtype=np.float64)

    def remember(self, q_ref: FloatArray) -> list[float]:
        """Keep ``q_ref`` (6,) [rad] as the last reachable target (after a compiled step).

        Returns:
            The kept copy, 6 floats (not modified afterwards: callers may share it).
        """
        last: list[float] = q_ref.tolist()
        self._last = last
        return last

    def _ik_near_arrays(self, pose: list[float], near: list[float]) -> list[float]:
        """``ik_near_list`` through the protocol's ``ik`` (a model without the list method)."""
        sol: list[float] = (
            np.asarray(self._robot.ik(np.array(pose).reshape(4, 4), near=np.array(near)))
            .ravel()
            .tolist()
        )
        return sol

    def _within(self, q: list[float]) -> bool:
        b = self._bounds
        return b is None or _inside_bounds(q, b)

    def _inside(self, pose: list[float], q: list[float], sol: list[float]) -> list[float]:
        """The nearest in-limit solution when ``sol`` (nearest overall) is outside the limits."""
        every = np.asarray(self._robot.ik(np.array(pose).reshape(4, 4))).tolist()
        inside = [s for s in every if self._within(s)]
        if not inside:
            return sol
        dist = [sum((a - b) * (a - b) for a, b in zip(s, q, strict=True)) for s in inside]
        best: list[float] = inside[dist.index(min(dist))]
        return best

    def error(
        self, q: list[float], X: list[float], X_ref: list[float], *, actual: bool
    ) -> list[float]:
        """IK(X_ref) − IK(X), 6 floats [rad]; see :class:`ErrorLaw`.

        IK(X) is solved first, so that the model's one-entry IK cache ends up holding
        IK(X_ref) near q, the question a guard's monitors ask next.
        """
        ik, b = self._ik_near, self._bounds
        q_m = q
        failed_m = False
        if not actual:
            try:
                raw = self._ik_raw
                q_m = ik(X, q) if raw is None else raw(X, q, False)
                if b is not None and not _inside_bounds(q_m, b):
                    q_m = self._inside(X, q, q_m)
            except UnreachablePose:
                failed_m = True
        try:
            q_ref = ik(X_ref, q)
            if b is not None and not _inside_bounds(q_ref, b):
                q_ref = self._inside(X_ref, q, q_ref)
            self._last = q_ref
        except UnreachablePose:
            self.ik_failures += 1
            if self._last is None:
                return [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
            q_ref = self._last
        if failed_m:
            self.ik_failures += 1
        # With actual, q_ref is q + Δ (Δ wrapped to [−π, π)) or an in-limit solution: no wrap.
        a0, a1, a2, a3, a4, a5 = q_ref
        m0, m1, m2, m3, m4, m5 = q_m
        return [a0 - m0, a1 - m1, a2 - m2, a3 - m3, a4 - m4, a5 - m5]

    def joint_error(
        self,
        q: FloatArray,
        T: FloatArray,
        T_ref: FloatArray,
        J: FloatArray,
        *,
        actual: bool,
    ) -> FloatArray:
        """IK(X_ref) − IK(X), shape (6,) [rad]; see :class:`ErrorLaw`."""
        ql: list[float] = np.asarray(q, dtype=np.float64).tolist()
        X, X_ref = pose_flat(T, "T"), pose_flat(T_ref, "T_ref")  # validated here
        if not all(abs(x) <= MAX_NEAR for x in ql):
            raise InputError("q", f"has an element that is not finite or exceeds {MAX_NEAR:g}")
        return np.array(self.error(ql, X, X_ref, actual=actual))

    def reset(self) -> None:
        """Forget the last reachable target and the failure count."""
        self._last = None
        self.ik_failures = 0


__all__ = [
    "CustomaryLaw",
    "ErrorLaw",
    "ModifiedLaw",
    "SchemeRobot",
    "cartesian_error",
    "wrap_angle",
]
