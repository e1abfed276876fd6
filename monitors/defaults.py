"""The monitors' built-in set: one monitor per safety function, each with its config's defaults.

The limits of a guarded run come from the safety-function records, not from here:
``sim.monitor_set.monitor_set(robot, hazards)`` reads a records folder's functions and makes
each monitor's config from them (``forceguard simulate --guard``, the fault campaign and the
hazard-trace checks use forceguard's own records that way), and adds the parameter-integrity
monitor that makes the guard refuse a set differing from them.

contact_force      ‖F‖ ≤ 110 N (ISO/TS 15066 Table A.2 quasi-static, abdomen: the lowest
                   permissible region), tolerance 25 N (UR e-Series tool force); stop 1 with
                   a release motion (nominal max 47 N at a contact onset)
force_rate         20 kN/s over a 10 ms window, tolerance 5 kN/s; stop 1 (Franka-style
                   collision reflex; nominal max 4.7 kN/s)
cartesian_error    0.06 m / 25°, tolerances 20 mm / 3° (UR tool orientation); stop 0
                   (nominal max 0.02 m / 10°: the task's start standoff and tilt)
joint_error        0.35 rad vs IK(reference), tolerance 5° (UR joint position); stop 0;
                   unreachable reference: stop 2 (nominal max 0.16 rad)
joint_speed        the robot's limits (2.5/2.5/2.5/5/5/5 rad/s), tolerance 1.15°/s (UR);
                   stop 0 (nominal max 0.47 rad/s)
tcp_speed          1.0 m/s, tolerance 50 mm/s (UR tool speed); stop 0; the ISO 10218-1
                   250 mm/s preset is ``PointSpeedConfig.reduced()`` (nominal max 0.51 m/s,
                   the start transient; 0.24 m/s while circling)
elbow_speed        1.0 m/s, tolerance 50 mm/s (UR elbow speed); stop 0 (nominal max 0.46)
joint_limits       the robot's limits with a 5° margin, tolerance 5° (UR); stop 0
torque_limit       the robot's torque limits; saturated > 200 cycles: stop 1 (the start
                   transient saturates for fewer)
sensor_sanity      range 500 N / 50 N·m; stale after 5 ms; frozen after 10 identical samples;
                   spike 60 N that comes back; noise σ 4 N; model residual 5 N·m + 5 % of
                   ‖JᵀF‖ (nominal max 1.6 N·m): stop 1, residual stop 0 (stop 1 when
                   it trips in contact above 25 N, so that the stop can release a clamp)
singularity        |sin q5| ≥ sin 5° and |det J| ≥ 1e-4 m³ for every arm; for a Puma-type arm
                   (its DH geometry, checked against its Jacobian) also elbow 5° and shoulder
                   0.05 m; stop 2
ik_jump            0.05 rad per cycle (a branch flip jumps ≈ π); stop 2
watchdog           20 consecutive missed cycles (Franka FCI); stop 0
workspace          box x, y ∈ [−1, 1] m, z ∈ [0, 1.6] m, tolerance 40 mm (UR planes); stop 1
stop_input         the cell's protective-stop input (``CellInputs.stop_demand``); stop 1,
                   latched by the guard until an explicit reset
reduced_speed      while the cell's presence input is on (``CellInputs.presence``): TCP speed
                   250 mm/s (ISO 10218-1 reduced speed), no tolerance band; stop 0
=================  ==========================================================================
=======
:func:`default_monitors` is what this package offers without any records (``monitors``
imports no records): the config classes' own defaults, with the robot's joint, speed and
torque limits and singularity geometry. It suits unit tests and a set built by hand; it
carries no parameter-integrity monitor (there is nothing to audit against), and nothing keeps
its values equal to any record.
"""

from __future__ import annotations

from controllers.robot.interface import Robot
from monitors.base import Monitor
from monitors.error_bounds import CartesianErrorMonitor, JointErrorMonitor
from monitors.finite import FiniteValuesMonitor
from monitors.force import ContactForceConfig, ContactForceMonitor, ForceRateMonitor
from monitors.inputs import CellInputs
from monitors.limits import (
    JointLimitsConfig,
    JointLimitsMonitor,
    TorqueLimitConfig,
    TorqueLimitMonitor,
)
from monitors.reduced_speed import ReducedSpeedMonitor
from monitors.sensor import SensorSanityMonitor
from monitors.singularity import IkJumpMonitor, SingularityConfig, SingularityMonitor
from monitors.speed import (
    ElbowSpeedMonitor,
    JointSpeedConfig,
    JointSpeedMonitor,
    PointSpeedConfig,
    TcpSpeedMonitor,
)
from monitors.stop_input import StopInputMonitor
from monitors.watchdog import WatchdogMonitor
from monitors.workspace import WorkspaceConfig, WorkspaceMonitor


def default_monitors(
    robot: Robot,
    *,
    contact_force: ContactForceConfig | None = None,
    tcp_speed: PointSpeedConfig | None = None,
    workspace: WorkspaceConfig | None = None,
    inputs: CellInputs | None = None,
) -> list[Monitor]:
    """The built-in set, one monitor per runtime safety function, configs at their defaults.

    Args:
        robot: The robot model; its joint position, speed and torque limits and its geometry
            (the singularity factors) are used; nothing of another arm is assumed.
        contact_force: Override the contact-force limits (e.g.
            ``ContactForceConfig.for_body_region("hand_fingers")``).
        tcp_speed: Override the TCP speed limit (e.g. ``PointSpeedConfig.reduced()``).
        workspace: Override the keep-in region.
        inputs: The cell's input register the stop-input and reduced-speed monitors read
            (default: a register of their own with both inputs off, so they pass).

    Returns:
        The monitors, finite-value check first.
    """
    lim = robot.limits
    lower = tuple(float(v) for v in lim.lower)
    upper = tuple(float(v) for v in lim.upper)
    cell = inputs if inputs is not None else CellInputs()
    return [
        FiniteValuesMonitor(),
        ContactForceMonitor(contact_force),
        ForceRateMonitor(),
        CartesianErrorMonitor(),
        JointErrorMonitor(),
        JointSpeedMonitor(JointSpeedConfig(max_speed=tuple(float(v) for v in lim.velocity))),
        TcpSpeedMonitor(tcp_speed),
        ElbowSpeedMonitor(),
        JointLimitsMonitor(JointLimitsConfig(lower=lower, upper=upper)),
        TorqueLimitMonitor(TorqueLimitConfig(max_torque=tuple(float(v) for v in lim.torque))),
        SensorSanityMonitor(),
        SingularityMonitor(SingularityConfig.for_robot(robot)),
        IkJumpMonitor(),
        WatchdogMonitor(),
        WorkspaceMonitor(workspace),
        StopInputMonitor(cell),
        ReducedSpeedMonitor(cell),
    ]


__all__ = ["default_monitors"]
