"""The one robot interface: what every scheme, the guard and the plant see of an arm.

An arm is a :class:`~controllers.robot.description.RobotDescription` (geometry, inertials,
limits, tool) plus a closed-form IK family (Puma type, UR type, OPW). Every built-in arm and
every arm read from a URDF offers exactly this interface; nothing in forceguard probes a robot
for optional capabilities.

Conventions: SI units; every Cartesian quantity in the robot's base frame; twists and Jacobian
rows ordered [linear; angular]; joint-space dynamics M(q)·q̈ + C(q, q̇)·q̇ + g(q) = τ with the
reflected motor inertias on M's diagonal.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Protocol, overload, runtime_checkable

from numpy.typing import ArrayLike

from controllers.robot.branch import Branch
from controllers.robot.description import JointLimits, RobotDescription
from controllers.types import FloatArray, frozen_array


@dataclass(frozen=True)
class IKSolutions:
    """Every closed-form IK solution of one pose, each with its branch label.

    Attributes:
        q: The solutions, shape (k, 6) [rad], k ≤ 8, read-only; row i lies on ``branches[i]``.
        branches: The k branch labels, in the family's fixed branch order; a branch the pose
            cannot be reached on is left out (so k < 8 near the workspace boundary).
    """

    q: FloatArray
    branches: tuple[Branch, ...]

    def __post_init__(self) -> None:
        k = len(self.branches)
        object.__setattr__(self, "q", frozen_array(self.q, (k, 6), "q", finite=True))

    def __len__(self) -> int:
        return len(self.branches)

    def __iter__(self) -> Iterator[tuple[Branch, FloatArray]]:
        return iter(zip(self.branches, self.q, strict=True))

    def __array__(self, dtype: object = None, copy: object = None) -> FloatArray:
        """``np.asarray(solutions)`` is the (k, 6) array ``q`` (a copy)."""
        out: FloatArray = self.q.copy() if dtype is None else self.q.astype(dtype)  # type: ignore[call-overload]
        return out


class ModelEvaluation(Protocol):
    """An arm's model as one compiled evaluation per step (a runtime monitor's own channel).

    ``observe(mp, ikp, q, dq, wrench, R_ref, p_ref, hist, T, J, M, nle, out) -> status`` is
    :func:`controllers.kernels.model_kernel.observe` (its docstring has the layouts): forward
    kinematics, the Jacobian at the tool point, the twist, the elbow point, the pose error to
    a reference, its IK nearest q and the model residual by the recursive Newton–Euler
    algorithm, from the arm's description.

    Attributes:
        observe: The compiled kernel.
        mp: The chain parameters of the arm.
        ikp: The parameters of the arm's compiled nearest-solution IK.
    """

    observe: Callable[..., int]
    mp: FloatArray
    ikp: FloatArray


@runtime_checkable
class Robot(Protocol):
    """A six-axis serial arm with a closed-form inverse kinematics.

    Attributes:
        name: The arm's name as :func:`controllers.robot` knows it (``"puma560"``, ``"ur5e"``...).
        family: The IK family: ``"puma"``, ``"ur"`` or ``"opw"``.
        description: The one parameter table both the Pinocchio model and the MJCF come from.
        limits: Joint position, velocity and torque limits (``description.limits``).
    """

    @property
    def name(self) -> str:
        """The arm's name."""
        ...

    @property
    def family(self) -> str:
        """The IK family: ``"puma"``, ``"ur"`` or ``"opw"``."""
        ...

    @property
    def description(self) -> RobotDescription:
        """The arm's description."""
        ...

    @property
    def limits(self) -> JointLimits:
        """Joint position, velocity and torque limits."""
        ...

    def fk(self, q: ArrayLike) -> FloatArray:
        """Tool pose at q [rad], 4×4 homogeneous transform in the base frame."""
        ...

    def jacobian(self, q: ArrayLike) -> FloatArray:
        """Geometric Jacobian at the tool point, 6×6, rows [v; ω], base frame."""
        ...

    def fk_jacobian(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(fk(q), jacobian(q))`` from one forward pass (the hot path's form; new arrays)."""
        ...

    def elbow_position(self, q: ArrayLike) -> FloatArray:
        """Position of the elbow point (origin of the third joint's frame), (3,) [m]."""
        ...

    @overload
    def ik(self, T: ArrayLike) -> IKSolutions: ...

    @overload
    def ik(self, T: ArrayLike, near: ArrayLike) -> FloatArray: ...

    def ik(self, T: ArrayLike, near: ArrayLike | None = None) -> IKSolutions | FloatArray:
        """Closed-form inverse kinematics of the tool pose T (4×4, base frame).

        Without ``near``: every solution with its branch label. With ``near`` (6,) [rad]: the
        solution nearest it in wrapped joint distance, shape (6,), written as ``near + Δ``
        with each Δ_i in [−π, π) so it is continuous with ``near``.

        Raises:
            UnreachablePose: If no configuration reaches T.
            InputError: If T or near is malformed.
        """
        ...

    def ik_near_reference(
        self, rotation: FloatArray, position: FloatArray, near: FloatArray
    ) -> list[float]:
        """``ik(T, near=near)`` for T = [rotation, position; 0, 1], as 6 floats [rad].

        The hot path's array form of the nearest solution, for a rotation already known to be
        one (a :class:`~controllers.types.CartesianReference`'s): the family's one solver on
        the arrays, without building or checking a 4×4 pose. Same answer as ``ik(T, near=q)``.

        Args:
            rotation: (3, 3) float64, a rotation matrix (not checked again).
            position: (3,) float64 [m].
            near: (6,) float64 [rad].

        Raises:
            UnreachablePose: If no configuration reaches the pose.
            InputError: If ``position`` or ``near`` is not finite, or an argument is not a
                float64 array of its shape.
        """
        ...

    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space inertia M(q), 6×6, symmetric, armature included [kg·m²]."""
        ...

    def nonlinear_effects(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """N(q, q̇) = C(q, q̇)·q̇ + g(q), shape (6,) [N·m]."""
        ...

    def gravity(self, q: ArrayLike) -> FloatArray:
        """Gravity torques g(q), shape (6,) [N·m]."""
        ...

    def inverse_dynamics(self, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike) -> FloatArray:
        """τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q), shape (6,) [N·m]."""
        ...

    def compiled_model(self) -> ModelEvaluation:
        """A new instance of the arm's model as one compiled evaluation per step.

        Built from the description and the IK family, it is an implementation of the
        rigid-body model of its own (not Pinocchio) and shares no data with this object or any
        other instance: the runtime guard's independent channel.
        """
        ...


__all__ = ["IKSolutions", "ModelEvaluation", "Robot"]
