"""The fault campaign's evidence file (``campaign.json``) and the DC measured from it.

A campaign injects each fault kind into the closed loop many times and counts, per kind, the
runs whose fault was detected and brought to the safe state within the safety function's
response time, detected late, or missed. The DC a diagnostic measure may claim from it is the
**Clopper–Pearson lower confidence bound** of the in-time detection fraction, never the point
estimate, averaged over the measure's fault kinds with the failure rates of the FMEA failure
modes each kind represents as weights (an FMEA entry names the fault kinds that produce it in
its ``faults`` field; its occurrence rating gives its rate through ``analysis.yaml``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Annotated, Literal, Self

from pydantic import (
    AwareDatetime,
    BaseModel,
    ConfigDict,
    Field,
    StrictFloat,
    StrictInt,
    StringConstraints,
    ValidationError,
    model_validator,
)

from safety.pl.errors import CampaignError
from safety.pl.stats import clopper_pearson_lower
from safety.records.base import Identifier, Text

CAMPAIGN_SCHEMA_VERSION = "1"
BOUND_TOLERANCE = 1e-6
"""How far a stored lower bound may lie from the recomputed one (the file rounds it)."""

Count = Annotated[StrictInt, Field(ge=0)]
Seconds = Annotated[StrictFloat | StrictInt, Field(ge=0.0, allow_inf_nan=False)]


class Latency(BaseModel):
    """Detection latency of the detected runs [s] (fault onset → safe state commanded)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    min_s: Seconds
    median_s: Seconds
    p95_s: Seconds
    max_s: Seconds

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if not self.min_s <= self.median_s <= self.p95_s <= self.max_s:
            raise ValueError("latency must satisfy min ≤ median ≤ p95 ≤ max")
        return self


class FaultKindResult(BaseModel):
    """What the campaign saw for one fault kind.

    Attributes:
        injected: Runs with this fault injected.
        detected_in_time: Detected and brought to the safe state within the response time.
        detected_late: Detected after the response time.
        missed: Never detected.
        response_time_s: The response time the runs were judged against [s].
        monitors: Detections per monitor id (the first monitor that tripped in each run).
        latency: Latency distribution of the detected runs.
        lower_bound: The Clopper–Pearson lower bound of ``detected_in_time / injected``.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    injected: Annotated[StrictInt, Field(ge=1)]
    detected_in_time: Count
    detected_late: Count
    missed: Count
    response_time_s: Annotated[StrictFloat | StrictInt, Field(gt=0.0, allow_inf_nan=False)]
    monitors: Mapping[Identifier, Count] = {}
    latency: Latency | None = None
    lower_bound: Annotated[StrictFloat | StrictInt, Field(ge=0.0, le=1.0)]

    @model_validator(mode="after")
    def _counts(self) -> Self:
        if self.detected_in_time + self.detected_late + self.missed != self.injected:
            raise ValueError("detected_in_time + detected_late + missed must equal injected")
        if sum(self.monitors.values()) > self.detected_in_time + self.detected_late:
            raise ValueError("monitors count more detections than the runs detected")
        return self


class Campaign(BaseModel):
    """A campaign's evidence file.

    Attributes:
        schema_version: ``"1"``.
        commit: The git commit of forceguard the campaign ran (7–40 hex digits).
        robot: The arm (``controllers.robot`` name).
        task: The task (name or file).
        created: When the campaign finished (ISO 8601 with a time zone).
        seeds: The random seeds used.
        confidence: Confidence of the lower bounds (two-sided interval, lower end).
        fault_kinds: Results per fault kind.
        architecture: The architecture the guard ran as (``single_channel``, the default
            and what a file without the field measured, or ``two_channel``); its DC serves the
            safety-related parts of that architecture only.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    schema_version: Literal["1"]
    commit: Annotated[str, StringConstraints(strict=True, pattern=r"^[0-9a-f]{7,40}$")]
    robot: Identifier
    task: Text
    created: AwareDatetime
    seeds: Annotated[tuple[StrictInt, ...], Field(min_length=1)]
    confidence: Annotated[StrictFloat, Field(gt=0.5, lt=1.0)] = 0.95
    fault_kinds: Annotated[Mapping[Identifier, FaultKindResult], Field(min_length=1)]
    architecture: Literal["single_channel", "two_channel"] = "single_channel"

    @model_validator(mode="after")
    def _bounds(self) -> Self:
        for kind, result in self.fault_kinds.items():
            bound = detection_lower_bound(result, self.confidence)
            if not math.isclose(result.lower_bound, bound, abs_tol=BOUND_TOLERANCE):
                raise ValueError(
                    f"fault_kinds.{kind}.lower_bound: {result.lower_bound} is not the "
                    f"Clopper–Pearson lower bound {bound:.6f} of {result.detected_in_time}/"
                    f"{result.injected} at {self.confidence:.0%}"
                )
        return self


