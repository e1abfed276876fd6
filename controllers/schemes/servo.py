"""What the three scheme families share: input checks, the model terms, the step.

The inner position loop (seed paper eq. 14–16, Figs 1–6)::

    τ = N(θ, θ̇) + K_p (θ_ref − θ) + K_d (θ̇_ref − θ̇) + τ_extra
    K_p = ω_n² M',  K_d = 2 ζ ω_n M',  M' = diag M(θ)

N = C(θ, θ̇) θ̇ + g(θ) is Pinocchio's; θ_ref − θ comes from the error law (the seam: the
servo never asks which law it has); θ̇_ref = J(θ)⁻¹ Ẋ_ref is the same for both laws (a
velocity feed-forward, not a position error), so customary and modified differ in the position
error only.

Each family's step is written once, compiled (:mod:`controllers.kernels.scheme_kernels`), with
the law's parameters (:meth:`~controllers.schemes.laws.ErrorLaw.compiled`); what compiled code
cannot do (the IK of a pose off the closed form's regular path or outside the joint limits, the
pseudo-inverse of a singular Jacobian) it asks for, and :meth:`SchemeBase._step` answers
(:func:`controllers.schemes.handback.answer`) and steps again from the same state.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from controllers.errors import InputError
from controllers.kernels.params import servo_params
from controllers.robot.interface import Robot
from controllers.schemes.configs import JointPDConfig
from controllers.schemes.handback import answer
from controllers.schemes.laws import ErrorLaw
from controllers.schemes.model_terms import ModelTerms
from controllers.types import CartesianReference, FloatArray, RobotState, Wrench


def measured(state: RobotState, wrench: Wrench) -> tuple[list[float], list[float], list[float]]:
    """The measurement as plain lists (θ, θ̇, wrench), refusing non-finite values.

    Returns:
        ``(q, dq, w)``: 6 floats each [rad], [rad/s], [N, N·m].

    Raises:
        InputError: Naming ``state`` or ``wrench``.
    """
    ql: list[float] = state.q.tolist()
    dql: list[float] = state.dq.tolist()
    wl: list[float] = wrench.vector.tolist()
    # x − x is 0 for finite x and NaN for NaN/±inf; sums of Python floats are cheaper than
    # np.isfinite on 6-vectors (≈ 0.6 µs for all three checks)
    a = sum(ql) + sum(dql)
    if a - a != 0.0:
        raise InputError("state", "contains NaN or infinite joint values")
    b = sum(wl)
    if b - b != 0.0:
        raise InputError("wrench", "contains NaN or infinite values")
    return ql, dql, wl


def target_pose(rotation: FloatArray, x: float, y: float, z: float) -> list[float]:
    """A pose as 16 floats (row-major 4×4): ``rotation`` (3×3) and the position (x, y, z) [m]."""
    (a, b, c), (d, e, f), (g, h, i) = rotation.tolist()
    return [a, b, c, x, d, e, f, y, g, h, i, z, 0.0, 0.0, 0.0, 1.0]


_array = np.array
_empty = np.empty
#: The compiled steps' "no surface normal" (the configured force axes apply).
_NO_NORMAL = np.zeros(3)
_NO_NORMAL.setflags(write=False)
_NDARRAY = np.ndarray


class SchemeBase:
    """Common state and the step of every scheme.

    Args:
        robot: The controller's model.
        pd: Inner joint PD configuration.
        law: The error law (customary or modified).
    """

    family = "scheme"

    def __init__(self, robot: Robot, pd: JointPDConfig, law: ErrorLaw) -> None:
        from controllers.kernels import servo_kernel  # lazy: `import controllers` loads no numba
        from controllers.kernels.scheme_kernels import STEPS

        self.robot = robot
        self.law = law
        self._pd = pd
        self._t_prev: float | None = None
        self._terms = ModelTerms(robot)
        self._step_terms: ModelTerms | None = None
        self._k = servo_kernel
        self._step_fn: Any = STEPS[self.family]
        self._kern: Any = self._step_fn
        self._prm: FloatArray = np.zeros(0)
        self._st: FloatArray = np.zeros(0)  # the family's state (the family sets it)
        self._qref = np.zeros(6)  # the step's IK(X_ref) (modified law)
        self._aux = np.zeros(servo_kernel.AUX)  # what a NEED_* status is answered with
        self._ask = np.zeros(9)  # what it asks for
        #: IK(X_ref) as the law keeps it after a step (None: the law solves no IK)
        self._qref_list: list[float] | None = None
        #: Steps whose compiled code asked for a pseudo-inverse or an IK solution (singular,
        #: boundary, out of limits), since construction.
        self.compiled_fallbacks = 0

    def _setup_kernel(self, family: tuple[float, ...]) -> None:
        """The step's parameters: the law's, the inner PD's and the family's ``family``."""
        pd, spec = self._pd, self.law.compiled()
        self._prm = servo_params(
            law=spec.code,
            bounds=spec.bounds,
            ik_constants=spec.ik_constants,
            ik_solver=spec.ik_solver,
            omega_n=pd.omega_n,
            zeta=pd.zeta,
            contact_feedforward=pd.contact_feedforward,
            family=family,
        )

    def use_compiled(self, on: bool) -> bool:
        """Run the family's step compiled (on, the default) or interpreted (its ``py_func``).

        Both are the same function (:data:`controllers.kernels.scheme_kernels.STEPS`); the
        interpreted form is the tests' reference. Returns whether the compiled form is in use
        (False where kernels are off: ``FORCEGUARD_KERNELS=0``).
        """
        from controllers.kernels import jit

        fn = self._step_fn
        self._kern = fn if on or not jit.ENABLED else fn.py_func  # (numba's interpreted form)
        return self.compiled

    @property
    def compiled(self) -> bool:
        """Whether the step runs compiled (see :meth:`use_compiled`)."""
        from controllers.kernels import jit

        return jit.ENABLED and self._kern is self._step_fn

    def _step(
        self,
        state: RobotState,
        reference: CartesianReference,
        w: FloatArray | list[float],
        dt: float,
    ) -> FloatArray:
        """The family's step after the shared preamble: the torque, shape (6,) [N·m].

        Args:
            state: This step's state (its model terms are in ``self._terms``).
            reference: This step's reference.
            w: The (delay-compensated) wrench on the tool, 6 floats [N, N·m].
            dt: Time step [s].
        """
        terms, k, aux, ask = self._terms, self._k, self._aux, self._ask
        tau = _empty(6)
        wa = w if type(w) is _NDARRAY else _array(w)
        rot = reference.rotation
        nd = reference.normal
        if nd is None:
            nd = _NO_NORMAL
        status = self._kern(
            self._prm, self._st, state.q, state.dq, terms.M, terms.nle, terms.J, terms.T, wa,
            reference.position, rot, reference.velocity, reference.wrench, nd, dt, self._qref,
            tau, aux, ask,
        )  # fmt: skip
        if status != k.DONE:  # asks for what compiled code cannot do: answer, step again
            self.compiled_fallbacks += 1
            J, R_m = terms.J, terms.T[:3, :3]
            while status != k.DONE:
                answer(self.law, status, aux, ask, J, rot, R_m, state.q)
                status = self._kern(
                    self._prm, self._st, state.q, state.dq, terms.M, terms.nle, J, terms.T, wa,
                    reference.position, rot, reference.velocity, reference.wrench, nd, dt,
                    self._qref, tau, aux, ask,
                )  # fmt: skip
            given = aux[k.A_HAS_QREF] != 0.0
            aux[k.A_HAS_PINV : k.A_HAS_QREF + 1] = 0.0
            if given:  # the law answered (and kept) the target itself: nothing to publish
                self._qref_list = None
                return tau
        self._qref_list = self.law.remember(self._qref)
        return tau

    @property
    def name(self) -> str:
        """The scheme name, e.g. ``"modified-admittance"``."""
        return f"{self.law.name}-{self.family}"

    @property
    def step_terms(self) -> ModelTerms | None:
        """The model terms of the last ``compute``, or ``None``.

        ``None`` before the first ``compute`` and after :meth:`reset`; see
        :class:`controllers.types.StepTerms`.
        """
        return self._step_terms

    def _update_terms(self, state: RobotState) -> ModelTerms:
        """Evaluate this step's model terms at the state and publish them as ``step_terms``."""
        terms = self._terms
        terms.update(state.q, state.dq)
        self._step_terms = terms
        return terms

    def _dt(self, t: float) -> float:
        """Time since the previous call [s], clamped to [0, max_dt]; 0 on the first call."""
        prev = self._t_prev
        self._t_prev = t
        if prev is None:
            return 0.0
        dt = t - prev
        return 0.0 if dt <= 0.0 else min(dt, self._pd.max_dt)

    def _reset_base(self) -> None:
        self._t_prev = None
        self._step_terms = None
        self.law.reset()


__all__ = ["ModelTerms", "SchemeBase", "measured", "target_pose"]
