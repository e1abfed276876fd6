"""The guard: runs every monitor each step and applies the most severe reaction.

Per step: build the observation once; the finite-value check first, then every monitor (all
verdicts kept); the most severe reaction wins (``max``): LIMIT reduces the reference (force
set-point scaled, position rate-limited), STOP2 holds the stop pose under control, STOP1 holds
it until standstill and then removes torque (brakes), STOP0 removes torque at once (brakes).
A controlled stop in contact first releases the clamp: the hold pose backs off along the
sensed force (trusted sensor) or the task's contact normal −F_D (suspect sensor), at most
``max_release``, and stop monitoring bounds how far the tool may leave that path (tighter
when the sensor is suspect: the cause may be an actuator). Stops latch until
:meth:`GuardedController.reset` succeeds, which it refuses while a monitor
still asks for a stop. Every escalation is logged as an :class:`~monitors.verdict.Event`.

The guard never lets an exception or a non-finite torque out: a wrapped controller that raises
or returns NaN/inf, or any internal failure, is a category-0 stop with an event. (Only
``GuardConfig.finite_check=False``, for the mutation proof of SF-FINITE, switches that off.)

The independent channel: the guard evaluates its own model — the robot's compiled model (one
call per step, an implementation of the rigid-body model apart from the controllers' Pinocchio
model, sharing no data with it) — from the measured state (forward kinematics, Jacobian, RNEA,
IK of the reference), and never reads the controller's arrays. Sharing the
controller's model terms is the explicit opt-in ``guard(..., share_model=True)``: the
common-cause path FMEA-028 names (see :class:`~monitors.reactions.GuardConfig`).

The usual step: while running (RUN) with finite inputs the controller is stepped first with the
task reference — the very call RUN makes — then the observation is built and every monitor run.
If a reaction begins at that step, the controller is stepped again, at the same time, with the
reduced or hold reference (or not at all: torque off); in every other state the monitors run
before the controller. Each monitor's fast path is its own ``quick`` (None for a pass, else
the verdict); a pass is kept as data and its :class:`~monitors.verdict.Verdict` built
(``passed``) when :attr:`GuardedController.verdicts` is read. What a monitor means to the guard
is declared by the monitor (``compares_reference``, ``checks_sensor``), never looked up by id.

The safety outputs: given ``actuators`` (:mod:`monitors.actuators`), the guard switches safe
torque off and the brakes itself at every step, so a stop that removes torque reaches the
drives whatever the loop does with the returned torque. With ``channels=2`` it is the
monitoring channel (:mod:`monitors.second_channel`): its observation comes from its own
readings, it cross-monitors them against the controller's, and it switches both STO and brake
channels.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from controllers.robot.interface import Robot
from controllers.types import (
    CartesianReference,
    Controller,
    FloatArray,
    RobotState,
    StepTerms,
    Wrench,
)
from monitors.actuators import Actuators, SafeOutputs, safe_outputs
from monitors.base import Monitor
from monitors.channel import Configured, checked_arguments, own_model
from monitors.containment import OutputCheck
from monitors.errors import MonitorTripped
from monitors.event_log import EventLog, events_as_dicts, events_to_json
from monitors.finite import FiniteValuesMonitor
from monitors.observation import Observation, ObservationBuilder
from monitors.reactions import GuardConfig
from monitors.runner import MonitorRunner, Results
from monitors.safe_state import SafeStateMachine
from monitors.second_channel import SecondChannel, checked_io
from monitors.verdict import Event, Reaction, SafeState, Verdict

_REACTION = operator.itemgetter(2)  # Verdict.reaction
_LIMIT, _STOP2 = SafeState.LIMIT, SafeState.STOP2


class GuardedController:
    """A controller wrapped in runtime safety monitors; it has the controller's interface.

    Attributes:
        controller: The wrapped controller.
        monitors: The monitors, the finite-value check first.
        guard_config: How the guard reacts.
        model: The guard's own robot model (a copy of the one it was given).
        shares_model: Whether the observation uses the controller's own model terms
            (``share_model=True``, the common-cause opt-in); False by default.
        actuators: Where the guard switches STO and the brakes (None: nowhere; the caller
            must then apply :attr:`outputs` itself).
    """

    def __init__(
        self,
        controller: Controller,
        monitors: Iterable[Monitor],
        kinematics: Robot,
        config: GuardConfig | None = None,
        actuators: Actuators | None = None,
    ) -> None:
        cfg = config or GuardConfig()
        mons = checked_arguments(controller, monitors, kinematics, cfg)
        self.guard_config = cfg
        finite = [m for m in mons if isinstance(m, FiniteValuesMonitor)]
        default = FiniteValuesMonitor() if cfg.finite_check else None
        self._finite: Monitor | None = finite[0] if finite else default
        first = () if self._finite is None else (self._finite,)
        self.monitors: tuple[Monitor, ...] = (
            *first,
            *(m for m in mons if m is not self._finite),
        )
        self._runner = MonitorRunner(self.monitors, self._finite)
        # the monitors' declared roles: comparing with the task reference (left out while
        # stopped: the guard holds its own reference), checking the sensor (a stop one of
        # them asks for makes the force sensor suspect)
        self._reference_ids = frozenset(m.monitor_id for m in self.monitors if m.compares_reference)
        self._sensor_ids = frozenset(m.monitor_id for m in self.monitors if m.checks_sensor)
        self.controller = controller
        self.shares_model = cfg.share_model
        self.model = own_model(kinematics)
        self._output = OutputCheck(self.model.limits.torque, cfg.finite_check)
        self._zero = np.zeros(6)
        self._builder = ObservationBuilder(
            self.model, cfg.control_period, residual=cfg.model_residual
        )
        self._sm = SafeStateMachine(cfg)
        self._log = EventLog()
        self._verdicts: tuple[Verdict, ...] = ()
        # the latest step's monitor results (None: all passed) and observation, until
        # :attr:`verdicts` is read
        self._pending: tuple[Results | None, Observation] | None = None
        self._acting: tuple[Verdict, ...] | None = None  # None: the same as the verdicts
        self._strict_trip: Event | None = None
        #: The torque the output check let out unchanged and its values (for the residual)
        self._sent: tuple[FloatArray | None, list[float]] = (None, [])
        self.actuators = checked_io(actuators, cfg.channels)
        self._second = (
            SecondChannel(self.actuators, self.monitors) if cfg.channels == 2 else None  # type: ignore[arg-type]
        )
        self._outputs = safe_outputs(True, cfg.channels)
        self._clear_latch()

    # ---- the controller interface -------------------------------------------------------

    @property
    def config(self) -> Any:
        """The wrapped controller's config, or None for a controller without one.

        The guard's own is :attr:`guard_config`.
        """
        ctl = self.controller
        return ctl.config if isinstance(ctl, Configured) else None

    @property
    def events(self) -> list[Event]:
        """Every escalation so far (time order)."""
        return self._log.events

    @property
    def safe_state(self) -> SafeState:
        """RUN, LIMIT, STOP2, STOP1 or STOP0."""
        return self._sm.state

    @property
    def verdicts(self) -> tuple[Verdict, ...]:
        """The verdicts of the latest step, one per monitor run (finite-value check first).

        A pass is kept as data and its :class:`Verdict` built when first read (the guard's
        fast path); the values are the ones :meth:`~monitors.Monitor.check` gives.
        """
        pending = self._pending
        if pending is not None:
            self._pending = None
            self._verdicts = self._runner.verdicts(*pending)
        return self._verdicts

    @property
    def acting_verdicts(self) -> tuple[Verdict, ...]:
        """The verdicts the latest step's reaction was decided on.

        While stopped, the monitors comparing with the task reference are left out and stop
        monitoring (tool near the stop pose) is added; otherwise they are :attr:`verdicts`.
        """
        acting = self._acting
        return self.verdicts if acting is None else acting

    @property
    def torque_enabled(self) -> bool:
        """False once torque is removed (STOP0, and STOP1 at standstill)."""
        return self._sm.torque_on

    @property
    def brakes_engaged(self) -> bool:
        """True once the brakes should hold the joints (whenever torque is removed)."""
        return not self._sm.torque_on

    @property
    def outputs(self) -> SafeOutputs:
        """The safety outputs of the latest step (drive power, brakes, channels)."""
        return self._outputs

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        """Torque command, shape (6,) [N·m]: always finite, within the torque limits.

        With ``actuators``, the step's safety outputs (STO, brakes) are switched before it
        returns, also when it raises (``strict``).
        """
        try:
            return self._compute(state, reference, wrench)
        finally:
            if self.actuators is not None:
                out = safe_outputs(self._sm.torque_on, self.guard_config.channels)
                self._outputs = out
                self.actuators.actuate(out)
                if self._second is not None:
                    self._second.heartbeat()

    def _compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        try:
            tau = self._step(state, reference, wrench)
        except MonitorTripped:
            self._builder.tau_applied = None
            raise
        except Exception as exc:  # never let anything out
            if not self.guard_config.finite_check:
                raise
            t = float(state.t) if isinstance(state, RobotState) else math.nan
            self._internal_stop(t if math.isfinite(t) else math.nan, f"guard failure: {exc!r}")
            self._builder.tau_applied = None
            return self._zero.copy()
        # (_send returns either zeros or a finite request clipped to the limits: finite)
        # The model residual is checked in operation only (RUN, LIMIT): a controlled stop's
        # hold and release transients are not a sensor or actuator fault.
        if self._sm.state <= _LIMIT:  # (the list of the usual step's torque saves a tolist)
            sent = self._sent
            self._builder.tau_applied = sent[1] if sent[0] is tau else tau
        else:
            self._builder.tau_applied = None
        return tau

    def reset(self) -> bool:
        """Clear a latched stop; refused (returns False) while a monitor still asks for one.

        On success the monitors' history, the observation history and the wrapped controller
        are reset too, and torque is enabled again.
        """
        if any(v.reaction >= Reaction.STOP2 for v in self.verdicts):
            return False
        self._clear_latch()
        for m in self.monitors:
            m.reset()
        self._builder.reset()
        self._verdicts, self._pending, self._acting = (), None, None
        self.controller.reset()
        return True

    def write_events(self, path: str | Path) -> Path:
        """Write :attr:`events` as JSON lines (one object per line); returns the path."""
        return self._log.write(path)

    def events_as_dicts(self) -> list[dict[str, Any]]:
        """:attr:`events` as JSON-ready mappings (for a metrics file)."""
        return events_as_dicts(self._log.events)

    def latencies(self) -> dict[str, float]:
        """Each monitor's stated detection latency at the guard's control period [s]."""
        dt = self.guard_config.control_period
        return {m.monitor_id: m.latency(dt) for m in self.monitors}

    # ---- internals ----------------------------------------------------------------------

    def _clear_latch(self) -> None:
        self._sm.clear()
        self._log.clear_reactions()

    def _terms(self, q: FloatArray, dq: FloatArray) -> StepTerms | None:
        """The controller's terms of this state when sharing is opted in, else None."""
        if not self.shares_model:
            return None
        terms: StepTerms | None = self.controller.step_terms  # type: ignore[attr-defined]
        if terms is not None and (terms.q is not q or terms.dq is not dq):
            return None  # not this state's: the guard evaluates the model itself
        return terms

    def _step(self, state: RobotState, reference: CartesianReference, wrench: Wrench) -> FloatArray:
        # the state judged: the controller's, or the monitoring channel's own readings
        own = state if self._second is None else self._second.observe(state, self._outputs)
        q, dq = own.q, own.dq
        ql, dql, wl = q.tolist(), dq.tolist(), wrench.vector.tolist()
        finite = math.isfinite(sum(ql) + sum(dql) + sum(wl))
        sm = self._sm
        if not sm.state and finite:
            # RUN: the controller's step with the task reference, exactly the call RUN makes
            # below — made first (with share_model=True its model terms serve the observation)
            exc: Exception | None = None
            try:
                out = self.controller.compute(state, reference, wrench)
            except Exception as e:  # judged below, as _call would
                out, exc = None, e
            obs = self._builder.assemble(
                own, reference, wrench, ql, dql, wl, self._terms(q, dq), finite
            )
            results = self._runner.run(obs)
            self._pending = (results, obs)
            self._acting = None
            if results is None and not self._log.worst_by_id:  # the usual step: all passed
                return self._send(obs, out, exc)
            self._judge(results, obs)
            if not sm.state:  # still RUN: the early call is the step's
                return self._send(obs, out, exc)
        else:
            obs = self._builder.assemble(own, reference, wrench, ql, dql, wl, None, finite)
            results = self._runner.run(obs)
            self._pending = (results, obs)
            self._acting = None
            self._judge(results, obs)
        # a reaction began at this step (the early call is discarded: the controller is
        # stepped again with the reduced or hold reference, its clock not advanced, Δt = 0,
        # or not at all: torque off), or the guard was not running
        return self._act(obs, state, reference, wrench)

    def _judge(self, results: Results | None, obs: Observation) -> None:
        """Log and escalate on this step's monitor results (the most severe reaction wins)."""
        decided: Sequence[Verdict]
        sm = self._sm
        if sm.state >= _STOP2:
            ref_ids = self._reference_ids
            acting = tuple(v for v in self.verdicts if v.monitor_id not in ref_ids)
            acting = (*acting, sm.stop.verdict(obs, sm.torque_on))
            self._acting = acting
            decided = acting
            worst = max(map(_REACTION, acting))
        elif results is None:  # every monitor passed
            decided, worst = (), Reaction.PASS
        else:
            decided = [r for r in results if r is not None]
            worst = max(map(_REACTION, decided), default=Reaction.PASS)
        if worst or self._log.worst_by_id:
            trip = self._log.record(obs.t, decided)
            if trip is not None and self.guard_config.strict:
                self._strict_trip = trip
        if worst or sm.state:  # (nothing to escalate or release while all pass in RUN)
            sm.escalate(worst, decided, obs, self._sensor_ids)
        trip = self._strict_trip
        if trip is not None:
            self._strict_trip = None
            raise MonitorTripped(trip)

    def _act(
        self, obs: Observation, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        sm = self._sm
        st = sm.state
        if st == SafeState.RUN:
            return self._call(obs, state, reference, wrench)
        if st == SafeState.LIMIT:
            reduced = sm.governor.apply(reference, sm.factor, obs.dt)
            return self._call(obs, state, reduced, wrench)
        stop = sm.stop
        if not sm.torque_on or stop.hold is None:
            sm.torque_on = False
            return self._zero.copy()
        if st == SafeState.STOP1 and stop.standstill(obs) and not stop.releasing(obs):
            sm.torque_on = False
            return self._zero.copy()
        hold = stop.reference(obs)
        w = wrench if stop.trust_force else Wrench(self._zero, stamp=obs.t)
        return self._call(obs, state, hold, w)

    def _call(
        self, obs: Observation, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        try:
            out = self.controller.compute(state, reference, wrench)
        except Exception as exc:
            return self._send(obs, None, exc)
        return self._send(obs, out, None)

    def _send(self, obs: Observation, out: Any, exc: Exception | None) -> FloatArray:
        """The wrapped controller's result (or exception) checked: the torque to send."""
        if exc is not None:
            if not self.guard_config.finite_check:
                raise exc
            self._internal_stop(obs.t, f"controller raised {exc!r}")
            return self._zero.copy()
        tau, values, unchanged, problem = self._output(out)
        if tau is None:
            self._internal_stop(obs.t, problem)
            return self._zero.copy()
        self._builder.tau_request = values
        if unchanged:
            self._sent = (tau, values)
        return tau

    def _internal_stop(self, t: float, reason: str) -> None:
        self._sm.stop_now()
        e = Event(t, FiniteValuesMonitor.monitor_id, math.nan, 0.0, Reaction.STOP0, reason)
        self._log.append(e)
        self._verdicts = (
            *self.verdicts,
            Verdict(e.monitor_id, FiniteValuesMonitor.safety_function_id, Reaction.STOP0,
                    math.nan, 0.0, reason),
        )  # fmt: skip
        if self.guard_config.strict:
            raise MonitorTripped(e)


def guard(
    controller: Controller,
    monitors: Iterable[Monitor],
    *,
    kinematics: Robot,
    control_period: float = 1e-3,
    strict: bool = False,
    actuators: Actuators | None = None,
    **options: Any,
) -> GuardedController:
    """Wrap ``controller`` in ``monitors``.

    Args:
        controller: Anything with ``compute(state, reference, wrench)`` and ``reset()``.
        monitors: The monitors (e.g. :func:`monitors.default_monitors`); the finite-value
            check is added first if missing (unless ``finite_check=False``).
        kinematics: The robot model (any :class:`controllers.robot.interface.Robot`); the
            guard evaluates its own copy of it.
        control_period: Nominal control period [s].
        strict: Raise :class:`monitors.MonitorTripped` on every stop.
        actuators: Where the guard switches safe torque off and the brakes every step (the
            plant, or a user's interface to the drives; :class:`monitors.actuators.Actuators`).
            Without it the guard only returns torque and the caller must apply
            :attr:`GuardedController.outputs` itself, or a stop's brakes are lost.
        **options: Other :class:`monitors.reactions.GuardConfig` fields: ``share_model=True``
            (the common-cause opt-in: the observation from the controller's own model terms),
            ``finite_check=False`` (the mutation proof's switch for SF-FINITE), ``channels=2``
            (the guard as the monitoring channel; needs ``actuators``), …

    Returns:
        The guarded controller.
    """
    config = GuardConfig(control_period=control_period, strict=strict, **options)
    return GuardedController(controller, monitors, kinematics, config, actuators)


__all__ = ["GuardedController", "events_to_json", "guard"]
