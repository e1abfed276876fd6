r"""Closed-form inverse kinematics of a Puma-type arm (spherical wrist, standard DH).

The solver handles every table of the Puma shape: standard DH with twists
α = σ·(90°, 0, −90°, 90°, −90°, 0) for σ = ±1, a1 = a4 = a5 = a6 = 0, d5 = 0; any d1, d2, d3,
a2 > 0, a3, d4, d6 and tool offset. Both ``classic`` (σ = +1) and ``paper`` (σ = −1) qualify.

Geometry (Paul & Zhang 1986; Craig ch. 4 — equations re-derived here for general σ):

* Wrist centre: :math:`w = p - (d_6 + t)\,z_6` with t the tool offset; relative to the shoulder
  :math:`w' = w - d_1 z_0`.
* In link-1 coordinates the wrist centre is :math:`(x_1, y_1, D)` with the lateral offset
  :math:`D = d_2 + d_3`, :math:`x_1 = a_2 c_2 + a_3 c_{23} - σ d_4 s_{23}`,
  :math:`y_1 = a_2 s_2 + a_3 s_{23} + σ d_4 c_{23}`, and
  :math:`w'_x = c_1 x_1 + σ s_1 D`, :math:`w'_y = s_1 x_1 - σ c_1 D`, :math:`w'_z = σ y_1`.
* Shoulder: :math:`x_1 = ±\sqrt{w_x'^2 + w_y'^2 - D^2}` (``right``: x1 ≥ 0, the wrist centre in
  front of the shoulder, the toolbox's ``r``), then
  :math:`(c_1, s_1) ∝ (x_1 w'_x - σ D w'_y,\; x_1 w'_y + σ D w'_x)`.
* Elbow: :math:`K = (x_1^2 + y_1^2 - a_2^2 - a_3^2 - d_4^2) / (2 a_2) = ρ \cos(q_3 + β)` with
  :math:`ρ = \sqrt{a_3^2 + d_4^2}`, :math:`β = \operatorname{atan2}(σ d_4, a_3)`; two roots
  :math:`q_3 = -β ± γ`, :math:`γ = \arccos(K/ρ)`; then
  :math:`q_2 = \operatorname{atan2}(y_1, x_1) - \operatorname{atan2}(v, a_2 + K)` with
  :math:`v = a_3 s_3 + σ d_4 c_3`. ``up`` = the elbow above the shoulder–wrist line.
* Wrist: :math:`R_{36} = R_{03}^T R = R_z(q_4) R_y(-σ q_5) R_z(q_6)`, a ZYZ Euler set
  (a, b, c) = (q4, −σ q5, q6); ``noflip`` takes b ∈ [0, π] (the toolbox's ``n``), ``flip``
  (a + π, −b, c + π). At the wrist singularity (|sin q5| < :data:`WRIST_SINGULAR_EPS`) only
  q4 + q6 (or q4 − q6 at b = π) is defined: q4 is kept from the hint (0 without one).

The solver itself is compiled, written once in :mod:`controllers.kernels.ik_kernel` (every
solution and the nearest one); this module holds its constants and the Python-side helpers
(branch labels, joint ranges). The nearest-branch entry point is
:mod:`controllers.robot.ik_near`; the branch labels in :mod:`controllers.robot.branch`.
"""

from __future__ import annotations

import math

import numpy as np

from controllers.errors import ConfigError, UnreachablePose
from controllers.robot.branch import Branch, in_range, wrap
from controllers.robot.description import RobotDescription

_HALF_PI = 0.5 * math.pi

#: |sin q5| below this is treated as the wrist singularity [-]; the pose error of doing so is
#: below this value [rad].
WRIST_SINGULAR_EPS = 1e-10
#: Tolerance of the reach tests [m]: within it of the workspace boundary a pose counts as
#: reachable and is solved with the clamped value.
REACH_TOL = 1e-12


def _check_shape(desc: RobotDescription) -> float:
    """Return σ if the table has the Puma shape, else raise ConfigError."""
    links = desc.links
    sigma = 1.0 if links[0].alpha > 0 else -1.0
    pattern = (1.0, 0.0, -1.0, 1.0, -1.0, 0.0)
    for i, (link, sign) in enumerate(zip(links, pattern, strict=True)):
        if abs(link.alpha - sigma * sign * _HALF_PI) > 1e-12:
            raise ConfigError(
                f"links[{i}].alpha",
                link.alpha,
                "closed-form IK needs α = ±(90, 0, −90, 90, −90, 0)°",
            )
    for i in (0, 3, 4, 5):
        if links[i].a != 0.0:
            raise ConfigError(
                f"links[{i}].a", links[i].a, "closed-form IK needs a1 = a4 = a5 = a6 = 0"
            )
    if links[4].d != 0.0:
        raise ConfigError("links[4].d", links[4].d, "closed-form IK needs d5 = 0 (spherical wrist)")
    if links[1].a <= 0.0:
        raise ConfigError("links[1].a", links[1].a, "closed-form IK needs a2 > 0")
    return sigma


