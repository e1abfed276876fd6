r"""The Puma 560: kinematics, closed-form IK and rigid-body dynamics from one description.

Conventions: SI units; every Cartesian quantity in the robot's base frame; twists and Jacobian
rows ordered [linear; angular]. Joint-space dynamics

.. math:: M(q)\,\ddot q + C(q, \dot q)\,\dot q + g(q) = τ

with M including the reflected motor inertias J_m·G² on its diagonal. Pinocchio computes the
dynamics, FK and Jacobian (one cached ``Data``); the IK is closed form
(:mod:`controllers.robot.ik`).
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from controllers.errors import ControllersError, InputError
from controllers.robot.branch import BRANCHES, Branch
from controllers.robot.checks import MAX_ABS_ANGLE, MAX_ABS_SPEED, pose_flat, vector6
from controllers.robot.description import JointLimits, RobotDescription
from controllers.robot.ik_near import NearestIK
from controllers.robot.parameters import DEFAULT_TOOL_OFFSET, parameter_set
from controllers.types import FloatArray

_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)
_array = np.array
_SHAPE3 = (3,)
_SHAPE6 = (6,)
_SHAPE33 = (3, 3)
_MAX_FLOAT = sys.float_info.max  # ddq: any finite value


class Puma560:
    """A Puma 560 model: ``Puma560()`` (``classic``), ``Puma560("paper")`` or a description.

    Args:
        params: A parameter-set name (``"classic"`` or ``"paper"``) or a
            :class:`RobotDescription` of the Puma shape.
        tool_offset: Tool point distance along z6 from the wrist centre [m]; only used with a
            set name.

    Raises:
        ConfigError: If the name is unknown (the message lists the choices) or the description
            does not have the Puma shape the closed-form IK needs.

    Every method refuses a wrongly shaped, non-finite or absurd argument with
    :class:`~controllers.errors.InputError` naming the argument. Returned arrays are new
    (never views of internal buffers). One instance keeps one Pinocchio ``Data`` as its cache,
    so it is not thread-safe: give each thread its own. It pickles (for process pools) by
    its description and is rebuilt on unpickling.

    One-entry caches, keyed on the exact bytes of the arguments, answer a repeated question
    without recomputing (a controller and its guard ask the same ones in a control cycle):
    ``fk``/``jacobian``/``fk_jacobian`` share one forward pass, ``mass_matrix`` and
    ``nonlinear_effects`` have one entry each, and ``ik(T, near=q)`` remembers its last
    answer. ``inverse_dynamics`` (RNEA, one pass) gives M(q)q̈ + C(q, q̇)q̇ + g(q).
    """

    def __init__(
        self, params: str | RobotDescription = "classic", tool_offset: float = DEFAULT_TOOL_OFFSET
    ) -> None:
        if isinstance(params, RobotDescription):
            desc = params
        else:
            desc = parameter_set(params, tool_offset)
        self._desc = desc
        self._ik = NearestIK(desc)
        self._solve_near = self._ik.solve_near
        self._near_pose: list[float] = []
        self._near_q: list[float] = []
        self._near_sol: list[float] = []
        import pinocchio as pin  # lazy: `import controllers` stays cheap

        from controllers.robot.dynamics import build_model

        self._pin = pin
        self._model, self._tool_id, self._elbow_id = build_model(desc)
        self._data = self._model.createData()
        self._lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        self._fk = pin.forwardKinematics
        self._update_frame = pin.updateFramePlacement
        self._frame_jacobian = pin.computeFrameJacobian
        self._crba = pin.crba
        self._nle = pin.nonLinearEffects
        self._gravity = pin.computeGeneralizedGravity
        self._rnea = pin.rnea
        # One-entry caches keyed on the exact bytes of q (and q̇): a controller and its guard
        # evaluate the same model terms in a control cycle. Values are kept private; callers
        # get copies.
        self._kin_key = b""
        self._kin_val: tuple[FloatArray, FloatArray] = (np.eye(4), np.eye(6))
        self._mass_key = b""
        self._mass_val: FloatArray = np.eye(6)
        self._nle_key = b""
        self._nle_val: FloatArray = np.zeros(6)

    # -- description ------------------------------------------------------------------------
    @property
    def description(self) -> RobotDescription:
        """The parameter table this model was built from."""
        return self._desc

    @property
    def limits(self) -> JointLimits:
        """Joint position [rad], velocity [rad/s] and torque [N·m] limits."""
        return self._desc.limits

    @property
    def pinocchio_model(self) -> Any:
        """The underlying ``pinocchio.Model`` (do not modify it)."""
        return self._model

    def __reduce__(self) -> tuple[type[Puma560], tuple[RobotDescription]]:
        return (Puma560, (self._desc,))

    def __repr__(self) -> str:
        return f"Puma560({self._desc.name!r}, tool_offset={self._desc.tool_offset!r})"

    # -- kinematics -------------------------------------------------------------------------
    def _pose_jacobian(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """(T(q), J(q)) from one forward pass, cached for the last q (exact bytes)."""
        if type(q) is _NDARRAY and q.dtype is _F64 and q.shape == (6,):
            key = q.tobytes()
            if key == self._kin_key:
                return self._kin_val
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        key = qa.tobytes()
        if key == self._kin_key:
            return self._kin_val
        model, data, frame = self._model, self._data, self._tool_id
        # computeFrameJacobian runs the forward kinematics first: the frame placement follows
        J: FloatArray = self._frame_jacobian(model, data, qa, frame, self._lwa)
        T: FloatArray = self._update_frame(model, data, frame).homogeneous
        self._kin_key, self._kin_val = key, (T, J)
        return T, J

    def fk(self, q: ArrayLike) -> FloatArray:
        """Tool pose T(q), a 4×4 homogeneous transform in the base frame.

        Args:
            q: Joint positions, shape (6,) [rad].
        """
        return self._pose_jacobian(q)[0].copy()

    def fk_jacobian(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(fk(q), jacobian(q))`` in one call (one forward pass; both arrays are new)."""
        T, J = self._pose_jacobian(q)
        return T.copy(), J.copy()

    def tool_position(self, q: ArrayLike) -> FloatArray:
        """Tool point position, shape (3,) [m], base frame (= ``fk(q)[:3, 3]``)."""
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        self._fk(self._model, self._data, qa)
        p: FloatArray = self._update_frame(self._model, self._data, self._tool_id).translation
        return p.copy()

    def elbow_position(self, q: ArrayLike) -> FloatArray:
        """Origin of DH frame 2 (on the elbow axis), shape (3,) [m], base frame."""
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        self._fk(self._model, self._data, qa)
        p: FloatArray = self._update_frame(self._model, self._data, self._elbow_id).translation
        return p.copy()

    def jacobian(self, q: ArrayLike) -> FloatArray:
        r"""Geometric Jacobian at the tool point, 6×6, rows [v; ω] in the base frame.

        :math:`[v; ω] = J(q)\,\dot q` with v the tool-point velocity [m/s] and ω the tool's
        angular velocity [rad/s].

        Args:
            q: Joint positions, shape (6,) [rad].
        """
        return self._pose_jacobian(q)[1].copy()

    # -- inverse kinematics -----------------------------------------------------------------
    def ik(self, T: ArrayLike, near: ArrayLike | None = None) -> FloatArray:
        """Closed-form inverse kinematics of the tool pose T.

        Joint limits are not applied (use :meth:`JointLimits.within`).

        Args:
            T: Desired tool pose, 4×4 homogeneous transform in the base frame.
            near: Optional joint vector, shape (6,) [rad].

        Returns:
            Without ``near``: all eight solutions, shape (8, 6) [rad], in the branch order of
            :data:`~controllers.robot.branch.BRANCHES`; each angle is put inside its joint range
            when some q + 2πk is, else wrapped to [−π, π) (at a singular pose some rows
            coincide). With ``near``: the solution nearest ``near`` in wrapped
            joint distance, shape (6,), expressed as ``near + Δ`` with each Δ_i in [−π, π),
            so it is continuous with ``near``; at the wrist singularity q4 is kept from ``near``.

        Raises:
            UnreachablePose: If no configuration reaches T (carries the miss distance [m]).
            InputError: If T or near is malformed.
        """
        if near is None:
            return np.array(self._ik.solve_all(pose_flat(T, "T")))
        if type(T) is _NDARRAY and T.dtype is _F64 and T.shape == (4, 4):
            pose: list[float] = T.ravel().tolist()  # checked by solve_near
        else:
            pose = pose_flat(T, "T")
        if type(near) is _NDARRAY and near.dtype is _F64 and near.shape == (6,):
            n: list[float] = near.tolist()  # range-checked by solve_near
        else:
            _, n = vector6(near, "near", MAX_ABS_ANGLE)
        # a one-entry cache: a controller and its guard often ask the same question in a cycle
        if pose == self._near_pose and n == self._near_q:
            return _array(self._near_sol)
        sol = self._solve_near(pose, n)
        self._near_pose, self._near_q, self._near_sol = pose, n, sol
        return _array(sol)

    def ik_near_list(
        self, pose: list[float], near: list[float], *, checked: bool = True
    ) -> list[float]:
        """``ik(T, near=q)`` on plain lists: the hot path of the modified schemes.

        Shares ``ik``'s one-entry cache (a guard asking ``ik(T, near=q)`` for the same pose
        and q afterwards gets the answer without solving again).

        Args:
            pose: The desired tool pose, 16 floats (row-major 4×4, ``T.ravel().tolist()``).
            near: Joint vector, 6 floats [rad].
            checked: Validate ``pose`` and ``near`` (≈ 0.5 µs). ``False`` only for a pose
                known to be a rigid transform with finite entries (this model's own ``fk``,
                possibly with its position replaced by finite values) and a finite ``near``:
                a bad input then gives a meaningless result instead of an error.

        Returns:
            The solution nearest ``near``, 6 floats [rad] (``near + Δ``, Δ_i in [−π, π)); a
            new list.

        Raises:
            UnreachablePose: If no configuration reaches the pose.
            InputError: If the pose or near is malformed (wrong length, non-finite, not a
                rigid transform).
        """
        if pose == self._near_pose and near == self._near_q:
            return list(self._near_sol)
        try:
            sol = self._solve_near(pose, near, checked)
        except ControllersError:
            raise
        except (TypeError, ValueError) as exc:  # a wrong length or element type
            bad = "T" if len(pose) != 16 else "near"
            raise InputError(bad, f"is not a list of {16 if bad == 'T' else 6} floats") from exc
        # copies: the caller may reuse its lists, and the cache must not change with them
        self._near_pose, self._near_q, self._near_sol = pose[:], near[:], sol
        return list(sol)

    def ik_near_reference(
        self, rotation: FloatArray, position: FloatArray, near: FloatArray
    ) -> list[float]:
        """``ik(T, near=near)`` for T = [rotation, position; 0, 1], as 6 floats [rad].

        For a pose whose rotation is already known to be one (a
        :class:`~controllers.types.CartesianReference`'s, checked when it was built): the
        compiled solver is called on the arrays directly, without building or checking a
        16-float pose. Not cached.

        Args:
            rotation: (3, 3) float64, a rotation matrix (not checked again).
            position: (3,) [m].
            near: (6,) float64 [rad].

        Raises:
            UnreachablePose: If no configuration reaches the pose.
            InputError: If ``position`` or ``near`` is not finite, or ``near`` is corrupt.
        """
        if near.shape == _SHAPE6 and rotation.shape == _SHAPE33 and position.shape == _SHAPE3:
            sol = self._ik.solve_near_arrays(rotation, position, near)
            if sol is not None:
                return sol
        pose = np.eye(4)
        pose[:3, :3] = rotation
        pose[:3, 3] = position
        return self.ik_near_list(pose.ravel().tolist(), np.asarray(near, dtype=float).tolist())

    @property
    def ik_constants(self) -> FloatArray:
        """The closed-form IK's constants, shape (10,), for the compiled kernels.

        (t, σ, D, d1, a2, ρ, cos β, sin β, k0, 1/(2 a2 ρ)): see
        :mod:`controllers.kernels.ik_kernel`. A new array.
        """
        return np.array(self._ik.constants)

    @property
    def ik_near_solver(self) -> Callable[[list[float], list[float], bool], list[float]]:
        """The uncached nearest-solution solver behind :meth:`ik_near_list`.

        ``solver(pose, near, checked)`` on plain lists (16 and 6 floats) returns the solution
        nearest ``near`` as 6 floats, without touching the one-entry cache: for a question no
        one will ask again in the cycle (e.g. the hybrid scheme's modified measured pose).
        """
        return self._solve_near

    def ik_branches(self, T: ArrayLike) -> list[tuple[Branch, FloatArray]]:
        """All eight solutions with their branch labels (same order and wrapping as ``ik``)."""
        pose = pose_flat(T, "T")
        return [(b, np.array(q)) for b, q in zip(BRANCHES, self._ik.solve_all(pose), strict=True)]

    def branch_of(self, q: ArrayLike) -> Branch:
        """The IK branch (shoulder, elbow, wrist) that the joint vector q [rad] lies on."""
        _, lst = vector6(q, "q", MAX_ABS_ANGLE)
        return self._ik.branch_of(lst)

    # -- dynamics ---------------------------------------------------------------------------
    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space inertia matrix M(q), 6×6 [kg·m²], including the armature J_m·G².

        Args:
            q: Joint positions, shape (6,) [rad].
        """
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        key = qa.tobytes()
        if key != self._mass_key:
            self._mass_val = self._crba(self._model, self._data, qa)  # a fresh array
            self._mass_key = key
        return self._mass_val.copy()

    def nonlinear_effects(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """N(q, q̇) = C(q, q̇)·q̇ + g(q), shape (6,) [N·m] (the paper's N; no friction).

        Args:
            q: Joint positions, shape (6,) [rad].
            dq: Joint velocities, shape (6,) [rad/s].
        """
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        va, _ = vector6(dq, "dq", MAX_ABS_SPEED)
        key = qa.tobytes() + va.tobytes()
        if key != self._nle_key:
            self._nle_val = self._nle(self._model, self._data, qa, va)  # a fresh array
            self._nle_key = key
        return self._nle_val.copy()

    def inverse_dynamics(self, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike) -> FloatArray:
        r"""τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q), shape (6,) [N·m] (Pinocchio's RNEA, one pass).

        Args:
            q: Joint positions, shape (6,) [rad].
            dq: Joint velocities, shape (6,) [rad/s].
            ddq: Joint accelerations, shape (6,) [rad/s²]; any finite values.
        """
        if (
            type(q) is _NDARRAY
            and q.dtype is _F64
            and q.shape == (6,)
            and q.tobytes() == self._kin_key
        ):
            qa = q  # the q of the kinematics cache: already checked
        else:
            qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        va, _ = vector6(dq, "dq", MAX_ABS_SPEED)
        aa, _ = vector6(ddq, "ddq", _MAX_FLOAT)
        tau: FloatArray = self._rnea(self._model, self._data, qa, va, aa)  # a fresh array
        return tau

    def gravity(self, q: ArrayLike) -> FloatArray:
        """Gravity torques g(q), shape (6,) [N·m] (the torque that holds the arm still).

        Args:
            q: Joint positions, shape (6,) [rad].
        """
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        g: FloatArray = self._gravity(self._model, self._data, qa)
        return g.copy()


__all__ = ["Puma560"]
