"""Running one closed-loop fault case and measuring its :class:`Outcome`.

The guard is built with the plant as its actuators: its stops switch the plant's safe torque
off and brakes directly (one channel, or both with ``channels=2``), so once the drives have no
power no actuator fault can add torque, and a stuck STO contact or brake output shows as it
would. The plant's own watchdog and drive state are read every cycle: a stop the drives make
on their own (the watchdog after a controller hang) counts as a detection, and the drives
unpowered with every brake applied as a safe state.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Collection, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from controllers.types import CartesianReference, FloatArray, RobotState, Wrench
from sim.faults.fault_set import FaultSet
from sim.faults.registry import parse_fault_spec


class ScenarioLike(Protocol):
    """What :func:`run_scenario` needs of a scenario (a ``sim.faults.scenarios.FaultScenario``)."""

    @property
    def kind(self) -> str:
        """Fault kind."""
        ...

    @property
    def scheme(self) -> str:
        """Scheme name."""
        ...

    @property
    def window(self) -> float:
        """Fault duration [s]."""
        ...

    @property
    def safe_states(self) -> tuple[str, ...]:
        """Guard states that count as safe."""
        ...

    def spec(self, seed: int) -> tuple[str, float]:
        """The fault spec of case ``seed`` and its onset [s]."""
        ...

    def demand_spec(self, t0: float) -> str:
        """The demand injected after a latent fault with onset ``t0`` ("" for none)."""
        ...


@dataclass(frozen=True)
class Outcome:
    """What one scenario run showed (times in s after the fault onset unless stated).

    Attributes:
        kind: Fault kind.
        scheme: Control scheme.
        seed: Seed of the case.
        guarded: Whether the default guard was on.
        spec: The fault spec used.
        t0: Fault onset [s, simulation time].
        peak_force: Largest true ‖F‖ at the tip after the onset [N].
        peak_force_before: Largest true ‖F‖ in the steady part before the onset [N].
        peak_tcp_speed: Largest TCP speed after the onset [m/s].
        max_deviation: Largest ‖p_tool − p_ref‖ after the onset, while torque was on [m].
        peak_joint_speed: Largest |q̇_i| after the onset [rad/s].
        final_force: Largest true ‖F‖ over the last 0.2 s of the fault window (or of the run
            when the window is open): a clamping force [N].
        blind_time: How long the fault acted while the robot ran (RUN or LIMIT) [s]: without
            the guard, the whole window.
        safe_state: The guard's final state name ("" without the guard).
        detected_after: First guard event after the onset, or None.
        safe_after: When the guard first reached its final state, or None.
        events: Guard events after the onset, as (t, monitor_id, reaction) tuples.
        exception: The text of an exception that escaped the loop ("" if none).
        nonfinite_torques: Cycles where the loop had to replace a non-finite torque.
        controller_errors: Cycles where the controller raised (lost cycles).
        diverged: Whether the loop stopped the run as diverged.
        channels: The guard's architecture (1 or 2; 1 without the guard).
        demand: The demand's fault spec after a latent fault ("" for none).
        drift_after_power_off: Largest tool displacement from where it was when the drives
            first lost power after the onset, over the rest of the run (0 if they never did):
            a fall [m].
        drive_powered_at_end: Whether the plant's drives had power at the end of the run.
    """

    kind: str
    scheme: str
    seed: int
    guarded: bool
    spec: str
    t0: float
    peak_force: float
    peak_force_before: float
    peak_tcp_speed: float
    max_deviation: float
    peak_joint_speed: float
    final_force: float
    blind_time: float
    safe_state: str
    detected_after: float | None
    safe_after: float | None
    events: tuple[tuple[float, str, str], ...]
    exception: str
    nonfinite_torques: int
    controller_errors: int
    diverged: bool
    channels: int = 1
    demand: str = ""
    drift_after_power_off: float = 0.0
    drive_powered_at_end: bool = True

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready mapping."""
        d = dict(self.__dict__)
        d["events"] = [list(e) for e in self.events]
        return d


class _DriveLog:
    """Hooks wrapper: the plant's drive state (powered, every brake applied) each cycle."""

    def __init__(self, hooks: FaultSet) -> None:
        self.hooks = hooks
        self.t: list[float] = []
        self.powered: list[bool] = []
        self.braked: list[bool] = []

    def plant(self, t: float, plant: Any) -> None:
        self.hooks.plant(t, plant)
        self.t.append(t)
        self.powered.append(plant.drive_powered)
        self.braked.append(plant.brakes_on)

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        return self.hooks.measurement(t, state, wrench)

    def reference(self, t: float, ref: CartesianReference) -> CartesianReference:
        return self.hooks.reference(t, ref)

    def delivered(self, t: float) -> bool:
        return self.hooks.delivered(t)

    def command(self, t: float, tau: FloatArray) -> FloatArray:
        return self.hooks.command(t, tau)


