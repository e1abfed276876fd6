"""The guard's monitor set, built from the safety-function records of a records folder.

The records are the one source of the monitors' limits. Each active safety function names
its monitor (``monitor_id``); each of its parameters is named as the config field it sets
(``ContactForceConfig.max_force`` ← ``max_force``), its ``reaction`` sets the config's
``stop``. A few parameters are not config fields and have one documented meaning here:

=======================  ==================================================================
``fraction_of_rated``    joint speed / torque limit = fraction × the robot's rated limits
``reduced_max_speed``    tcp_speed: the limit used when ``reduced_speed=True`` (ISO 10218-1)
``release_speed``,       contact_force: the guard's release motion after a stop in contact
``max_release``          (:class:`monitors.GuardConfig` fields, in :attr:`MonitorSet.guard_options`)
=======================  ==================================================================

Robot-dependent limits come from the robot unless a record states them: the joint limits
(``lower``/``upper``), the joint speeds and torques, the singularity geometry
(:meth:`monitors.SingularityConfig.for_robot`). Two are cell geometry: the workspace keep-in
box and the sensor monitor's residual lever arm (``residual_reach``). A record may state them
(``lower``/``upper``, ``residual_reach``); otherwise a Puma-type arm keeps the monitors'
built-in values (the classic Puma 560's reach, from Corke's Robotics Toolbox model) and any
other arm gets them from its reach R from its shoulder
(:func:`sim.workspace.shoulder_and_reach`): shoulder ± (R + :data:`BOX_MARGIN`) in x and y,
from the base plane to R + :data:`BOX_MARGIN` above the shoulder, and lever arm R.

The set ends with a :class:`monitors.ParameterIntegrityMonitor` carrying every limit set here
and its fingerprint (the active SF-PARAM-INTEGRITY record asks for it): the guard then refuses
the set if a monitor was removed or a limit changed after it was built.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from controllers.robot.interface import Robot
from monitors import (
    SAFETY_FUNCTIONS,
    CartesianErrorConfig,
    CartesianErrorMonitor,
    ContactForceConfig,
    ContactForceMonitor,
    ElbowSpeedMonitor,
    FiniteValuesMonitor,
    ForceRateConfig,
    ForceRateMonitor,
    IkJumpConfig,
    IkJumpMonitor,
    JointErrorConfig,
    JointErrorMonitor,
    JointLimitsConfig,
    JointLimitsMonitor,
    JointSpeedConfig,
    JointSpeedMonitor,
    Monitor,
    MonitorsError,
    ParameterIntegrityMonitor,
    PointSpeedConfig,
    Reaction,
    SensorSanityConfig,
    SensorSanityMonitor,
    SingularityConfig,
    SingularityMonitor,
    TcpSpeedMonitor,
    TorqueLimitConfig,
    TorqueLimitMonitor,
    WatchdogConfig,
    WatchdogMonitor,
    WorkspaceConfig,
    WorkspaceMonitor,
    limits_fingerprint,
)
from monitors.cross_encoder import EncoderCrossConfig, EncoderCrossMonitor
from monitors.cross_force import ForceCrossConfig, ForceCrossMonitor
from monitors.drive_feedback import DriveFeedbackConfig, DriveFeedbackMonitor
from monitors.inputs import CellInputs
from monitors.reduced_speed import ReducedSpeedMonitor
from monitors.stop_input import StopInputConfig, StopInputMonitor
from safety import store
from safety.cli import UsageError
from safety.errors import SafetyError
from safety.folder import FolderError, resolve_hazards
from safety.records.function import SafetyFunction
from sim.errors import SimError
from sim.workspace import DEFAULT_ROBOT, floor_height, shoulder_and_reach

#: The arm whose reach the monitors' built-in cell geometry is.
PUMA = DEFAULT_ROBOT
#: Margin of the keep-in box beyond the arm's reach [m].
BOX_MARGIN = 0.1
#: The monitor id of the parameter-integrity function (no config of its own).
INTEGRITY = ParameterIntegrityMonitor.monitor_id

#: Monitor id → (monitor class, config class or None for a monitor without limits).
_KINDS: dict[str, tuple[Any, Any]] = {
    "finite_values": (FiniteValuesMonitor, None),
    "contact_force": (ContactForceMonitor, ContactForceConfig),
    "force_rate": (ForceRateMonitor, ForceRateConfig),
    "cartesian_error": (CartesianErrorMonitor, CartesianErrorConfig),
    "joint_error": (JointErrorMonitor, JointErrorConfig),
    "joint_speed": (JointSpeedMonitor, JointSpeedConfig),
    "tcp_speed": (TcpSpeedMonitor, PointSpeedConfig),
    "elbow_speed": (ElbowSpeedMonitor, PointSpeedConfig),
    "joint_limits": (JointLimitsMonitor, JointLimitsConfig),
    "torque_limit": (TorqueLimitMonitor, TorqueLimitConfig),
    "sensor_sanity": (SensorSanityMonitor, SensorSanityConfig),
    "singularity": (SingularityMonitor, SingularityConfig),
    "ik_jump": (IkJumpMonitor, IkJumpConfig),
    "watchdog": (WatchdogMonitor, WatchdogConfig),
    "workspace": (WorkspaceMonitor, WorkspaceConfig),
    "stop_input": (StopInputMonitor, StopInputConfig),
    "reduced_speed": (ReducedSpeedMonitor, PointSpeedConfig),
    "encoder_cross": (EncoderCrossMonitor, EncoderCrossConfig),
    "force_cross": (ForceCrossMonitor, ForceCrossConfig),
    "drive_feedback": (DriveFeedbackMonitor, DriveFeedbackConfig),
}
#: Monitors that read the cell's input register (:class:`monitors.CellInputs`).
_CELL_INPUTS = frozenset({"stop_input", "reduced_speed"})
#: The monitoring channel's cross-checks: in the set of a two-channel guard only.
_CHANNEL_CHECKS = frozenset({"encoder_cross", "force_cross", "drive_feedback"})
#: Parameters that are not config fields, per monitor id (see the module docstring).
_DERIVED: dict[str, frozenset[str]] = {
    "joint_speed": frozenset({"fraction_of_rated"}),
    "torque_limit": frozenset({"fraction_of_rated"}),
    "tcp_speed": frozenset({"reduced_max_speed"}),
    "contact_force": frozenset({"release_speed", "max_release"}),
}
#: Parameters of a safety function that are options of the guard itself.
_GUARD_OPTIONS = frozenset({"release_speed", "max_release"})


class MonitorSetError(SimError, ValueError):
    """A safety-function record cannot configure its monitor.

    Attributes:
        file: The record's file (relative to its folder), or the folder.
        uid: The record.
        field: The parameter (or field) at fault.
    """

    def __init__(self, file: str, uid: str, field: str, message: str) -> None:
        self.file = file
        self.uid = uid
        self.field = field
        super().__init__(f"{file} [{uid}] {field}: {message}")


@dataclass(frozen=True)
class MonitorSet:
    """The monitors a records folder defines for one robot, and what they were built from.

    Iterating yields the monitors (finite-value check first, parameter integrity last), so a
    set is passed to :func:`monitors.guard` as it is.

    Attributes:
        monitors: The monitors.
        limits: Monitor id → config field → value, every limit the records set.
        fingerprint: :func:`monitors.limits_fingerprint` of ``limits``.
        source: The records folder.
        guard_options: :class:`monitors.GuardConfig` fields the records set.
    """

    monitors: tuple[Monitor, ...]
    limits: Mapping[str, Mapping[str, Any]]
    fingerprint: str
    source: str
    guard_options: Mapping[str, Any]

    def __iter__(self) -> Iterator[Monitor]:
        return iter(self.monitors)

    def __len__(self) -> int:
        return len(self.monitors)


def _value(sf: SafetyFunction, file: str, name: str, value: Any, kind: Any) -> Any:
    """A record's parameter value as the config field ``kind`` wants it."""
    if kind is Reaction or (isinstance(value, str) and name in ("stop", "unreachable")):
        try:
            return Reaction[str(value).upper()]
        except KeyError:
            raise MonitorSetError(
                file, sf.uid, f"parameters.{name}", f"{value!r} is not a reaction "
                f"(one of {', '.join(r.name.lower() for r in Reaction)})"
            ) from None  # fmt: skip
    if isinstance(value, tuple):
        return tuple(float(v) for v in value)
    if isinstance(value, str):
        raise MonitorSetError(file, sf.uid, f"parameters.{name}", f"{value!r} is not a number")
    return value


