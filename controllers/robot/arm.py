r"""A six-axis arm: one description, Pinocchio dynamics, a closed-form IK family.

Conventions: SI units; every Cartesian quantity in the robot's base frame; twists and Jacobian
rows ordered [linear; angular]. Joint-space dynamics

.. math:: M(q)\,\ddot q + C(q, \dot q)\,\dot q + g(q) = τ

with M including the reflected motor inertias on its diagonal. Pinocchio computes the
dynamics, FK and Jacobian (one cached ``Data``) from the description's chain; the IK is closed
form, by family (:mod:`controllers.ik`): ``"puma"`` on a DH table of the Puma shape is
:mod:`controllers.robot.ik`; ``"ur"``, ``"opw"`` and ``"puma"`` on a general chain take their
parameters from the chain's joint axes and origins (:mod:`controllers.ik.fit`), so any chain of
the family's geometry is solved (a Puma-type chain by the OPW solver, whose geometry contains
it: an ortho-parallel basis with axis 2 meeting axis 1, and a spherical wrist).
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import ArrayLike

from controllers.errors import ConfigError, InputError
from controllers.robot.checks import MAX_ABS_ANGLE, MAX_ABS_SPEED, pose_flat, vector6, within6
from controllers.robot.description import JointLimits, RobotDescription
from controllers.robot.interface import IKSolutions
from controllers.types import FloatArray

if TYPE_CHECKING:
    from controllers.robot.compiled_model import CompiledModel

_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)
_array = np.array
_MAX_FLOAT = sys.float_info.max  # ddq: any finite value
_SHAPE3 = (3,)
_SHAPE6 = (6,)
_SHAPE33 = (3, 3)
_ZEROS6 = np.zeros(6)
_ZEROS6.flags.writeable = False

#: The IK families an :class:`Arm` can have.
FAMILIES = ("opw", "puma", "ur")


class FamilySolver(Protocol):
    """What :class:`Arm` asks of a family's solver (inputs already checked)."""

    family: str

    def parameters(self) -> dict[str, object]:
        """The family's parameters by name."""
        ...

    def solutions(self, pose: FloatArray, hint: FloatArray) -> IKSolutions:
        """Every labelled solution of a pose (4×4)."""
        ...

    def near(self, pose: FloatArray, near: FloatArray) -> FloatArray:
        """The solution nearest ``near``, (6,) [rad], of a checked pose.

        ``near`` is a float64 (6,) array, refused (InputError) when not finite or corrupt.
        """
        ...

    def near_reference(self, R: FloatArray, p: FloatArray, near: FloatArray) -> list[float]:
        """The solution nearest ``near`` of [R, p; 0, 1] (float64 arrays, R a rotation)."""
        ...


def family_solver(description: RobotDescription, family: str) -> FamilySolver:
    """The closed-form solver of ``family`` for the description.

    Raises:
        ConfigError: If the family is unknown (the message lists them) or the description does
            not fit it (:class:`~controllers.ik.fit.FamilyMismatch` names the joint).
    """
    lim = description.limits
    if family == "puma" and description.links:
        from controllers.ik.puma import PumaSolver

        return PumaSolver(description)
    if family == "puma":  # a Puma-type chain: the OPW solver, its superset, with a1 = 0
        from controllers.ik import opw
        from controllers.ik.base import CompiledSolver
        from controllers.ik.fit import fit_puma

        return CompiledSolver(
            "puma", fit_puma(description), opw.SOLVE, opw.SOLVE_NEAR, opw.SOLVE_NEAR_REFERENCE, lim
        )
    if family == "ur":
        from controllers.ik import ur
        from controllers.ik.base import CompiledSolver
        from controllers.ik.fit import fit_ur

        return CompiledSolver(
            "ur", fit_ur(description), ur.SOLVE, ur.SOLVE_NEAR, ur.SOLVE_NEAR_REFERENCE, lim
        )
    if family == "opw":
        from controllers.ik import opw
        from controllers.ik.base import CompiledSolver
        from controllers.ik.fit import fit_opw

        return CompiledSolver(
            "opw", fit_opw(description), opw.SOLVE, opw.SOLVE_NEAR, opw.SOLVE_NEAR_REFERENCE, lim
        )
    raise ConfigError("family", family, f"choose one of {', '.join(FAMILIES)}")


