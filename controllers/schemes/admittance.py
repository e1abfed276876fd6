"""Position-based admittance control (seed paper Fig. 2 customary, Fig. 5 modified)."""

from __future__ import annotations

import numpy as np

from controllers.robot.interface import Robot
from controllers.schemes.configs import AdmittanceConfig
from controllers.schemes.force_prediction import ForcePredictor
from controllers.schemes.laws import ErrorLaw, ModifiedLaw
from controllers.schemes.servo import SchemeBase, measured
from controllers.types import CartesianReference, FloatArray, RobotState, Wrench


class AdmittanceController(SchemeBase):
    """Admittance control: a PID force compensator shifts the reference, a joint PD tracks it.

    On the three translational axes, or, when the reference carries the surface normal n,
    along n alone (X_C = n x_c, turning with the surface every step), with E = F_D − F (F the
    force the tool applies, −F_sensed)::

        X_C = k_p E + k_i ∫E dt + k_d dE_f/dt        (eq. 9–10; E_f first-order filtered)
        X_ref = X_D + X_C                           (each component of X_C bounded)
        τ = N + K_p (θ_ref − θ) + K_d (J⁻¹ Ẋ_D − θ̇) + J^T F

    with θ_ref − θ from the error law (customary J⁻¹(X_ref ⊖ X), modified IK(X_ref) − θ).
    F_D is ``reference.wrench[:3]``. Anti-windup by conditional integration: per axis the
    integral is held while |E| > ``config.max_force_error`` or while X_C is at its bound and
    E points further out (see :class:`~controllers.schemes.configs.AdmittanceConfig`).

    Args:
        robot: The controller's robot model (any :class:`~controllers.robot.interface.Robot`).
        config: Frozen configuration.
        law: Error law; the modified law on ``robot`` by default.
    """

    family = "admittance"

    def __init__(
        self,
        robot: Robot,
        config: AdmittanceConfig | None = None,
        law: ErrorLaw | None = None,
    ) -> None:
        cfg = config if config is not None else AdmittanceConfig()
        super().__init__(robot, cfg.pd, law if law is not None else ModifiedLaw(robot))
        self._config = cfg
        self._predictor = ForcePredictor(cfg.force_prediction)
        # state shared with the compiled step: (k_i ∫E dt [m], filtered E [N], first-step flag)
        self._st = np.zeros(7)
        self._integral = self._st[0:3]  # views
        self._e_filt = self._st[3:6]
        self._st[6] = 1.0
        self._setup_kernel((cfg.kp, cfg.ki, cfg.kd, cfg.tau_d, cfg.max_offset, cfg.max_force_error))

    @property
    def config(self) -> AdmittanceConfig:
        """The frozen configuration."""
        return self._config

    @property
    def offset(self) -> FloatArray:
        """The integral part of X_C, shape (3,) [m] (a copy)."""
        return np.array(self._integral)

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        """Joint torque command, shape (6,) [N·m].

        Raises:
            InputError: If the state or wrench is non-finite.
        """
        _, _, wl = measured(state, wrench)  # the tool applies f = −w
        dt = self._dt(state.t)
        terms = self._update_terms(state)
        wp = self._predictor.update(state.t, wrench.stamp, terms.T, wl)  # delay compensation
        return self._step(state, reference, wrench.vector if wp is wl else wp, dt)

    def reset(self) -> None:
        """Clear the integral and the derivative filter."""
        self._reset_base()
        self._predictor.reset()
        self._st[:] = 0.0
        self._st[6] = 1.0


__all__ = ["AdmittanceController"]