def _fields(config: Any) -> dict[str, Any]:
    return {f.name: f.type for f in dataclasses.fields(config)}


def _robot_fields(monitor_id: str, robot: Robot, stated: dict[str, Any]) -> dict[str, Any]:
    """Robot-dependent and cell-geometry fields the record does not state."""
    lim = robot.limits
    fraction = float(stated.pop("fraction_of_rated", 1.0))
    out: dict[str, Any] = {}
    if monitor_id == "joint_speed":
        out["max_speed"] = tuple(fraction * float(v) for v in lim.velocity)
    elif monitor_id == "torque_limit":
        out["max_torque"] = tuple(fraction * float(v) for v in lim.torque)
    elif monitor_id == "joint_limits":
        out["lower"] = tuple(float(v) for v in lim.lower)
        out["upper"] = tuple(float(v) for v in lim.upper)
    elif robot.name != PUMA and monitor_id in ("workspace", "sensor_sanity"):
        (sx, sy, sz), reach = shoulder_and_reach(robot)
        r = reach + BOX_MARGIN
        if monitor_id == "workspace":
            out["lower"] = (sx - r, sy - r, floor_height(robot))
            out["upper"] = (sx + r, sy + r, sz + r)
        else:
            out["residual_reach"] = reach
    return {k: v for k, v in out.items() if k not in stated}


