"""Runtime safety monitors and the guard that wraps a controller (numpy only).

Each monitor implements one safety function (``SF-…`` uid) and turns an
:class:`~monitors.observation.Observation` into a :class:`~monitors.verdict.Verdict`;
:func:`guard` wraps a controller, runs every monitor each step and applies the most severe
reaction (IEC 60204-1 stop category 0/1/2, or a reduction), latched until ``reset()``.
"""

from monitors.base import Monitor, MonitorBase
from monitors.defaults import default_monitors
from monitors.error_bounds import (
    CartesianErrorConfig,
    CartesianErrorMonitor,
    JointErrorConfig,
    JointErrorMonitor,
)
from monitors.errors import (
    ContactNotPermitted,
    GuardInputError,
    InvalidDuration,
    InvalidLimit,
    InvalidReaction,
    InvalidScale,
    InvalidTolerance,
    MonitorConfigError,
    MonitorsError,
    MonitorTripped,
    UnknownPreset,
)
from monitors.finite import FiniteValuesMonitor
from monitors.force import (
    ContactForceConfig,
    ContactForceMonitor,
    ForceRateConfig,
    ForceRateMonitor,
)
from monitors.guard import GuardedController, events_to_json, guard
from monitors.inputs import CellInputs
from monitors.integrity import (
    ConfigurationAuditor,
    ParameterIntegrityError,
    ParameterIntegrityMonitor,
    limits_fingerprint,
)
from monitors.limits import (
    JointLimitsConfig,
    JointLimitsMonitor,
    TorqueLimitConfig,
    TorqueLimitMonitor,
)
from monitors.observation import Observation, ObservationBuilder
from monitors.presets import REDUCED_TCP_SPEED, body_region_force
from monitors.reactions import GuardConfig
from monitors.reduced_speed import ReducedSpeedMonitor
from monitors.sensor import SensorSanityConfig, SensorSanityMonitor
from monitors.singularity import (
    IkJumpConfig,
    IkJumpMonitor,
    SingularityConfig,
    SingularityMonitor,
)
from monitors.speed import (
    ElbowSpeedMonitor,
    JointSpeedConfig,
    JointSpeedMonitor,
    PointSpeedConfig,
    TcpSpeedMonitor,
)
from monitors.stop_input import StopInputConfig, StopInputMonitor
from monitors.verdict import Event, Reaction, SafeState, Verdict
from monitors.watchdog import WatchdogConfig, WatchdogMonitor
from monitors.workspace import WorkspaceConfig, WorkspaceMonitor

#: The monitor id → safety-function uid table: every monitor type of this package.
SAFETY_FUNCTIONS: dict[str, str] = {
    m.monitor_id: m.safety_function_id
    for m in (
        FiniteValuesMonitor, ContactForceMonitor, ForceRateMonitor, CartesianErrorMonitor,
        JointErrorMonitor, JointSpeedMonitor, TcpSpeedMonitor, ElbowSpeedMonitor,
        JointLimitsMonitor, TorqueLimitMonitor, SensorSanityMonitor, SingularityMonitor,
        IkJumpMonitor, WatchdogMonitor, WorkspaceMonitor, StopInputMonitor,
        ReducedSpeedMonitor, ParameterIntegrityMonitor,
    )
}  # fmt: skip

__all__ = [
    "REDUCED_TCP_SPEED",
    "SAFETY_FUNCTIONS",
    "CartesianErrorConfig",
    "CartesianErrorMonitor",
    "CellInputs",
    "ConfigurationAuditor",
    "ContactForceConfig",
    "ContactForceMonitor",
    "ContactNotPermitted",
    "ElbowSpeedMonitor",
    "Event",
    "FiniteValuesMonitor",
    "ForceRateConfig",
    "ForceRateMonitor",
    "GuardConfig",
    "GuardInputError",
    "GuardedController",
    "IkJumpConfig",
    "IkJumpMonitor",
    "InvalidDuration",
    "InvalidLimit",
    "InvalidReaction",
    "InvalidScale",
    "InvalidTolerance",
    "JointErrorConfig",
    "JointErrorMonitor",
    "JointLimitsConfig",
    "JointLimitsMonitor",
    "JointSpeedConfig",
    "JointSpeedMonitor",
    "Monitor",
    "MonitorBase",
    "MonitorConfigError",
    "MonitorTripped",
    "MonitorsError",
    "Observation",
    "ObservationBuilder",
    "ParameterIntegrityError",
    "ParameterIntegrityMonitor",
    "PointSpeedConfig",
    "Reaction",
    "ReducedSpeedMonitor",
    "SafeState",
    "SensorSanityConfig",
    "SensorSanityMonitor",
    "SingularityConfig",
    "SingularityMonitor",
    "StopInputConfig",
    "StopInputMonitor",
    "TcpSpeedMonitor",
    "TorqueLimitConfig",
    "TorqueLimitMonitor",
    "UnknownPreset",
    "Verdict",
    "WatchdogConfig",
    "WatchdogMonitor",
    "WorkspaceConfig",
    "WorkspaceMonitor",
    "body_region_force",
    "default_monitors",
    "events_to_json",
    "guard",
    "limits_fingerprint",
]
