"""Position-based second-order impedance control (seed paper Fig. 1 customary, Fig. 4 modified)."""

from __future__ import annotations

import numpy as np

from controllers.robot.interface import Robot
from controllers.schemes.configs import ImpedanceConfig
from controllers.schemes.force_prediction import ForcePredictor
from controllers.schemes.laws import ErrorLaw, ModifiedLaw
from controllers.schemes.servo import SchemeBase, measured
from controllers.types import CartesianReference, FloatArray, RobotState, Wrench


class ImpedanceController(SchemeBase):
    """Impedance control: a target impedance shapes the reference, a joint PD tracks it.

    The modified desired trajectory X_I solves eq. 4 on the translational axes::

        M ẍ_I + D ẋ_I + K x_I = −F + M ẍ_D + D ẋ_D + K x_D,   X_I(0) = X_D(0), Ẋ_I(0) = Ẋ_D(0)

    with F the force the tool applies to the environment (= −F_sensed) — on the three base
    axes, or, when the reference carries the surface normal n, along n alone (x_I − x_D = n e,
    the tangential target stiff), turning with the surface every step — and, per axis,
    K = M ω_n², D = 2 ζ ω_n M. It is integrated in the offset e = X_I − X_D
    (M ë + D ė + K e = −F) by semi-implicit Euler at the call interval. The orientation
    target is R_D (a point contact carries no moment). There is no force set-point: the
    contact force is driven toward zero. Then::

        τ = N + K_p (θ_ref − θ) + K_d (J⁻¹ Ẋ_I − θ̇) + J^T F

    with θ_ref − θ from the error law (customary J⁻¹(X_I ⊖ X), modified IK(X_I) − θ).

    Args:
        robot: The controller's robot model (any :class:`~controllers.robot.interface.Robot`).
        config: Frozen configuration.
        law: Error law; the modified law on ``robot`` by default.
    """

    family = "impedance"

    def __init__(
        self,
        robot: Robot,
        config: ImpedanceConfig | None = None,
        law: ErrorLaw | None = None,
    ) -> None:
        cfg = config if config is not None else ImpedanceConfig()
        super().__init__(robot, cfg.pd, law if law is not None else ModifiedLaw(robot))
        self._config = cfg
        self._predictor = ForcePredictor(cfg.force_prediction)
        self._inv_m = 1.0 / cfg.mass
        self._k_over_m = cfg.omega_n**2
        self._d_over_m = 2.0 * cfg.zeta * cfg.omega_n
        # the filter state, shared with the compiled step: (X_I − X_D [m], Ẋ_I − Ẋ_D [m/s])
        self._st = np.zeros(6)
        self._e = self._st[0:3]  # views
        self._de = self._st[3:6]
        self._setup_kernel((self._inv_m, self._d_over_m, self._k_over_m))

    @property
    def config(self) -> ImpedanceConfig:
        """The frozen configuration."""
        return self._config

    @property
    def offset(self) -> FloatArray:
        """Current X_I − X_D, shape (3,) [m] (a copy)."""
        return np.array(self._e)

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
        # Force on the tool = −F, delay-compensated.
        wp = self._predictor.update(state.t, wrench.stamp, terms.T, wl)
        return self._step(state, reference, wrench.vector if wp is wl else wp, dt)

    def reset(self) -> None:
        """Return the impedance filter to X_I = X_D, Ẋ_I = Ẋ_D."""
        self._reset_base()
        self._predictor.reset()
        self._st[:] = 0.0


__all__ = ["ImpedanceController"]
