"""The guard's own channel: its own copy of the robot model, and what sharing needs.

By default the guard evaluates its own model instance (:func:`own_model`), so that nothing —
no cache, no Pinocchio data, no working buffer — is shared with the controller's model: the
monitoring channel is independent of the channel it monitors. Sharing the controller's model
terms (``guard(..., share_model=True)``) needs a controller that publishes them
(:class:`SharesTerms`) and is the common-cause path FMEA-028 names.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable
from typing import Any, Protocol, runtime_checkable

from controllers.robot.interface import Robot
from controllers.types import Controller, StepTerms
from monitors.base import Monitor
from monitors.errors import GuardInputError
from monitors.integrity import ConfigurationAuditor
from monitors.reactions import GuardConfig

#: The members of :class:`~controllers.robot.interface.Robot`, for the message naming those
#: a model lacks.
_ROBOT_MEMBERS = tuple(sorted(m for m in vars(Robot) if not m.startswith("_")))


def own_model(robot: Robot) -> Robot:
    """The guard's own instance of ``robot``: a deep copy.

    No cache, Pinocchio data or buffer is then shared with the controller's model (the
    independent channel).

    Raises:
        GuardInputError: If the model cannot be copied.
    """
    try:
        return copy.deepcopy(robot)
    except Exception as exc:  # any failure to copy is the caller's model's: say which
        raise GuardInputError(
            "kinematics", f"cannot be copied for the guard's own model ({exc!r})"
        ) from exc


@runtime_checkable
class Configured(Protocol):
    """A controller with a configuration (every scheme: its frozen config)."""

    @property
    def config(self) -> Any:
        """The controller's configuration."""
        ...


@runtime_checkable
class SharesTerms(Controller, Protocol):
    """A controller that publishes its model terms of the step (every scheme does)."""

    @property
    def step_terms(self) -> StepTerms | None:
        """The model terms of the last ``compute``, or None."""
        ...


def checked_arguments(
    controller: Controller, monitors: Iterable[Monitor], robot: Robot, config: GuardConfig
) -> list[Monitor]:
    """The guard's arguments checked: the monitors as a list.

    Raises:
        GuardInputError: Naming the argument that is not what the guard needs.
        ParameterIntegrityError: A monitor of the set audits it
            (:class:`monitors.integrity.ConfigurationAuditor`) and finds it differs from its
            records.
    """
    model: object = robot  # (typed Robot; what the caller passed may be anything)
    if not isinstance(model, Robot):  # every member of the one robot interface
        missing = [m for m in _ROBOT_MEMBERS if not hasattr(robot, m)]
        raise GuardInputError("kinematics", f"is not a Robot (has no {', '.join(missing)})")
    if not isinstance(controller, Controller):
        raise GuardInputError("controller", "has no compute(state, reference, wrench)")
    if config.share_model and not isinstance(controller, SharesTerms):
        raise GuardInputError("controller", "publishes no step_terms (needed by share_model=True)")
    mons = list(monitors)
    for m in mons:
        if not isinstance(m, Monitor):
            raise GuardInputError("monitors", f"item {m!r} is not a Monitor")
    ids = [m.monitor_id for m in mons]
    if len(set(ids)) != len(ids):
        raise GuardInputError("monitors", f"has duplicate monitor ids: {sorted(ids)}")
    for m in mons:  # parameter integrity: a set built from records is audited against them
        if isinstance(m, ConfigurationAuditor):
            m.audit(mons)
    return mons


__all__ = ["Configured", "SharesTerms", "checked_arguments", "own_model"]
