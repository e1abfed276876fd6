"""Safety functions: implemented by a runtime monitor, with reaction, PLr and target PFHd."""

from __future__ import annotations

from collections.abc import Mapping
from enum import StrEnum
from typing import Annotated, ClassVar

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictInt

from safety.records.base import Identifier, Link, OptText, Record, Text
from safety.risk import PL


class Reaction(StrEnum):
    """Reaction of a safety function: a limitation, or an IEC 60204-1 §9.2.2 stop category."""

    LIMIT = "limit"
    """Reduce (scale) the force set-point or speed, keep running."""
    STOP0 = "stop0"
    """Category 0: immediate removal of power (brakes)."""
    STOP1 = "stop1"
    """Category 1: controlled stop, then power removed at standstill."""
    STOP2 = "stop2"
    """Category 2: controlled stop, power kept, standstill monitored."""


Number = StrictFloat | StrictInt


class Parameter(BaseModel):
    """One limit of a safety function: the source of the value its monitor's config holds.

    The simulator builds each monitor's config from these (``sim.monitor_set``); a name that
    is not a field of the monitor's config (nor one of the few documented there) is refused.

    Attributes:
        name: Parameter name as the monitor's config calls it (e.g. ``max_force``).
        value: Number, text, or a vector of numbers.
        unit: SI unit in brackets' sense (``N``, ``m/s``, ``rad``, ``1``, ``s``).
        source: Where the value comes from (standard, table, measurement).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: Identifier
    value: Number | tuple[Number, ...] | Text
    unit: Text
    source: Text


class SafetyFunction(Record):
    """A safety function implemented by one runtime monitor (``monitors`` package).

    Attributes:
        monitor_id: The monitor implementing it (``None`` is a validation error).
        description: What it detects and how it reacts.
        parameters: Its design parameters (limits, tolerances, latencies).
        reaction: What the guard does when it trips.
        max_response_time_s: Detection + reaction latency bound [s] promised to the tests.
        plr: PL required of this function (≥ the PLr of every hazard it mitigates).
        target_pfhd: Target probability of a dangerous failure per hour [1/h].
        hazards: Hazards it mitigates.
        requirements: Safety requirements it implements.
    """

    kind: ClassVar[str] = "safety_function"
    prefix: ClassVar[str] = "SF"

    monitor_id: Identifier | None = None
    description: Text
    parameters: tuple[Parameter, ...] = ()
    reaction: Reaction
    max_response_time_s: Annotated[StrictFloat, Field(gt=0.0)]
    plr: PL
    target_pfhd: Annotated[StrictFloat, Field(gt=0.0, lt=1.0)]
    hazards: Annotated[tuple[Link, ...], Field(min_length=1)]
    requirements: tuple[Link, ...] = ()
    implementation_note: OptText | None = None

    def link_kinds(self) -> Mapping[str, tuple[str, ...]]:  # noqa: D102
        return {"hazards": ("hazard",), "requirements": ("safety_requirement",)}


__all__ = ["Parameter", "Reaction", "SafetyFunction"]
