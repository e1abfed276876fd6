"""Reduced speed while a person may be present: the ISO 10218-1 250 mm/s TCP limit."""

from __future__ import annotations

from monitors.base import PASS, MonitorBase, new_verdict
from monitors.inputs import CellInputs
from monitors.observation import Observation
from monitors.speed import PointSpeedConfig
from monitors.verdict import Verdict

#: The default reduced limit: 250 mm/s at the TCP, no tolerance band, stop 0.
REDUCED_SPEED = PointSpeedConfig.reduced(tolerance=0.0)


class ReducedSpeedMonitor(MonitorBase):
    """SF-REDUCED-SPEED: while the presence input is on, ‖v_tool‖ against 250 mm/s. 1 cycle.

    The presence input of the cell (:attr:`CellInputs.presence`) selects the ISO 10218-1
    reduced-speed preset (:meth:`PointSpeedConfig.reduced`) with no tolerance band: above
    250 mm/s it stops (category 0, as the TCP speed limit does). No band, because a reduction
    (LIMIT) held while the person stays would slow the guard's reference below the task's
    until the Cartesian error bound stops the arm anyway (measured: presence from 1.5 s of the
    modified hybrid's circle, a 50 mm/s band: category-0 stop by ``cartesian_error`` at
    2.06 s); a task run with a person present must itself move at ≤ 250 mm/s. With the input
    off the monitor passes; the full-speed limit stays with
    :class:`~monitors.speed.TcpSpeedMonitor`.

    Args:
        inputs: The cell's input register (read every step).
        config: The reduced limit (default :data:`REDUCED_SPEED`).
    """

    monitor_id = "reduced_speed"
    safety_function_id = "SF-REDUCED-SPEED"

    def __init__(self, inputs: CellInputs, config: PointSpeedConfig | None = None) -> None:
        self.inputs = inputs
        self.config = config or REDUCED_SPEED
        self._quick_pass = self.config.max_speed - self.config.tolerance

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` for the guard's fast path (``None``: a pass)."""
        if not self.inputs.presence or obs.tcp_speed <= self._quick_pass:
            return None
        return self.check(obs)

    def check(self, obs: Observation) -> Verdict:
        """Grade the TCP speed against the reduced limit while a person may be present."""
        c = self.config
        v = obs.tcp_speed
        if not self.inputs.presence or v <= c.max_speed - c.tolerance:
            return new_verdict(
                Verdict, (self.monitor_id, self.safety_function_id, PASS, v, c.max_speed, "", 1.0)
            )
        return self._grade(
            v, c.max_speed, c.tolerance, c.stop, "TCP speed (person present) [m/s]", c.limit_scale
        )


__all__ = ["REDUCED_SPEED", "ReducedSpeedMonitor"]