def _make(mid: str, config: Any, robot: Robot, inputs: CellInputs) -> Monitor:
    """The monitor of id ``mid`` with ``config`` (and what else its constructor takes)."""
    monitor_cls = _KINDS[mid][0]
    if mid in _CELL_INPUTS:
        return monitor_cls(inputs, config)  # type: ignore[no-any-return]
    if mid == "force_cross":
        return ForceCrossMonitor(robot, config)
    return monitor_cls(config)  # type: ignore[no-any-return]


def _build(
    sf: SafetyFunction, file: str, robot: Robot, reduced_speed: bool, inputs: CellInputs
) -> tuple[Monitor, dict[str, Any], dict[str, float]]:
    mid = str(sf.monitor_id)
    monitor_cls, config_cls = _KINDS[mid]
    if config_cls is None:
        if sf.parameters:
            raise MonitorSetError(
                file, sf.uid, f"parameters.{sf.parameters[0].name}",
                f"monitor {mid!r} has no limits to set",
            )  # fmt: skip
        return monitor_cls(), {}, {}
    fields = _fields(config_cls)
    derived = _DERIVED.get(mid, frozenset())
    stated: dict[str, Any] = {}
    for p in sf.parameters:
        if p.name not in fields and p.name not in derived:
            valid = sorted((set(fields) - {"stop"}) | derived)
            raise MonitorSetError(
                file, sf.uid, f"parameters.{p.name}",
                f"not a limit of monitor {mid!r} (one of {', '.join(valid)})",
            )  # fmt: skip
        if p.name == "stop":
            raise MonitorSetError(file, sf.uid, "parameters.stop", "set it with `reaction`")
        stated[p.name] = _value(sf, file, p.name, p.value, None)
    reduced = stated.pop("reduced_max_speed", None)
    if reduced_speed and reduced is not None:
        stated["max_speed"] = reduced
    guard_options = {k: float(stated.pop(k)) for k in _GUARD_OPTIONS & set(stated)}
    stated.update(_robot_fields(mid, robot, stated))
    stated["stop"] = _value(sf, file, "stop", str(sf.reaction), Reaction)
    try:
        if config_cls is SingularityConfig:
            config = SingularityConfig.for_robot(robot, **stated)
        else:
            config = config_cls(**stated)
    except MonitorsError as exc:
        raise MonitorSetError(file, sf.uid, "parameters", str(exc)) from None
    except TypeError as exc:  # a required robot field the record left out
        raise MonitorSetError(file, sf.uid, "parameters", str(exc)) from None
    return _make(mid, config, robot, inputs), stated, guard_options


