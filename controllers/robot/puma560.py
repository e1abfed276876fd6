r"""The Puma 560: an :class:`~controllers.robot.arm.Arm` of the Puma IK family.

Pinocchio computes the dynamics, FK and Jacobian; the IK is closed form
(:mod:`controllers.robot.ik`, :mod:`controllers.robot.ik_near`). Beside the
:class:`~controllers.robot.interface.Robot` interface it keeps the list-based hot paths of the
modified schemes (``ik_near_list``, ``ik_constants``,
``ik_near_solver``) and the branch helpers (``ik_branches``, ``branch_of``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from controllers.errors import ControllersError, InputError
from controllers.robot.arm import Arm
from controllers.robot.branch import BRANCHES, Branch
from controllers.robot.checks import MAX_ABS_ANGLE, pose_flat, vector6
from controllers.robot.description import RobotDescription
from controllers.robot.ik_near import NearestIK
from controllers.robot.parameters import DEFAULT_TOOL_OFFSET, parameter_set
from controllers.types import FloatArray

_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)
_array = np.array

#: The arm names of the two parameter sets.
ARM_NAMES = {"classic": "puma560", "paper": "puma560-paper"}


class Puma560(Arm):
    """A Puma 560 model: ``Puma560()`` (``classic``), ``Puma560("paper")`` or a description.

    Args:
        params: A parameter-set name (``"classic"`` or ``"paper"``) or a
            :class:`RobotDescription` of the Puma shape.
        tool_offset: Tool point distance along z6 from the wrist centre [m]; only used with a
            set name.

    Raises:
        ConfigError: If the name is unknown (the message lists the choices) or the description
            does not have the Puma shape the closed-form IK needs.

    Its name is ``"puma560"`` (classic) or ``"puma560-paper"``; its family ``"puma"``. See
    :class:`~controllers.robot.arm.Arm` for the checks, caches and threading.
    """

    def __init__(
        self, params: str | RobotDescription = "classic", tool_offset: float = DEFAULT_TOOL_OFFSET
    ) -> None:
        if isinstance(params, RobotDescription):
            desc = params
        else:
            desc = parameter_set(params, tool_offset)
        super().__init__(desc, "puma", ARM_NAMES.get(desc.name, desc.name))
        self._ik: NearestIK = self._solver.ik  # type: ignore[attr-defined]
        self._solve_near = self._ik.solve_near
        # ik_near_list's one-entry cache (pose, near, solution)
        self._near_pose: list[float] = []
        self._near_q: list[float] = []
        self._near_sol: list[float] = []

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        return (Puma560, (self._desc,))

    def __repr__(self) -> str:
        return f"Puma560({self._desc.name!r}, tool_offset={self._desc.tool_offset!r})"

    # -- inverse kinematics ----------------------------------------------------------------
    def ik_near_list(
        self, pose: list[float], near: list[float], *, checked: bool = True
    ) -> list[float]:
        """``ik(T, near=q)`` on plain lists: the hot path of the modified schemes.

        Keeps a one-entry cache: the same pose and near again get the answer without solving.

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
        solver: Callable[[list[float], list[float], bool], list[float]] = self._solve_near
        return solver

    def ik_branches(self, T: ArrayLike) -> list[tuple[Branch, FloatArray]]:
        """All eight solutions with their branch labels (same order and wrapping as ``ik``)."""
        pose = pose_flat(T, "T")
        return [(b, np.array(q)) for b, q in zip(BRANCHES, self._ik.solve_all(pose), strict=True)]

    def branch_of(self, q: ArrayLike) -> Branch:
        """The IK branch (shoulder, elbow, wrist) that the joint vector q [rad] lies on."""
        _, lst = vector6(q, "q", MAX_ABS_ANGLE)
        return self._ik.branch_of(lst)


__all__ = ["ARM_NAMES", "Puma560"]
