"""The observation: everything the monitors look at in one control step, computed once.

The guard builds one :class:`Observation` per step with :class:`ObservationBuilder`: forward
kinematics, the Jacobian, the tool twist, the pose error to the reference, the elbow point, the
IK of the reference and the model residual are computed here exactly once and shared by every
monitor (the monitors themselves compare Python floats, which is what keeps the default set
cheap). Speed: this runs every control cycle in Python, so every quantity is computed from the
fewest numpy calls (one ``tolist`` per array, products in numpy, the rest on floats).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from controllers.errors import ControllersError
from controllers.robot.interface import Robot
from controllers.types import CartesianReference, FloatArray, RobotState, StepTerms, Wrench

_NAN3 = [math.nan] * 3
_NAN6 = [math.nan] * 6
_NAN44 = np.full((4, 4), np.nan)
_NAN44.flags.writeable = False
_NAN66 = np.full((6, 6), np.nan)
_NAN66.flags.writeable = False
_new = tuple.__new__  # an Observation without the named tuple's Python-level __new__
_empty = np.empty
_HIST = 16  # controllers.kernels.model_kernel.HIST (not imported: that module is compiled)
_OUT = 28  # controllers.kernels.model_kernel.OUT


class Observation(NamedTuple):
    """One control step as the monitors see it (base frame, SI units).

    Lists are Python floats for cheap scalar math; arrays are read-only. When an input is not
    finite (``finite`` is False) the kinematic fields hold NaN and only the finite-value monitor
    is run.

    Attributes:
        t: Time of the state [s].
        dt: Time since the previous observation [s] (the control period at the first step).
        missed: Control cycles missed since the previous observation (0 when on time).
        finite: Whether q, dq and the sensed wrench are all finite.
        nonfinite: Names of the non-finite inputs, e.g. ``"q, wrench"``; ``""`` when finite.
        state: The measured joint state.
        q: Joint positions, 6 floats [rad].
        dq: Joint speeds, 6 floats [rad/s].
        reference: The reference passed to the guard (before any reduction).
        wrench: The sensed wrench (environment on tool).
        force: Sensed force, 3 floats [N].
        force_norm: ‖force‖ [N].
        moment_norm: ‖sensed moment‖ [N·m].
        force_prev: Sensed force of the previous observation (None at the first) [N].
        stamp: Sensor stamp of this sample [s] (None when the sensor gives none).
        tool_position: Tool point, 3 floats [m].
        tool_pose: Tool pose T(q), (4, 4) (the step's T, which may be the wrapped controller's
            working array: valid until its next compute); :attr:`tool_rotation` is its
            rotation block.
        tool_jacobian: Geometric Jacobian J(q) at the tool point, (6, 6), rows [v; ω], base
            frame (the step's J; the same validity as ``tool_pose``).
        position_error: ‖p_ref − p_tool‖, the tool's distance from the reference position [m].
        orientation_error: The angle of R_refᵀ·R_tool, θ = acos((tr(R_refᵀR) − 1)/2) [rad].
        tool_twist: J(q)·dq, 6 floats [m/s, rad/s].
        tcp_speed: ‖linear part of the tool twist‖ [m/s].
        elbow_position: Elbow point, 3 floats [m].
        elbow_speed: Elbow point speed by backward difference over ``dt`` [m/s] (0 at first).
        ik_reference: IK(reference pose) on the branch nearest q, 6 floats [rad]; None if the
            reference is unreachable.
        ik_reference_prev: The previous step's ``ik_reference`` (None at the first step).
        ik_problem: Why ``ik_reference`` is None; ``""`` otherwise.
        tau_request: The wrapped controller's raw (unclipped) torque request of the previous
            step, 6 floats [N·m]; None before the first.
        residual: Model-based plausibility residual of the sensed wrench, 6 floats [N·m]:
            r = M(q)·(q̇_k − q̇_(k−1))/Δt + C(q, q̇)q̇ + g(q) − τ_(k−1) − J(q)ᵀ·F_sensed,
            which is 0 when the sensor, the actuators and the model agree (the plant obeys
            M q̈ + C q̇ + g = τ + Jᵀ F_env). None when the model has no dynamics, at the first
            step, or while the guard is stopping or stopped.
        residual_scale: max_i |(J(q)ᵀ·F_sensed)_i| [N·m], the size the residual is relative to.
    """

    t: float
    dt: float
    missed: int
    finite: bool
    nonfinite: str
    state: RobotState
    q: list[float]
    dq: list[float]
    reference: CartesianReference
    wrench: Wrench
    force: list[float]
    force_norm: float
    moment_norm: float
    force_prev: list[float] | None
    stamp: float | None
    tool_position: list[float]
    tool_pose: FloatArray
    tool_jacobian: FloatArray
    position_error: float
    orientation_error: float
    tool_twist: list[float]
    tcp_speed: float
    elbow_position: list[float]
    elbow_speed: float
    ik_reference: list[float] | None
    ik_reference_prev: list[float] | None
    ik_problem: str
    tau_request: list[float] | None
    residual: list[float] | None
    residual_scale: float

    @property
    def tool_rotation(self) -> FloatArray:
        """Tool orientation, (3, 3): a view of :attr:`tool_pose` (valid as long as it is)."""
        return self.tool_pose[:3, :3]


class ObservationBuilder:
    """Builds one :class:`Observation` per step and remembers what the next one needs.

    The builder evaluates the model itself, in one compiled call per step (the robot's
    :meth:`~controllers.robot.interface.Robot.compiled_model`, built from its description and
    IK family): the forward kinematics and the Jacobian at q, the elbow point,
    the IK of the reference nearest q (the arm's compiled closed form; a reference it does not
    solve is asked of the robot's ``ik_near_reference``, which answers or says why not) and
    the residual's M(q)q̈ + C(q, q̇)q̇ + g(q) by the recursive Newton–Euler algorithm. That
    evaluation is an implementation of its own of the rigid-body model, not the controllers'
    Pinocchio model, and the builder's instance shares no cache or buffer with anything (the
    independent channel).

    Given the wrapped controller's own model terms of the step (``terms``: only with the
    guard's explicit ``share_model=True``), T and J are the controller's and the residual's
    M(q)q̈ + C(q, q̇)q̇ + g(q) is ``M·q̈ + nle`` from its M and nle, and the controller's IK of
    the reference is taken when it solved that very question: the model is then shared with
    the controller, a common-cause path (FMEA-028, :class:`monitors.GuardConfig`).

    Args:
        robot: The robot model (the guard's own instance).
        control_period: The nominal control period [s], for ``missed``.
        residual: Whether the model residual is computed (default True). False only for
            hand-made states that need not obey the rigid-body model (tests); then
            :attr:`Observation.residual` is always None.
    """

    def __init__(self, robot: Robot, control_period: float, *, residual: bool = True) -> None:
        self._robot = robot
        self._period = control_period
        self._p14 = 1.4 * control_period
        self._residual = residual
        # the array form of ik(T, near=q) for T = [R, p; 0, 1], R known to be a rotation (a
        # CartesianReference checked it): asked when the compiled closed form gives no answer
        self._ik_near: Callable[[FloatArray, FloatArray, FloatArray], list[float]] = (
            robot.ik_near_reference
        )
        model = robot.compiled_model()  # its own instance: no data shared with anything
        self._observe = model.observe
        self._mp, self._ikp = model.mp, model.ikp
        self._M0 = np.zeros((6, 6))  # (the kernel's M and nle when the model is its own)
        self._nle0 = np.zeros(6)
        self.reset()

    def reset(self) -> None:
        """Forget the previous step (after a guard reset)."""
        self._t_prev: float | None = None
        self._force_prev: list[float] | None = None
        self._elbow_prev: list[float] | None = None
        self._ik_prev: list[float] | None = None
        self._dq_prev: bool = False  # whether the kernel's history holds a previous q̇
        #: the compiled model's history: previous q̇, applied τ, 1/Δt, flags (model_kernel.H_*)
        self._hist = np.zeros(_HIST)
        self.tau_request: list[float] | None = None
        #: The torque the guard sent at the previous step (what the plant applied), 6 values
        #: [N·m] (a list or an array).
        self.tau_applied: FloatArray | list[float] | None = None

    def build(
        self,
        state: RobotState,
        reference: CartesianReference,
        wrench: Wrench,
        terms: StepTerms | None = None,
    ) -> Observation:
        """Compute the observation of one step.

        Args:
            state: The measured joint state.
            reference: The task reference.
            wrench: The sensed wrench.
            terms: The model terms the wrapped controller evaluated at exactly this state
                (``terms.q is state.q and terms.dq is state.dq``), or None: then
                the builder evaluates the model itself (forward kinematics, Jacobian, RNEA).
        """
        ql = state.q.tolist()
        dql = state.dq.tolist()
        wl = wrench.vector.tolist()
        return self.assemble(state, reference, wrench, ql, dql, wl, terms)

    def assemble(
        self,
        state: RobotState,
        reference: CartesianReference,
        wrench: Wrench,
        ql: list[float],
        dql: list[float],
        wl: list[float],
        terms: StepTerms | None = None,
        finite: bool | None = None,
    ) -> Observation:
        """:meth:`build` from the inputs already converted to lists.

        ``ql``, ``dql``, ``wl`` are ``state.q.tolist()``, ``state.dq.tolist()`` and
        ``wrench.vector.tolist()``, for a caller that needed them first; ``finite``, when
        given, is ``math.isfinite(sum(ql) + sum(dql) + sum(wl))`` (the caller's own test).
        """
        t = float(state.t)
        t_prev = self._t_prev
        if t_prev is None:
            dt, missed = self._period, 0
        else:
            dt = t - t_prev
            # (below 1.4 periods round(dt/period) ≤ 1: no cycle missed, without the division)
            missed = 0 if dt < self._p14 else max(0, round(dt / self._period) - 1)
            if dt <= 0.0:
                dt = self._period
        force = wl[:3]
        f0, f1, f2, m0, m1, m2 = wl
        force_norm = math.sqrt(f0 * f0 + f1 * f1 + f2 * f2)
        moment_norm = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
        force_prev = self._force_prev
        ik_prev = self._ik_prev
        self._t_prev = t
        if finite is None:
            finite = math.isfinite(sum(ql) + sum(dql) + sum(wl))
        if not finite:
            bad = [
                name
                for name, values in (("q", ql), ("dq", dql), ("wrench", wl))
                if not math.isfinite(sum(values))
            ]
            self._force_prev = None
            self._elbow_prev = None
            self._ik_prev = None
            self._dq_prev = False
            return Observation(
                t, dt, missed, False, ", ".join(bad), state, ql, dql, reference, wrench, force,
                force_norm, moment_norm, force_prev, wrench.stamp, _NAN3, _NAN44, _NAN66, math.nan,
                math.nan, _NAN6, math.nan, _NAN3, math.nan, None, ik_prev, "inputs not finite",
                self.tau_request, None, 0.0,
            )  # fmt: skip
        q = state.q
        dq = state.dq
        hist = self._hist
        tau = self.tau_applied
        if self._dq_prev and tau is not None and self._residual:
            hist[6:12] = tau  # (H_TAU)
            hist[12] = 1.0 / dt  # (H_INV_DT)
            hist[13] = 1.0  # (H_RESIDUAL)
        else:
            hist[13] = 0.0
        if terms is None:  # the guard's own model: T, J, RNEA and IK evaluated here
            T, J = _empty((4, 4)), _empty((6, 6))
            M, nle, given_ik = self._M0, self._nle0, False
            hist[14] = 0.0  # (H_SHARED)
        else:  # the controller's evaluation at this very state (share_model=True)
            T, J, M, nle = terms.T, terms.J, terms.M, terms.nle
            # the controller solved this very question at this very q (the modified hybrid in
            # contact): its answer is the nearest solution, inside the limits
            given_ik = terms.ik_reference_of is reference
            hist[14] = 1.0
        hist[15] = 1.0 if given_ik else 0.0  # (H_SKIP_IK)
        out = _empty(_OUT)
        ik_status = self._observe(
            self._mp, self._ikp, q, dq, wrench.vector, reference.rotation, reference.position,
            hist, T, J, M, nle, out,
        )  # fmt: skip
        o = out.tolist()
        twist = o[0:6]
        elbow = o[6:9]
        ep = self._elbow_prev
        if ep is None:
            elbow_speed = 0.0
        else:
            e0, e1, e2 = elbow[0] - ep[0], elbow[1] - ep[1], elbow[2] - ep[2]
            elbow_speed = math.sqrt(e0 * e0 + e1 * e1 + e2 * e2) / dt
        ik_ref: list[float] | None
        problem = ""
        if ik_status == 0:  # (model_kernel.IK_SOLVED)
            ik_ref = o[12:18]
        elif given_ik:
            ik_ref = list(terms.ik_reference or ())  # type: ignore[union-attr]
        else:  # ik(T, near=q) of the reference's own (checked) rotation and position
            try:
                ik_ref = self._ik_near(reference.rotation, reference.position, q)
            except (ControllersError, ValueError, ArithmeticError) as exc:
                ik_ref, problem = None, f"IK of the reference failed: {exc}"
        if hist[13]:
            residual: list[float] | None = o[18:24]
            scale_ = o[24]
        else:
            residual, scale_ = None, 0.0
        self._dq_prev = True
        self._force_prev = force
        self._elbow_prev = elbow
        self._ik_prev = ik_ref
        return _new(Observation, (
            t, dt, missed, True, "", state, ql, dql, reference, wrench, force, force_norm,
            moment_norm, force_prev, wrench.stamp, o[25:28], T, J,
            o[9], o[10], twist, o[11], elbow, elbow_speed, ik_ref, ik_prev,
            problem, self.tau_request, residual, scale_,
        ))  # fmt: skip


__all__ = ["Observation", "ObservationBuilder"]