def _signature(folder: Path) -> tuple[tuple[str, int, int], ...]:
    """Name, size and modification time of every record file (a changed file reloads)."""
    files = sorted(folder.rglob("*.yaml"))
    return tuple((str(f), f.stat().st_size, f.stat().st_mtime_ns) for f in files)


@functools.lru_cache(maxsize=8)
def _load(folder: Path, signature: tuple[tuple[str, int, int], ...]) -> store.RecordSet:
    return store.load(folder)


def monitor_set(
    robot: Robot,
    hazards: str | Path | None = None,
    *,
    reduced_speed: bool = False,
    channels: int = 1,
    inputs: CellInputs | None = None,
) -> MonitorSet:
    """The monitors the safety functions of a records folder define, for ``robot``.

    Args:
        robot: The arm (its limits and geometry; see the module docstring).
        hazards: The records folder (default: forceguard's own, :func:`safety.store.load`'s).
        reduced_speed: Use each function's ``reduced_max_speed`` (the ISO 10218-1 reduced
            speed) instead of its ``max_speed``.
        channels: The guard's architecture: 2 adds the monitoring channel's cross-checks
            (``encoder_cross``, ``force_cross``, ``drive_feedback``) for a guard built with
            ``channels=2``; 1 leaves them out.
        inputs: The cell's input register the stop-input and reduced-speed monitors read (the
            plant's :attr:`sim.plant.Plant.inputs` in simulation; default: a register of their
            own with both inputs off).

    Returns:
        The set: finite-value check first, the parameter-integrity monitor last when its
        safety function is active.

    Raises:
        MonitorSetError: A record names an unknown monitor, a parameter that is not one of
            its monitor's limits, or a value the monitor refuses (naming file, uid, field).
        safety.errors.SafetyError: The folder's records do not load.
    """
    folder = Path(hazards) if hazards is not None else Path(store.default_hazards_dir())
    records = _load(folder.resolve(), _signature(folder))
    built: list[tuple[str, Monitor]] = []
    limits: dict[str, dict[str, Any]] = {}
    options: dict[str, float] = {}
    integrity = False
    cell = inputs if inputs is not None else CellInputs()
    for sf in sorted(records.safety_functions, key=lambda f: f.uid):
        if not sf.active or sf.monitor_id is None:
            continue
        file = str(folder / records.files.get(sf.uid, sf.uid))
        if sf.monitor_id == INTEGRITY:
            integrity = True
            continue
        if sf.monitor_id not in _KINDS:
            raise MonitorSetError(
                file, sf.uid, "monitor_id",
                f"{sf.monitor_id!r} is not a monitor "
                f"(one of {', '.join(sorted(SAFETY_FUNCTIONS))})",
            )  # fmt: skip
        if sf.monitor_id in _CHANNEL_CHECKS and channels != 2:
            continue
        monitor, stated, guard_options = _build(sf, file, robot, reduced_speed, cell)
        built.append((sf.monitor_id, monitor))
        limits[sf.monitor_id] = stated
        options.update(guard_options)
    order = list(_KINDS)
    built.sort(key=lambda item: order.index(item[0]))
    fingerprint = limits_fingerprint(limits)
    monitors: list[Monitor] = [m for _, m in built]
    if integrity:
        monitors.append(ParameterIntegrityMonitor(limits, fingerprint, str(folder)))
    return MonitorSet(tuple(monitors), limits, fingerprint, str(folder), options)


def cli_monitor_set(robot: Robot, flag: str | None) -> MonitorSet:
    """:func:`monitor_set` for a command's ``--hazards`` flag, by the records-folder rule.

    Raises:
        safety.cli.UsageError: The folder is missing, its records do not load, or a record
            cannot configure its monitor (the message names the folder and the rule's step).
    """
    folder = resolve_hazards(flag)
    try:
        return monitor_set(robot, folder.require())
    except FolderError as exc:
        raise UsageError(str(exc)) from None
    except (MonitorSetError, SafetyError) as exc:
        raise UsageError(f"records folder {folder.describe()}: {exc}") from None


__all__ = [
    "BOX_MARGIN",
    "INTEGRITY",
    "PUMA",
    "MonitorSet",
    "MonitorSetError",
    "cli_monitor_set",
    "monitor_set",
]
