"""Protective-stop input: the cell's stop demand, latched by the guard until an explicit reset."""

from __future__ import annotations

from dataclasses import dataclass

from monitors.base import PASS, MonitorBase, new_verdict, stop_reaction
from monitors.inputs import CellInputs
from monitors.observation import Observation
from monitors.verdict import Reaction, Verdict


@dataclass(frozen=True)
class StopInputConfig:
    """How the guard answers the cell's protective-stop input.

    Attributes:
        stop: Reaction while the demand is on (default STOP1: a controlled stop, then torque
            off; IEC 60204-1 §9.2.2, the protective stop of ISO 10218-1).
    """

    stop: Reaction = Reaction.STOP1

    def __post_init__(self) -> None:
        stop_reaction("StopInputConfig.stop", self.stop)


class StopInputMonitor(MonitorBase):
    """SF-STOP-INPUT: asks for a stop while the cell's stop demand is on. Latency 1 cycle.

    The monitor only reports the input; the guard latches the stop (its state never falls back
    to RUN on its own) and :meth:`~monitors.GuardedController.reset` is refused while the
    demand is still on, so the arm restarts only after the demand is gone *and* an explicit
    reset (ISO 13849-1:2023 §5.2.2 and §5.2.3).

    Args:
        inputs: The cell's input register (read every step).
        config: The stop category.
    """

    monitor_id = "stop_input"
    safety_function_id = "SF-STOP-INPUT"

    def __init__(self, inputs: CellInputs, config: StopInputConfig | None = None) -> None:
        self.inputs = inputs
        self.config = config or StopInputConfig()

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` for the guard's fast path (``None``: a pass)."""
        return self.check(obs) if self.inputs.stop_demand else None

    def check(self, obs: Observation) -> Verdict:
        """Stop while the demand is on."""
        if not self.inputs.stop_demand:
            return new_verdict(
                Verdict, (self.monitor_id, self.safety_function_id, PASS, 0.0, 0.0, "", 1.0)
            )
        return self._stop(self.config.stop, 1.0, 0.0, "protective-stop input demands a stop")


__all__ = ["StopInputConfig", "StopInputMonitor"]
