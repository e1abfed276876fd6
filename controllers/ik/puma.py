"""The Puma family behind the family interface that :class:`~controllers.robot.arm.Arm` uses.

The solver is compiled, :mod:`controllers.kernels.ik_kernel` (all eight solutions and the
nearest one), behind :mod:`controllers.robot.ik` (branch labels, joint ranges) and
:mod:`controllers.robot.ik_near` (the nearest one, with its input checks).
"""

from __future__ import annotations

import numpy as np

from controllers.robot.branch import BRANCHES
from controllers.robot.description import RobotDescription
from controllers.robot.ik_near import NearestIK
from controllers.robot.interface import IKSolutions
from controllers.types import FloatArray


class PumaSolver:
    """The Puma-type solver of one description (see :class:`~controllers.robot.ik.PumaIK`).

    Raises:
        ConfigError: If the description is not a DH table of the Puma shape.
    """

    family = "puma"

    def __init__(self, description: RobotDescription) -> None:
        self.ik = NearestIK(description)

    def parameters(self) -> dict[str, object]:
        """The solver's geometry: σ, d1, a2, a3, d4, the lateral offset D and the tool reach."""
        ik = self.ik
        names = ("sigma", "d1", "a2", "a3", "d4", "D", "t")
        return {n: float(getattr(ik, n)) for n in names}

    def solutions(self, pose: FloatArray, hint: FloatArray) -> IKSolutions:
        """All eight labelled solutions of a checked pose (4×4).

        ``hint`` fixes q1 and q4 at the shoulder and wrist singularities.
        """
        sols = self.ik.solve_all(pose.ravel().tolist(), hint.tolist())
        return IKSolutions(np.array(sols), BRANCHES)

    def near(self, pose: FloatArray, near: FloatArray) -> FloatArray:
        """The solution nearest ``near`` (6,) [rad] of a checked pose (4×4)."""
        return self.ik.solve_near_pose(pose, near)

    def near_reference(self, R: FloatArray, p: FloatArray, near: FloatArray) -> list[float]:
        """The solution nearest ``near`` of [R, p; 0, 1] (float64 arrays, R a rotation)."""
        return self.ik.solve_near_arrays(R, p, near)


__all__ = ["PumaSolver"]