def detection_lower_bound(result: FaultKindResult, confidence: float = 0.95) -> float:
    """Lower end of the two-sided Clopper–Pearson interval of the in-time detection fraction."""
    return clopper_pearson_lower(result.detected_in_time, result.injected, (1.0 - confidence) / 2)


def read_campaign(path: Path) -> Campaign:
    """Read and validate a ``campaign.json``.

    Raises:
        CampaignError: The file is unreadable, not JSON, or breaks the schema (the message names
            the file and the field).
    """
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise CampaignError(str(path), "", "", f"cannot read: {exc.strerror}") from None
    except json.JSONDecodeError as exc:
        raise CampaignError(str(path), "", "", f"not valid JSON: {exc}") from None
    try:
        return Campaign.model_validate(data)
    except ValidationError as exc:
        err = exc.errors(include_url=False)[0]
        loc = ".".join(str(p) for p in err["loc"])
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        raise CampaignError(str(path), "", loc, err["msg"] + more) from None


def check_campaign(
    campaign: Campaign,
    file: str,
    *,
    commit: str | None,
    robot: str,
    records_modified: datetime | None = None,
) -> list[str]:
    """Refuse a campaign from another commit or robot; warn when it is older than the records.

    Args:
        campaign: The campaign read.
        file: Its path, for messages.
        commit: The commit the records are at (``None``: unknown, which is refused).
        robot: The arm the records assess.
        records_modified: When the records last changed (a warning when the campaign is older).

    Returns:
        Warnings.

    Raises:
        CampaignError: The campaign is from another commit or robot.
    """
    if commit is None:
        raise CampaignError(file, "", "commit", "the records' commit is unknown (not a git tree)")
    short = min(len(commit), len(campaign.commit))
    if commit[:short] != campaign.commit[:short]:
        raise CampaignError(
            file,
            "",
            "commit",
            f"campaign ran commit {campaign.commit}, the records are at {commit}",
        )
    if campaign.robot != robot:
        raise CampaignError(
            file,
            "",
            "robot",
            f"campaign ran robot {campaign.robot!r}, the records assess {robot!r}",
        )
    warnings = []
    if records_modified is not None and campaign.created < records_modified:
        warnings.append(
            f"{file}: field 'created': campaign ({campaign.created.isoformat()}) is older than "
            f"the records (changed {records_modified.isoformat()}); re-run it"
        )
    return warnings


@dataclass(frozen=True)
class MeasuredValue:
    """A DC measured for one diagnostic measure.

    Attributes:
        dc: The weighted lower bound (fraction), ``None`` when it cannot be established.
        weights: Fault kind → weight [1/h] used.
        bounds: Fault kind → lower bound.
        problems: Why the DC could not be established (or parts of it).
    """

    dc: float | None
    weights: Mapping[str, float]
    bounds: Mapping[str, float]
    problems: tuple[str, ...]


def measured_dc(
    campaign: Campaign, fault_kinds: Iterable[str], rates: Mapping[str, float]
) -> MeasuredValue:
    """The DC of a measure: ``Σ w_k · LB_k / Σ w_k`` over its fault kinds ``k``.

    Args:
        campaign: The campaign.
        fault_kinds: The measure's fault kinds.
        rates: Fault kind → the summed failure rate [1/h] of the FMEA failure modes it
            represents (see :func:`fault_kind_rates`).
    """
    weights: dict[str, float] = {}
    bounds: dict[str, float] = {}
    problems = []
    for kind in fault_kinds:
        result = campaign.fault_kinds.get(kind)
        if result is None:
            problems.append(f"fault kind {kind!r} was not injected by the campaign")
            continue
        if rates.get(kind, 0.0) <= 0.0:
            problems.append(f"fault kind {kind!r} represents no FMEA failure mode (no weight)")
            continue
        weights[kind] = rates[kind]
        bounds[kind] = detection_lower_bound(result, campaign.confidence)
    if problems or not weights:
        return MeasuredValue(None, weights, bounds, tuple(problems) or ("no fault kinds",))
    total = sum(weights.values())
    dc = sum(weights[k] * bounds[k] for k in weights) / total
    return MeasuredValue(dc, weights, bounds, ())


def fault_kind_rates(entries: Iterable[tuple[Iterable[str], float]]) -> dict[str, float]:
    """Fault kind → summed failure rate [1/h] of the failure modes producing it.

    Args:
        entries: ``(fault kinds, failure rate)`` of each active FMEA failure mode.
    """
    rates: dict[str, float] = {}
    for kinds, rate in entries:
        for kind in kinds:
            rates[kind] = rates.get(kind, 0.0) + rate
    return rates


__all__ = [
    "CAMPAIGN_SCHEMA_VERSION",
    "Campaign",
    "FaultKindResult",
    "Latency",
    "MeasuredValue",
    "check_campaign",
    "detection_lower_bound",
    "fault_kind_rates",
    "measured_dc",
    "read_campaign",
]