class Arm:
    """A six-axis arm implementing :class:`~controllers.robot.interface.Robot`.

    Args:
        description: The arm's description (chain, inertials, limits, tool).
        family: Its IK family, one of :data:`FAMILIES`.
        name: The arm's name (the description's name when None).

    Raises:
        ConfigError: If the family is unknown or the description does not fit it.

    Every method refuses a wrongly shaped, non-finite or absurd argument with
    :class:`~controllers.errors.InputError` naming the argument. Returned arrays are new
    (never views of internal buffers). One instance keeps one Pinocchio ``Data`` as its cache,
    so it is not thread-safe: give each thread its own. It pickles (for process pools) by
    its description, family and name, and is rebuilt on unpickling.

    One-entry caches, keyed on the exact bytes of the arguments, answer a repeated question
    without recomputing (a controller and its guard ask the same ones in a control cycle):
    ``fk``/``jacobian``/``fk_jacobian`` share one forward pass, ``mass_matrix`` and
    ``nonlinear_effects`` have one entry each. ``inverse_dynamics`` (RNEA, one pass) gives
    M(q)q̈ + C(q, q̇)q̇ + g(q).
    """

    def __init__(self, description: RobotDescription, family: str, name: str | None = None) -> None:
        self._desc = description
        self._family = family
        self._name = description.name if name is None else name
        self._solver = family_solver(description, family)
        import pinocchio as pin  # lazy: `import controllers` stays cheap

        from controllers.robot.dynamics import build_model

        self._pin = pin
        self._model, self._tool_id, self._elbow_id = build_model(description)
        self._data = self._model.createData()
        self._lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        self._fk = pin.forwardKinematics
        self._update_frame = pin.updateFramePlacement
        self._frame_jacobian = pin.computeFrameJacobian
        self._crba = pin.crba
        self._nle = pin.nonLinearEffects
        self._gravity = pin.computeGeneralizedGravity
        self._rnea = pin.rnea
        self._kin_key = b""
        self._kin_val: tuple[FloatArray, FloatArray] = (np.eye(4), np.eye(6))
        self._mass_key = b""
        self._mass_val: FloatArray = np.eye(6)
        self._nle_key = b""
        self._nle_val: FloatArray = np.zeros(6)

    # -- description ------------------------------------------------------------------------
    @property
    def name(self) -> str:
        """The arm's name."""
        return self._name

    @property
    def family(self) -> str:
        """The IK family: ``"puma"``, ``"ur"`` or ``"opw"``."""
        return self._family

    @property
    def description(self) -> RobotDescription:
        """The parameter table this model was built from."""
        return self._desc

    @property
    def limits(self) -> JointLimits:
        """Joint position [rad], velocity [rad/s] and torque [N·m] limits."""
        return self._desc.limits

    @property
    def ik_parameters(self) -> dict[str, object]:
        """The IK family's parameters by name (lengths [m], offsets [rad], signs)."""
        return self._solver.parameters()

    @property
    def pinocchio_model(self) -> Any:
        """The underlying ``pinocchio.Model`` (do not modify it)."""
        return self._model

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        return (Arm, (self._desc, self._family, self._name))

    def __repr__(self) -> str:
        return f"Arm({self._name!r}, family={self._family!r})"

    # -- kinematics -------------------------------------------------------------------------
    def _pose_jacobian(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """(T(q), J(q)) from one forward pass, cached for the last q (exact bytes)."""
        if type(q) is _NDARRAY and q.dtype is _F64 and q.shape == _SHAPE6:
            key = q.tobytes()
            if key == self._kin_key:
                return self._kin_val
            qa = q if within6(q, MAX_ABS_ANGLE) else vector6(q, "q", MAX_ABS_ANGLE)[0]
        else:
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
        """Origin of joint 3's frame (on the elbow axis), shape (3,) [m], base frame."""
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
    def ik(self, T: ArrayLike, near: ArrayLike | None = None) -> Any:
        """Closed-form inverse kinematics of the tool pose T.

        Joint limits are not applied (use :meth:`JointLimits.within`).

        Args:
            T: Desired tool pose, 4×4 homogeneous transform in the base frame.
            near: Optional joint vector, shape (6,) [rad].

        Returns:
            Without ``near``: an :class:`~controllers.robot.interface.IKSolutions`, every
            solution (≤ 8) with its branch label, in the branch order of
            :data:`~controllers.robot.branch.BRANCHES`; each angle is put inside its joint range
            when some q + 2πk is, else wrapped to [−π, π). With ``near``: the solution nearest
            ``near`` in wrapped joint distance, shape (6,), expressed as ``near + Δ`` with each
            Δ_i in [−π, π), so it is continuous with ``near``; at a singularity the free angle
            is kept from ``near``.

        Raises:
            UnreachablePose: If no configuration reaches T (carries the miss distance [m]).
            InputError: If T or near is malformed.
        """
        pose = pose_flat(T, "T")
        if type(T) is _NDARRAY and T.dtype is _F64 and T.flags.c_contiguous:
            arr = T
        else:
            arr = _array(pose).reshape(4, 4)
        if near is None:
            return self._solver.solutions(arr, _ZEROS6)
        if not (type(near) is _NDARRAY and near.dtype is _F64 and near.shape == _SHAPE6):
            near, _ = vector6(near, "near", MAX_ABS_ANGLE)  # converted, or refused with the name
        # (the family's solver refuses a non-finite or corrupt near, naming it)
        sol: FloatArray = self._solver.near(arr, near)  # a new array: the caller's
        return sol

    def ik_near_reference(
        self, rotation: FloatArray, position: FloatArray, near: FloatArray
    ) -> list[float]:
        """``ik(T, near=near)`` for T = [rotation, position; 0, 1], as 6 floats [rad].

        See :meth:`~controllers.robot.interface.Robot.ik_near_reference`: the family's
        compiled solver on the arrays, for a rotation already known to be one. Not cached.
        """
        if not (
            type(rotation) is _NDARRAY
            and type(position) is _NDARRAY
            and type(near) is _NDARRAY
            and rotation.dtype is _F64
            and position.dtype is _F64
            and near.dtype is _F64
            and rotation.shape == _SHAPE33
            and position.shape == _SHAPE3
            and near.shape == _SHAPE6
        ):
            raise InputError(
                "rotation, position, near", "must be float64 arrays of shapes (3, 3), (3,), (6,)"
            )
        return self._solver.near_reference(rotation, position, near)

    # -- dynamics ---------------------------------------------------------------------------
    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space inertia matrix M(q), 6×6 [kg·m²], including the armature.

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
            and q.shape == _SHAPE6
            and q.tobytes() == self._kin_key
        ):
            qa = q  # the q of the kinematics cache: already checked
        else:
            qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        if (
            type(dq) is _NDARRAY
            and type(ddq) is _NDARRAY
            and dq.dtype is _F64
            and ddq.dtype is _F64
            and dq.shape == _SHAPE6
            and ddq.shape == _SHAPE6
            and within6(dq, MAX_ABS_SPEED)
            and within6(ddq, _MAX_FLOAT)
        ):  # float64 (6,) arrays (the guard's): one range check each
            tau: FloatArray = self._rnea(self._model, self._data, qa, dq, ddq)
            return tau
        va, _ = vector6(dq, "dq", MAX_ABS_SPEED)  # converted, or refused with the name
        aa, _ = vector6(ddq, "ddq", _MAX_FLOAT)
        tau = self._rnea(self._model, self._data, qa, va, aa)  # a fresh array
        return tau

    def compiled_model(self) -> CompiledModel:
        """A new instance of the model as one compiled evaluation per step.

        See :class:`~controllers.robot.compiled_model.CompiledModel`: the recursive
        Newton–Euler algorithm and the forward kinematics on the description's chain, the IK of
        the arm's compiled closed form; it shares no data with this object.
        """
        from controllers.robot.compiled_model import CompiledModel

        return CompiledModel(self)

    def gravity(self, q: ArrayLike) -> FloatArray:
        """Gravity torques g(q), shape (6,) [N·m] (the torque that holds the arm still).

        Args:
            q: Joint positions, shape (6,) [rad].
        """
        qa, _ = vector6(q, "q", MAX_ABS_ANGLE)
        g: FloatArray = self._gravity(self._model, self._data, qa)
        return g.copy()


__all__ = ["FAMILIES", "Arm", "FamilySolver", "family_solver"]
