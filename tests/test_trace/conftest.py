"""The guarded closed loop the hazard-trace checks inject their faults into.

``closed_loop`` (session-scoped, so ``@given`` checks may use it) builds the plant, the
scheme, the task and the guard with the monitor set forceguard's records define
(:func:`sim.monitor_set.monitor_set`), filtered through the check's mutation switch
(:func:`safety.pytest_plugin.current_mitigation`), runs the loop with the check's faults and
returns an :class:`Outcome` measured on the plant's *truth* (true contact
force, true tool motion), never on what the guard saw.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from controllers.schemes.factory import make_scheme
from monitors import GuardedController, Monitor, guard
from monitors.verdict import Reaction
from safety import store
from safety.pytest_plugin import current_mitigation
from sim.faults import FaultSet
from sim.loop import Trace, simulate
from sim.monitor_set import INTEGRITY, MonitorSet, monitor_set
from sim.plant import Plant, PlantConfig
from sim.task import make_task


@dataclass(frozen=True)
class Outcome:
    """One guarded closed-loop run, measured on the plant's truth.

    Attributes:
        trace: The loop's trace.
        guard: The guarded controller after the run (events, safe state).
        onset: Fault onset [s] (the earliest window start).
        removed: Monitor ids the mutation switch removed (empty normally).
        escaped: With ``contain=True``, the exception that escaped the guarded loop (``trace``
            is then None); None when the loop ran to the end.
    """

    trace: Trace
    guard: GuardedController
    onset: float
    removed: tuple[str, ...]
    escaped: BaseException | None = None

    def after(self, t0: float | None = None) -> np.ndarray:
        """Boolean mask of the samples at or after ``t0`` (default: the onset)."""
        return np.asarray(self.trace.t >= (self.onset if t0 is None else t0))

    def peak_force(self, t0: float | None = None) -> float:
        """Peak true contact-force magnitude after ``t0`` [N]."""
        f = np.linalg.norm(self.trace.wrench_true[:, :3], axis=1)[self.after(t0)]
        return float(f.max()) if f.size else 0.0

    def tcp_speed(self) -> np.ndarray:
        """True tool-point speed per sample [m/s] (finite differences of the tool position)."""
        p = self.trace.tool_pos
        v = np.zeros(len(p))
        v[1:] = np.linalg.norm(np.diff(p, axis=0), axis=1) / self.trace.control_period
        return v

    def peak_tcp_speed(self, t0: float | None = None) -> float:
        """Peak true tool-point speed after ``t0`` [m/s]."""
        v = self.tcp_speed()[self.after(t0)]
        return float(v.max()) if v.size else 0.0

    def peak_joint_speed_ratio(self, limits: np.ndarray, t0: float | None = None) -> float:
        """Peak of max_i |q̇_i| / limit_i after ``t0`` [-]."""
        r = np.abs(self.trace.dq[self.after(t0)]) / limits
        return float(r.max()) if r.size else 0.0

    def first_stop(self, monitors: Sequence[str] = ()) -> float:
        """Time of the first stop event (any, or of ``monitors``) at or after onset [s]; inf."""
        times = [
            e.t
            for e in self.guard.events
            if e.t >= self.onset - 1e-9
            and int(e.reaction) >= int(Reaction.STOP2)
            and (not monitors or e.monitor_id in monitors)
        ]
        return min(times) if times else float("inf")

    def motion_after(self, t0: float) -> float:
        """Largest tool displacement from its position at ``t0`` over the rest of the run [m]."""
        mask = self.after(t0)
        p = self.trace.tool_pos[mask]
        return float(np.linalg.norm(p - p[0], axis=1).max()) if len(p) else 0.0

    def first_time(self, condition: np.ndarray) -> float:
        """First sample time at or after onset where ``condition`` holds [s]; inf if never."""
        hits = np.flatnonzero(np.asarray(condition) & self.after())
        return float(self.trace.t[hits[0]]) if hits.size else float("inf")

    def force_magnitude(self) -> np.ndarray:
        """True contact-force magnitude per sample [N]."""
        return np.asarray(np.linalg.norm(self.trace.wrench_true[:, :3], axis=1))

    def position_error(self) -> np.ndarray:
        """True |tool − reference| position error per sample [m]."""
        return np.asarray(np.linalg.norm(self.trace.tool_pos - self.trace.ref_pos, axis=1))

    def peak_position_error(self, t0: float | None = None) -> float:
        """Peak |tool − reference| position error after ``t0`` [m]."""
        e = np.linalg.norm(self.trace.tool_pos - self.trace.ref_pos, axis=1)[self.after(t0)]
        return float(e.max()) if e.size else 0.0


class ClosedLoop:
    """Builds and runs guarded closed loops (one robot model and plant config per session)."""

    def __init__(self) -> None:
        self.config = PlantConfig()
        self.robot = Plant(self.config).robot
        self.limits = self.robot.limits
        self.defaults = {m.monitor_id: m for m in monitor_set(self.robot)}

    def monitor_set(self) -> MonitorSet:
        """A fresh monitor set of forceguard's records for the session's robot."""
        return monitor_set(self.robot)

    def monitor_config(self, monitor_id: str) -> Any:
        """The records' monitor set's configuration of ``monitor_id`` (its implemented limits)."""
        return self.defaults[monitor_id].config  # type: ignore[attr-defined]

    def run(
        self,
        scheme: str,
        faults: Sequence[str],
        *,
        duration: float,
        seed: int = 0,
        plant_config: PlantConfig | None = None,
        task_overrides: dict[str, float] | None = None,
        monitors: Sequence[Monitor] | None = None,
        scheme_overrides: dict[str, Any] | None = None,
        contain: bool = False,
    ) -> Outcome:
        """Run ``scheme`` with ``faults`` under the guard, as the running check's switch says.

        Args:
            scheme: A scheme name.
            faults: Fault specs (``KIND:PARAMS@T0-T1``).
            duration: Simulated time [s].
            seed: Seed of the fault set's random draws.
            plant_config: Plant configuration (default :class:`PlantConfig`).
            task_overrides: :func:`sim.task.make_task` overrides.
            monitors: The monitor set (default: the records', :meth:`monitor_set`).
            scheme_overrides: Config overrides for :func:`controllers.make_scheme`.
            contain: Return an exception escaping the loop in the outcome (see
                :meth:`run_task`).
        """
        config = plant_config or self.config
        task = make_task(
            scheme,
            wall_x=config.wall_x,
            tip_radius=config.tip_radius,
            **(task_overrides or {}),
        )
        return self.run_task(
            scheme,
            task,
            task.q0,
            faults,
            duration=duration,
            seed=seed,
            plant_config=config,
            monitors=monitors,
            scheme_overrides=scheme_overrides,
            contain=contain,
        )

    def run_task(
        self,
        scheme: str,
        task: Any,
        q0: np.ndarray,
        faults: Sequence[str],
        *,
        duration: float,
        seed: int = 0,
        plant_config: PlantConfig | None = None,
        monitors: Sequence[Monitor] | None = None,
        scheme_overrides: dict[str, Any] | None = None,
        contain: bool = False,
    ) -> Outcome:
        """Like :meth:`run`, with any task (``reference(t)``) and start configuration ``q0``.

        A mutant that removes other monitors is a design without those safety functions:
        the parameter-integrity monitor, which would refuse it, is left out with them.

        When the mutation removes ``finite_values``, the guard's own non-finite containment
        (SF-FINITE: its default finite-value check, and turning a controller exception or a
        non-finite torque into a category-0 stop) is switched off too
        (``guard(..., finite_check=False)``). With ``contain=True`` an exception escaping the
        loop is returned in :attr:`Outcome.escaped` instead of raised.
        """
        plant = Plant(plant_config or self.config)
        given = monitor_set(plant.robot, inputs=plant.inputs) if monitors is None else monitors
        mset = list(given)
        switch = current_mitigation()
        kept = switch.apply(mset)
        removed = tuple(m.monitor_id for m in mset if m not in kept)
        if removed and INTEGRITY not in removed:
            kept = [m for m in kept if m.monitor_id != INTEGRITY]
        options: dict[str, Any] = dict(given.guard_options) if isinstance(given, MonitorSet) else {}
        if "finite_values" in removed:
            options["finite_check"] = False
        guarded = guard(
            make_scheme(scheme, plant.robot, **(scheme_overrides or {})),
            kept,
            kinematics=plant.robot,
            control_period=plant.control_period,
            actuators=plant,
            **options,
        )
        hooks = FaultSet(faults, seed=seed)
        onset = min((f.t0 for f in hooks.faults), default=0.0)
        plant.reset(q0)
        if not contain:
            trace = simulate(plant, guarded, task, duration, hooks, scheme=scheme)
            return Outcome(trace, guarded, onset, removed)
        try:
            trace = simulate(plant, guarded, task, duration, hooks, scheme=scheme)
        except Exception as exc:  # what the guard let out of the loop: the check's finding
            return Outcome(None, guarded, onset, removed, escaped=exc)  # type: ignore[arg-type]
        return Outcome(trace, guarded, onset, removed)


@pytest.fixture(scope="session")
def closed_loop() -> ClosedLoop:
    """The guarded closed loop of the hazard-trace checks."""
    return ClosedLoop()


class Design:
    """The design values the checks promise, read from the safety-function records."""

    def __init__(self) -> None:
        self.records = store.load(Path(store.default_hazards_dir()))
        self.functions = {f.uid: f for f in self.records.safety_functions}

    def response_time(self, function_uid: str) -> float:
        """The function's ``max_response_time_s`` [s]."""
        return float(self.functions[function_uid].max_response_time_s)

    def parameter(self, function_uid: str, name: str) -> float:
        """A numeric design parameter of a safety function (in its record's unit)."""
        for p in self.functions[function_uid].parameters:
            if p.name == name:
                return float(p.value)  # type: ignore[arg-type]
        raise KeyError(f"{function_uid} has no parameter {name!r}")


@pytest.fixture(scope="session")
def design() -> Design:
    """Design values from the records (response times, limits)."""
    return Design()
