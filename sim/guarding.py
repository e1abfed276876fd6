"""The guard's monitor set for any arm: :func:`monitors.default_monitors` placed in its cell.

:func:`monitors.default_monitors` takes the joint, speed and torque limits and the singularity
geometry from the robot itself (:meth:`monitors.SingularityConfig.for_robot`). Two defaults are
cell geometry, the classic Puma 560's reach (from Corke's Robotics Toolbox model); for any
other arm (the paper's Table 1 Puma included) :func:`guard_monitors` takes them from its own
reach R from its shoulder point (:func:`sim.workspace.shoulder_and_reach`): the workspace
keep-in box (shoulder ± (R + :data:`BOX_MARGIN`) in x and y, from the floor
(:func:`sim.workspace.floor_height`) to R + :data:`BOX_MARGIN` above the shoulder) and the
sensor monitor's residual lever arm (``residual_reach`` = R).

``channels=2`` adds the monitoring channel's cross-monitoring checks
(:func:`monitors.two_channel.channel_monitors`) for a guard built with ``channels=2``.
"""

from __future__ import annotations

from controllers.robot.interface import Robot
from monitors import default_monitors
from monitors.base import Monitor
from monitors.inputs import CellInputs
from monitors.sensor import SensorSanityConfig, SensorSanityMonitor
from monitors.two_channel import channel_monitors
from monitors.workspace import WorkspaceConfig
from sim.workspace import DEFAULT_ROBOT, floor_height, shoulder_and_reach

#: The arm whose reach :func:`monitors.default_monitors`' cell geometry is.
PUMA = DEFAULT_ROBOT

#: Margin of the keep-in box beyond the arm's reach [m].
BOX_MARGIN = 0.1


def guard_monitors(
    robot: Robot, channels: int = 1, inputs: CellInputs | None = None
) -> list[Monitor]:
    """The default monitor set for ``robot`` in its cell (and the channel checks for 2).

    The classic Puma 560 (``puma560``): :func:`monitors.default_monitors` as it is. Any other
    arm: the same set with the workspace box and the sensor's residual lever arm from the
    arm's reach (see the module docstring). ``inputs`` is the cell's input register the
    stop-input and reduced-speed monitors read (the plant's :attr:`sim.plant.Plant.inputs` in
    simulation).
    """
    extra = channel_monitors(robot) if channels == 2 else []
    if robot.name == PUMA:
        return [*default_monitors(robot, inputs=inputs), *extra]
    (sx, sy, sz), reach = shoulder_and_reach(robot)
    r = reach + BOX_MARGIN
    box = WorkspaceConfig(
        lower=(sx - r, sy - r, floor_height(robot)), upper=(sx + r, sy + r, sz + r)
    )
    sensor = SensorSanityMonitor(SensorSanityConfig(residual_reach=reach))
    return [
        *(
            sensor if isinstance(m, SensorSanityMonitor) else m
            for m in default_monitors(robot, workspace=box, inputs=inputs)
        ),
        *extra,
    ]


__all__ = ["BOX_MARGIN", "PUMA", "guard_monitors"]