def unreachable_reason(status: int) -> str:
    """What an unreachable status of :mod:`controllers.kernels.ik_kernel` means."""
    from controllers.kernels.ik_kernel import INSIDE_CYLINDER

    if status == INSIDE_CYLINDER:
        return "wrist centre inside the cylinder |r| < |d2 + d3|"
    return "wrist centre out of the arm's reach"


class PumaIK:
    """Closed-form IK for one :class:`RobotDescription` (see the module docstring).

    Args:
        description: The robot table; it must have the Puma shape.

    Raises:
        ConfigError: If the table does not have the Puma shape.
    """

    def __init__(self, description: RobotDescription) -> None:
        self.sigma = _check_shape(description)
        L = description.links
        self.d1 = L[0].d
        self.a2 = L[1].a
        self.a3 = L[2].a
        self.d4 = L[3].d
        self.D = L[1].d + L[2].d
        self.t = L[5].d + description.tool_offset
        self.rho = math.hypot(self.a3, self.d4)
        self.c_beta = self.a3 / self.rho
        self.s_beta = self.sigma * self.d4 / self.rho
        self.k0 = self.a2**2 + self.a3**2 + self.d4**2
        self.reach_max = self.a2 + self.rho
        self.reach_min = abs(self.a2 - self.rho)
        self._consts = (
            self.t,
            self.sigma,
            self.D,
            self.d1,
            self.a2,
            self.rho,
            self.c_beta,
            self.s_beta,
            self.k0,
            1.0 / (2.0 * self.a2 * self.rho),
        )
        #: The same constants, public.
        self.constants = self._consts
        self._c = np.array(self._consts)  # the compiled solver's copy
        self.lower = description.limits.lower.tolist()
        self.upper = description.limits.upper.tolist()
        self._lower = np.asarray(description.limits.lower)
        self._upper = np.asarray(description.limits.upper)

    # -- public solvers ---------------------------------------------------------------------
    def in_range(self, q: list[float]) -> list[float]:
        """Represent each angle inside its joint range when a representative q + 2πk is there.

        Where several are, the one of least magnitude; where none is, q wrapped to [−π, π)
        (:func:`~controllers.robot.branch.in_range`).
        """
        out: list[float] = in_range(np.array([q]), self._lower, self._upper)[0].tolist()
        return out

    def solve_all(self, pose: list[float], hint: list[float] | None = None) -> list[list[float]]:
        """All eight solutions, in the order of :data:`BRANCHES`, as given by :meth:`in_range`.

        Raises:
            UnreachablePose: If the pose is out of reach.
        """
        from controllers.kernels import ik_kernel  # lazy: `import controllers` loads no numba

        raw = np.empty((8, 6))
        h = np.zeros(6) if hint is None else np.array(hint, dtype=np.float64)
        status = ik_kernel.solve_all(self._c, np.array(pose, dtype=np.float64), h, raw)
        if status != ik_kernel.SOLVED:
            raise UnreachablePose(raw[0, 0], unreachable_reason(status))
        sols: list[list[float]] = in_range(raw, self._lower, self._upper).tolist()
        return sols

    def branch_of(self, q: list[float]) -> Branch:
        """The branch label of a joint vector q [rad] (same definitions as the solver)."""
        sg = self.sigma
        c2, s2, c3, s3 = math.cos(q[1]), math.sin(q[1]), math.cos(q[2]), math.sin(q[2])
        c23, s23 = c2 * c3 - s2 * s3, s2 * c3 + c2 * s3
        x1 = self.a2 * c2 + self.a3 * c23 - sg * self.d4 * s23
        v = self.a3 * s3 + sg * self.d4 * c3
        right = x1 >= 0.0
        up = x1 * -v > 0.0 if x1 != 0.0 else -v > 0.0
        b = wrap(-sg * q[4])
        return Branch(
            "right" if right else "left", "up" if up else "down", "noflip" if b >= 0.0 else "flip"
        )


__all__ = ["REACH_TOL", "WRIST_SINGULAR_EPS", "PumaIK", "unreachable_reason"]
