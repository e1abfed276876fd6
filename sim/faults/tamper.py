"""The configuration-tampering fault: a monitor set changed after it was built from its records.

Unlike the loop's faults (:mod:`sim.faults.registry`), it acts before the first control cycle,
on the monitor set handed to the guard. A spec is written ``config_tamper:ACTION``:

* ``config_tamper:remove=MONITOR`` leaves the monitor out of the set;
* ``config_tamper:raise=MONITOR.FIELD,factor=F`` multiplies one numeric limit of the
  monitor's config by ``F`` (> 0; every element of a vector limit).

The parameter-integrity function (``SF-PARAM-INTEGRITY``, :mod:`monitors.integrity`) must
make the guard refuse either set.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from monitors import Monitor
from sim.faults.spec import FaultSpecError

#: The fault kind's name (as the hazard records list it).
KIND = "config_tamper"


@dataclass(frozen=True)
class Tamper:
    """One configuration tampering.

    Attributes:
        monitor: The monitor id it acts on.
        field: The config field raised ("" for a removal).
        factor: The factor the field is multiplied by (1 for a removal).
    """

    monitor: str
    field: str = ""
    factor: float = 1.0

    def spec(self) -> str:
        """The spec text of this tampering."""
        if not self.field:
            return f"{KIND}:remove={self.monitor}"
        return f"{KIND}:raise={self.monitor}.{self.field},factor={self.factor:g}"


def parse_tamper(spec: str) -> Tamper:
    """Parse ``config_tamper:remove=M`` or ``config_tamper:raise=M.FIELD,factor=F``.

    Raises:
        FaultSpecError: Naming the spec and what is wrong with it.
    """
    kind, _, rest = spec.partition(":")
    if kind.strip() != KIND:
        raise FaultSpecError(spec, "kind", f"not {KIND!r}")
    params: dict[str, str] = {}
    for item in filter(None, (p.strip() for p in rest.split(","))):
        name, eq, value = item.partition("=")
        if not eq or not value.strip():
            raise FaultSpecError(spec, item, "not NAME=VALUE")
        params[name.strip()] = value.strip()
    if set(params) == {"remove"}:
        return Tamper(params["remove"])
    if set(params) <= {"raise", "factor"} and "raise" in params:
        monitor, dot, field = params["raise"].partition(".")
        if not dot or not monitor or not field:
            raise FaultSpecError(spec, "raise", "must be MONITOR.FIELD")
        try:
            factor = float(params.get("factor", "2"))
        except ValueError:
            raise FaultSpecError(spec, "factor", f"{params['factor']!r} is not a number") from None
        if not (math.isfinite(factor) and factor > 0.0):
            raise FaultSpecError(spec, "factor", f"{factor!r} must be a finite number > 0")
        return Tamper(monitor, field, factor)
    raise FaultSpecError(spec, "action", "valid: remove=MONITOR, or raise=MONITOR.FIELD[,factor=F]")


def tamper(monitors: Iterable[Monitor], change: Tamper) -> list[Monitor]:
    """The set with ``change`` applied: the same monitors, one left out or reconfigured.

    Raises:
        FaultSpecError: The monitor is not in the set, or the field is not a numeric limit of
            its config.
    """
    out = list(monitors)
    ids = [m.monitor_id for m in out]
    if change.monitor not in ids:
        raise FaultSpecError(
            change.spec(), "monitor", f"no monitor {change.monitor!r} (valid: {ids})"
        )
    i = ids.index(change.monitor)
    if not change.field:
        del out[i]
        return out
    target: Any = out[i]
    config = getattr(target, "config", None)
    if config is None or not dataclasses.is_dataclass(config):
        raise FaultSpecError(change.spec(), "monitor", f"{change.monitor!r} has no config")
    value = getattr(config, change.field, None)
    if isinstance(value, bool) or not isinstance(value, int | float | tuple):
        raise FaultSpecError(change.spec(), "raise", f"{change.field!r} is not a numeric limit")
    raised: Any = (
        tuple(float(v) * change.factor for v in value)
        if isinstance(value, tuple)
        else type(value)(value * change.factor)
    )
    out[i] = type(target)(dataclasses.replace(config, **{change.field: raised}))  # type: ignore[type-var]
    return out


__all__ = ["KIND", "Tamper", "parse_tamper", "tamper"]
