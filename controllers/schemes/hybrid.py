"""Hybrid position/force control (seed paper Fig. 3 customary, Fig. 6 modified)."""

from __future__ import annotations

import numpy as np

from controllers.robot.interface import Robot
from controllers.schemes.configs import HybridConfig
from controllers.schemes.force_prediction import ForcePredictor
from controllers.schemes.laws import ErrorLaw, ModifiedLaw
from controllers.schemes.servo import SchemeBase, measured
from controllers.types import CartesianReference, FloatArray, RobotState, Wrench


class HybridController(SchemeBase):
    """Hybrid control: PD on the position subspace, PI on the force subspace, τ = τ_p + τ_f.

    S = diag(s_x, s_y, s_z) from ``config.force_axes`` (s_j = 0 on a force axis), or, when the
    reference carries the surface normal n at the contact point, S = I − n nᵀ, turning with
    the surface every step; orientation is position-controlled. After contact is
    established::

        X_m = S X + (I − S) X_D                 (measured position, force axes replaced, §4.2)
        θ_ref − θ_m = law(X_D, X_m)             (customary J⁻¹(X_D ⊖ X_m) = J⁻¹ S (X_D ⊖ X);
                                                 modified IK(X_D) − IK(X_m))
        τ_p = N + K_p (θ_ref − θ_m) + K_d (J⁻¹ S Ẋ_D − θ̇) + J^T S F
        τ_f = J^T (I − S) [F_D + k_p E + k_i ∫E dt],  E = F_D − F
        τ = τ_p + τ_f

    F is the force the tool applies (−F_sensed), F_D = ``reference.wrench[:3]``. In the force
    subspace the paper's contact feed-forward J^T K_E (X − X_E) = J^T F is replaced by the set
    point F_D (they are equal once the force is tracked); feeding F forward there as well would
    close a unit positive force-feedback loop. Before contact the controller is a pure position
    controller (S = I) aiming ``approach_depth`` beyond X_D along F_D, and switches when the
    applied force on the force axes, along F_D's direction, exceeds ``contact_threshold``.
    When that force then stays below ``contact_threshold`` for ``contact_loss_time`` while
    the tool is more than ``contact_loss_distance`` short of X_D along F_D (knocked off the
    surface: the force subspace has no position restoring term), contact counts as lost: the
    force integral is cleared and the approach mode resumes until contact is established
    again (§5: "switch to a pure position controller until the contact is established"). So
    does a reference that asks for no force (F_D = 0 on the force axes, a retract) once the
    force has stayed below ``contact_threshold`` for ``contact_loss_time``.

    Args:
        robot: The controller's robot model (any :class:`~controllers.robot.interface.Robot`).
        config: Frozen configuration.
        law: Error law; the modified law on ``robot`` by default.
    """

    family = "hybrid"

    def __init__(
        self,
        robot: Robot,
        config: HybridConfig | None = None,
        law: ErrorLaw | None = None,
    ) -> None:
        cfg = config if config is not None else HybridConfig()
        super().__init__(robot, cfg.pd, law if law is not None else ModifiedLaw(robot))
        self._config = cfg
        self._predictor = ForcePredictor(cfg.force_prediction)
        # state shared with the compiled step: k_i ∫E dt [N] (3), the in-contact flag, the
        # time the force has been below the threshold in contact [s], the contact losses
        self._st = np.zeros(6)
        self._integral = self._st[0:3]  # a view
        axes = tuple(1.0 if a else 0.0 for a in cfg.force_axes)
        self._setup_kernel(
            (
                *axes,
                cfg.kp,
                cfg.ki,
                cfg.max_integral,
                cfg.contact_threshold,
                cfg.contact_loss_time,
                cfg.contact_loss_distance,
                cfg.approach_depth,
            ),
        )

    @property
    def config(self) -> HybridConfig:
        """The frozen configuration."""
        return self._config

    @property
    def in_contact(self) -> bool:
        """Whether the controller is in contact (force control active)."""
        return bool(self._st[3] != 0.0)

    @property
    def contact_losses(self) -> int:
        """How many times contact was lost (and the approach mode resumed) since reset."""
        return int(self._st[5])

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        """Joint torque command, shape (6,) [N·m].

        Raises:
            InputError: If the state or wrench is non-finite.
        """
        _, _, wl = measured(state, wrench)
        dt = self._dt(state.t)
        terms = self._update_terms(state)
        # Force on the tool (the tool applies f = −w), delay-compensated.
        wp = self._predictor.update(state.t, wrench.stamp, terms.T, wl)
        tau = self._step(state, reference, wrench.vector if wp is wl else wp, dt)
        if self._qref_list is not None and self._st[3] != 0.0:
            # in contact the law solved IK(X_D) near q for the reference's own pose
            terms.ik_reference_of = reference
            terms.ik_reference = self._qref_list
        return tau

    def reset(self) -> None:
        """Back to pure position control; clear the force integral."""
        self._reset_base()
        self._predictor.reset()
        self._st[:] = 0.0


__all__ = ["HybridController"]