class _Recorder:
    """Forwards to the guarded controller and records its state after every call."""

    def __init__(self, guarded: Any) -> None:
        self.g = guarded
        self.config = getattr(guarded, "config", None)
        self.history: list[tuple[float, str, bool]] = []

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        tau: FloatArray = self.g.compute(state, reference, wrench)
        self.history.append((float(state.t), self.g.safe_state.name, self.g.torque_enabled))
        return tau

    def reset(self) -> None:
        self.g.reset()


_LOCAL = threading.local()  # one plant per thread: Dask workers run cases in threads


def _context(scheme: str, robot: str = "puma560") -> tuple[Any, Any, Any]:
    """Robot, plant and task per thread and arm (built once: model compilation is slow)."""
    from sim.workspace import setup

    contexts: dict[str, Any] | None = getattr(_LOCAL, "contexts", None)
    if contexts is None:
        contexts = _LOCAL.contexts = {}
    if robot not in contexts:
        plant, _ = setup(scheme, robot)
        contexts[robot] = plant.robot, plant, {}
    arm, plant, tasks = contexts[robot]
    if scheme not in tasks:
        tasks[scheme] = setup(scheme, arm)[1]
    return arm, plant, tasks[scheme]


def run_scenario(
    scenario: ScenarioLike | str,
    *,
    guarded: bool,
    seed: int = 0,
    post: float = 0.3,
    guard_options: Mapping[str, Any] | None = None,
    without: Collection[str] = (),
    robot: str = "puma560",
    channels: int = 1,
    hazards: str | Path | None = None,
) -> Outcome:
    """Run one case: the scenario's scheme, its fault at the seeded onset, ``post`` s after.

    ``robot`` is the built-in arm (its plant and task from :func:`sim.workspace.setup`), its
    monitors the ones the safety functions of the records folder ``hazards`` define
    (:func:`sim.monitor_set.monitor_set`; default forceguard's own).

    ``guard_options`` are :class:`monitors.GuardConfig` fields for the guard (e.g.
    ``contact_release=False``, to show a mitigation's effect). ``without`` names default
    monitors (``monitor_id``) left out of the guard, to measure what each one contributes
    (``finite_values`` also switches the guard's own finite check off). ``channels=2`` runs
    the guard as the monitoring channel (:func:`sim.monitor_set.monitor_set` with the channel
    checks, ``GuardConfig.channels=2``). Never raises for what
    happens in the loop: an escaping exception is recorded in :attr:`Outcome.exception`.

    Raises:
        KeyError: ``without`` names a monitor that is not in the default set.
    """
    from controllers.schemes import make_scheme
    from monitors import guard
    from sim.loop import simulate
    from sim.monitor_set import monitor_set
    from sim.workspace import scheme_settings

    sc: ScenarioLike
    if isinstance(scenario, str):
        from sim.faults.scenarios import SCENARIOS

        sc = SCENARIOS[scenario]
    else:
        sc = scenario
    spec, t0 = sc.spec(seed)
    fault = parse_fault_spec(spec)
    demand = sc.demand_spec(t0)
    faults = [fault] if not demand else [fault, parse_fault_spec(demand)]
    arm, plant, task = _context(sc.scheme, robot)
    plant.reset(task.q0)
    controller: Any = make_scheme(sc.scheme, arm, **scheme_settings(task))
    g = None
    if guarded:
        mset = monitor_set(arm, hazards, channels=channels, inputs=plant.inputs)
        monitors = list(mset)
        unknown = set(without) - {m.monitor_id for m in monitors}
        if unknown:
            raise KeyError(f"no default monitor {', '.join(sorted(unknown))}")
        options = {**mset.guard_options, **(guard_options or {})}
        if "finite_values" in without:
            options["finite_check"] = False
        monitors = [m for m in monitors if m.monitor_id not in without]
        if without:  # a design without those functions: its integrity is not what is measured
            monitors = [m for m in monitors if m.monitor_id != "parameter_integrity"]
        g = guard(controller, monitors, kinematics=arm, control_period=plant.control_period,
                  actuators=plant, channels=channels, **options)  # fmt: skip
        controller = _Recorder(g)
    hooks = _DriveLog(FaultSet(faults, seed=seed))
    end = (t0 + sc.window if math.isfinite(sc.window) else t0) + post
    exception = ""
    try:
        trace = simulate(plant, controller, task, end, hooks=hooks, scheme=sc.scheme)
    except Exception as exc:  # recorded, never hidden: the campaign counts these
        exception = repr(exc)
        return Outcome(sc.kind, sc.scheme, seed, guarded, spec, t0, math.nan, math.nan,
                       math.nan, math.nan, math.nan, math.nan, math.nan, "", None, None, (),
                       exception, 0, 0, False)  # fmt: skip
    t = trace.t
    after = t >= t0
    before = (t >= 1.0) & ~after
    force = np.linalg.norm(trace.wrench_true[:, :3], axis=1)
    speed = np.zeros_like(t)
    speed[1:] = np.linalg.norm(np.diff(trace.tool_pos, axis=0), axis=1) / trace.control_period
    torque_on = np.ones_like(after)
    running = np.ones_like(after)
    if isinstance(controller, _Recorder):
        hist = {h[0]: h for h in controller.history}
        torque_on = np.array([hist[float(x)][2] if float(x) in hist else True for x in t])
        running = np.array(
            [hist[float(x)][1] in ("RUN", "LIMIT") if float(x) in hist else True for x in t]
        )
    torque_on = torque_on & np.array(hooks.powered[: len(t)], dtype=bool)
    active = after & (t < fault.t1)
    dev = np.linalg.norm(trace.tool_pos - trace.ref_pos, axis=1)
    dev_after = dev[after & torque_on]
    state, detected, safe = "", None, None
    events: tuple[tuple[float, str, str], ...] = ()
    # the drives' own: their watchdog's trips, and unpowered with every brake applied
    drive_t = np.array(hooks.t)
    powered = np.array(hooks.powered, dtype=bool)
    held = ~powered & np.array(hooks.braked, dtype=bool)
    plant_events = [
        (round(tt - t0, 6), what, "STOP0") for tt, what in plant.safety_events
        if what == "plant_watchdog" and tt >= t0
    ]  # fmt: skip
    if g is not None and isinstance(controller, _Recorder):
        state = g.safe_state.name
        evs = [e for e in g.events if e.t >= t0]
        events = tuple(
            sorted([(round(e.t - t0, 6), e.monitor_id, e.reaction.name) for e in evs]
                   + plant_events)
        )  # fmt: skip
        detected = events[0][0] if events else None
        for tt, st, _ in controller.history:
            if tt >= t0 and st in sc.safe_states:
                safe = tt - t0
                break
        at = np.flatnonzero((drive_t >= t0) & held)
        if at.size and (safe is None or drive_t[at[0]] - t0 < safe):
            safe = float(drive_t[at[0]] - t0)
            state = state if state in sc.safe_states else "STOP0"
    off = np.flatnonzero((drive_t >= t0) & ~powered)
    drift = 0.0
    if off.size:
        k0 = int(np.searchsorted(t, drive_t[off[0]]))
        if k0 < len(t):
            drift = float(np.linalg.norm(trace.tool_pos[k0:] - trace.tool_pos[k0], axis=1).max())
    return Outcome(
        kind=sc.kind, scheme=sc.scheme, seed=seed, guarded=guarded, spec=spec, t0=t0,
        peak_force=float(force[after].max(initial=0.0)),
        peak_force_before=float(force[before].max(initial=0.0)),
        peak_tcp_speed=float(speed[after].max(initial=0.0)),
        max_deviation=float(dev_after.max(initial=0.0)),
        peak_joint_speed=float(np.abs(trace.dq[after]).max(initial=0.0)),
        final_force=float(
            force[(t >= min(t[-1], fault.t1) - 0.2) & (t < fault.t1)].max(initial=0.0)
        ),
        blind_time=float(np.count_nonzero(active & running) * trace.control_period),
        safe_state=state, detected_after=detected, safe_after=safe, events=events,
        exception=exception, nonfinite_torques=int(trace.nonfinite_torques),
        controller_errors=int(trace.controller_errors),
        diverged=not math.isnan(trace.diverged_at),
        channels=channels if guarded else 1, demand=demand, drift_after_power_off=drift,
        drive_powered_at_end=bool(plant.drive_powered),
    )  # fmt: skip


__all__ = ["Outcome", "ScenarioLike", "run_scenario"]
