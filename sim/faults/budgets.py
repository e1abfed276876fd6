"""Detection budgets from the hazard: process safety time minus the measured stopping time.

The process safety time of a fault kind is how long its fault may last before harm: the
shortest fault window for which the *unguarded* scenario (:data:`sim.faults.scenarios.SCENARIOS`)
shows its hazard, found by bisection on the window length (seed ``seed``; the hazard predicate
is taken as monotone in the window). The stopping time and distance (ISO 10218-1 stopping
performance) are measured on the nominal task of the same scheme: the cell's protective-stop
input (fault kind ``stop_demand``) with the stop category the guard first applied for the kind,
from the stop to standstill (every |q̇_i| below the guard's ``standstill_speed``). The budget
for detection is their difference; a monitor that needs longer is a finding, never a reason to
raise the budget.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from monitors import GuardConfig, Reaction, StopInputConfig, StopInputMonitor, guard
from sim.faults.scenarios import SCENARIOS, FaultScenario, run_scenario

#: Bisection stops when the window is known to this resolution [s].
RESOLUTION = 0.005
#: Upper end of the search for an open fault window [s].
OPEN_WINDOW = 1.0


@dataclass(frozen=True)
class BudgetMeasurement:
    """One fault kind's measured figures (seconds after the onset, metres).

    Attributes:
        kind: The fault kind.
        process_safety_time_s: Shortest unguarded fault window that shows the hazard [s]
            (None: the hazard does not occur within the scenario's window).
        stop: The stop category the guard first applied for the kind.
        stopping_time_s: From the stop to standstill on the nominal task [s].
        stopping_distance_m: TCP travel over that time [m].
        measured_detection_s: The guarded scenario's first detection [s] (None: none).
        seed: The seed of the scenario runs.
    """

    kind: str
    process_safety_time_s: float | None
    stop: str
    stopping_time_s: float
    stopping_distance_m: float
    measured_detection_s: float | None
    seed: int

    @property
    def budget_s(self) -> float | None:
        """Process safety time minus stopping time [s] (None without a process safety time)."""
        if self.process_safety_time_s is None:
            return None
        return self.process_safety_time_s - self.stopping_time_s

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (with the budget)."""
        return {**dataclasses.asdict(self), "budget_s": self.budget_s}


def time_to_harm(scenario: FaultScenario, seed: int = 0) -> float | None:
    """The shortest fault window [s] for which the unguarded scenario shows its hazard."""
    hi = scenario.window if math.isfinite(scenario.window) else OPEN_WINDOW

    def harmful(window: float) -> bool:
        case = dataclasses.replace(scenario, window=window)
        return bool(scenario.hazard(run_scenario(case, guarded=False, seed=seed)))

    if not harmful(hi):
        return None
    lo = 0.0
    while hi - lo > RESOLUTION:
        mid = 0.5 * (lo + hi)
        if harmful(mid):
            hi = mid
        else:
            lo = mid
    return round(hi, 6)


def stopping(scheme: str, stop: Reaction, *, onset: float = 2.0) -> tuple[float, float]:
    """Stopping time [s] and TCP distance [m] of a ``stop`` on the nominal task of ``scheme``."""
    from controllers.schemes import make_scheme
    from sim.faults import FaultSet
    from sim.loop import simulate
    from sim.monitor_set import monitor_set
    from sim.workspace import scheme_settings, setup

    plant, task = setup(scheme)
    plant.reset(task.q0)
    monitors = [
        StopInputMonitor(plant.inputs, StopInputConfig(stop=stop))
        if m.monitor_id == "stop_input"
        else m
        for m in monitor_set(plant.robot, inputs=plant.inputs)
        if m.monitor_id != "parameter_integrity"  # a stop other than the records' own
    ]
    config = GuardConfig(control_period=plant.control_period)
    guarded: Any = guard(
        make_scheme(scheme, plant.robot, **scheme_settings(task)),
        monitors,
        kinematics=plant.robot,
        control_period=plant.control_period,
        actuators=plant,  # the stop switches the plant's STO and brakes, as in a cell
    )
    hooks = FaultSet([f"stop_demand@{onset:g}"])
    trace = simulate(plant, guarded, task, onset + 1.5, hooks, scheme=scheme)
    after = trace.t >= onset
    still = np.max(np.abs(trace.dq), axis=1) < config.standstill_speed
    idx = np.flatnonzero(after & still)
    end = int(idx[0]) if idx.size else len(trace.t) - 1
    start = int(np.flatnonzero(after)[0])
    path = trace.tool_pos[start : end + 1]
    distance = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0
    return float(trace.t[end] - trace.t[start]), distance


def measure(kind: str, seed: int = 0) -> BudgetMeasurement:
    """Measure a fault kind's process safety time, stopping performance and detection."""
    scenario = SCENARIOS[kind]
    guarded = run_scenario(scenario, guarded=True, seed=seed)
    stops = [Reaction[r] for _, _, r in guarded.events if Reaction[r] >= Reaction.STOP2]
    stop = stops[0] if stops else Reaction.STOP0
    stop_time, stop_distance = stopping(scenario.scheme, stop)
    return BudgetMeasurement(
        kind=kind,
        process_safety_time_s=time_to_harm(scenario, seed),
        stop=stop.name,
        stopping_time_s=round(stop_time, 6),
        stopping_distance_m=round(stop_distance, 6),
        measured_detection_s=guarded.detected_after,
        seed=seed,
    )


__all__ = ["OPEN_WINDOW", "RESOLUTION", "BudgetMeasurement", "measure", "stopping", "time_to_harm"]
