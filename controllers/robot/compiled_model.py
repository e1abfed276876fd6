"""A robot's model as one compiled evaluation: what a runtime monitor needs of it per step.

:class:`CompiledModel` is built from a :class:`~controllers.robot.interface.Robot`'s
description and IK family and evaluates, in one call of
:func:`controllers.kernels.model_kernel.observe`, the forward kinematics, the Jacobian at the
tool point, the tool twist, the elbow point, the pose error to a reference, the IK of the
reference (the arm's compiled closed form) and the residual M(q)q̈ + C(q, q̇)q̇ + g(q) − τ − JᵀF
(recursive Newton–Euler). It shares no data with any other model instance: a guard that builds
its own has a model channel independent of the controller's (which is Pinocchio's).

With ``FORCEGUARD_KERNELS=0`` the same kernel runs interpreted.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from controllers.robot.description import RobotDescription, placement
from controllers.robot.interface import Robot
from controllers.types import FloatArray


def chain_parameters(description: RobotDescription) -> FloatArray:
    """The chain parameters ``mp`` of :mod:`controllers.kernels.model_kernel`, (CHAIN,)."""
    rows: list[float] = []
    for joint in description.joints:
        P = placement(joint.origin, joint.rpy)
        rows += P[:3, :3].ravel().tolist() + P[:3, 3].tolist()
        rows += [float(v) for v in joint.axis] + [float(joint.mass)]
        rows += [float(v) for v in joint.com] + np.asarray(joint.inertia_matrix).ravel().tolist()
        rows.append(float(joint.armature))
    tool = description.tool_in_flange6()
    rows += tool[:3, :3].ravel().tolist() + tool[:3, 3].tolist()
    rows += [float(v) for v in description.gravity]
    return np.array(rows, dtype=np.float64)


def ik_parameters(robot: Robot) -> FloatArray:
    """The robot's compiled nearest-solution IK parameters (the modified law's), no limits."""
    from controllers.kernels.params import servo_params
    from controllers.schemes.laws import ModifiedLaw

    spec = ModifiedLaw(robot).compiled()
    return servo_params(
        law=spec.code,
        bounds=None,
        ik_constants=spec.ik_constants,
        omega_n=0.0,
        zeta=0.0,
        contact_feedforward=False,
        family=(),
        ik_solver=spec.ik_solver,
    )


class CompiledModel:
    """One robot model instance, evaluated by one compiled call per step.

    Args:
        robot: The robot (its description and IK family are read once).

    Attributes:
        observe: The kernel, :func:`controllers.kernels.model_kernel.observe`
            (``observe(mp, ikp, q, dq, wrench, R_ref, p_ref, hist, T, J, M, nle, out)``).
        mp: The chain parameters.
        ikp: The IK parameters.
    """

    def __init__(self, robot: Robot) -> None:
        from controllers.kernels import model_kernel  # lazy: `import controllers` loads no numba

        self.kernel: Any = model_kernel
        self.observe: Any = model_kernel.observe
        self.mp = chain_parameters(robot.description)
        self.ikp = ik_parameters(robot)


__all__ = ["CompiledModel", "chain_parameters", "ik_parameters"]
