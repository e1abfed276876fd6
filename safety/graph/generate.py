"""Fault trees generated from the records: one top event per hazard (issue item 5).

For hazard H the top event is OR over H's causes, i.e. the active FMEA and HAZOP entries that
link H. A cause ``c`` is a basic event with the failure rate of its occurrence rating
(``analysis.yaml``'s scale) over the mission time. A cause that safety functions mitigate
(FMEA ``detection_controls``, HAZOP ``safeguards``) enters as ``AND(c, failure of SF₁, …)``:
the hazard needs the cause *and* every function meant to catch it to fail; each safety
function's failure is one shared basic event with λ = the PFHd its implemented architecture
achieves (:func:`verified_pfhd`, the PL verification of its safety-related part records), never
its target PFHd (that would credit the function with the very figure it must be shown to
meet). A function without a verified PFHd gets no credit: its failure event has probability 1.
A cause with no safety function enters the OR directly, so the tree shows what each monitor
buys.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from safety.errors import SafetyError
from safety.graph.build import cause_records
from safety.records import FaultTree, FmeaEntry, SafetyFunction, Status
from safety.records.base import SCHEMA_VERSION
from safety.store import RecordSet


class NoCauseError(SafetyError, ValueError):
    """A hazard has no FMEA/HAZOP cause to build its tree from.

    Attributes:
        uid: The hazard's uid.
    """

    def __init__(self, uid: str) -> None:
        self.uid = uid
        super().__init__(f"{uid}: no active FMEA or HAZOP entry links this hazard; no tree")


def verified_pfhd(records: RecordSet) -> dict[str, tuple[float | None, str]]:
    """Each safety function's PFHd as implemented [1/h], from the PL verification.

    The implemented safety-related parts of a function (``implemented: true``) are verified
    with :func:`safety.pl.verify`; a function with several takes the worst (largest) PFHd.

    Returns:
        Function uid → (PFHd or None, the part uids it comes from). None: a part could not be
        quantified. A function with no implemented part is absent.
    """
    from safety.pl.verify import verify  # local: the PL package draws on this one's graph model

    found: dict[str, list[tuple[float | None, str]]] = {}
    for result in verify(records):
        if result.implemented:
            found.setdefault(result.function, []).append((result.pfhd, result.part))
    out: dict[str, tuple[float | None, str]] = {}
    for uid, results in found.items():
        rates = [r for r, _ in results]
        parts = ", ".join(sorted(p for _, p in results))
        worst = None if any(r is None for r in rates) else max(r for r in rates if r is not None)
        out[uid] = (worst, parts)
    return out


def _sf_failure(
    fn: SafetyFunction, mission: float, pfhd: Mapping[str, tuple[float | None, str]]
) -> dict[str, Any]:
    event: dict[str, Any] = {
        "id": f"F-{fn.uid}",
        "label": f"{fn.title} ({fn.monitor_id}) fails dangerously",
        "source": fn.uid,
    }
    rate, parts = pfhd.get(fn.uid, (None, ""))
    if rate is None:
        why = f"{parts} not quantified" if parts else "no implemented safety-related part"
        event["probability"] = 1.0
        event["data_source"] = f"no verified PFHd ({why}): no credit taken for {fn.uid}"
        return event
    event["failure_rate"] = rate
    event["mission_time_h"] = mission
    event["data_source"] = f"PFHd of {parts} as implemented (PL verification, ISO 13849-1)"
    return event


def generate_fault_tree(
    records: RecordSet,
    hazard_uid: str,
    pfhd: Mapping[str, tuple[float | None, str]] | None = None,
) -> FaultTree:
    """The generated fault tree ``FT-HZ-NNN`` of one hazard (the fault-tree record shape).

    ``pfhd`` is :func:`verified_pfhd` of the records (computed when not given).

    Raises:
        UnknownRecordError: No such hazard.
        NoCauseError: No active FMEA/HAZOP entry links the hazard.
        SafetyError: ``analysis.yaml`` is missing (it holds the occurrence scale).
    """
    hazard = records.hazard(hazard_uid)
    if records.analysis is None:
        raise SafetyError("analysis.yaml is missing: it holds the occurrence-rate scale")
    analysis = records.analysis
    mission = analysis.mission_time_h
    causes = cause_records(records, hazard_uid)
    if not causes:
        raise NoCauseError(hazard_uid)
    rates = verified_pfhd(records) if pfhd is None else pfhd
    gates: list[dict[str, Any]] = []
    events: dict[str, dict[str, Any]] = {}
    top_inputs: list[str] = []
    for cause in causes:
        if isinstance(cause, FmeaEntry):
            occurrence = cause.ratings.occurrence
            label = f"{cause.item}: {cause.failure_mode}"
            guards = cause.detection_controls
        else:
            occurrence = cause.occurrence if cause.occurrence is not None else 10
            label = f"{cause.element}/{cause.characteristic}: {cause.deviation}"
            guards = cause.safeguards
        cause_id = f"C-{cause.uid}"
        events[cause_id] = {
            "id": cause_id,
            "label": label,
            "failure_rate": analysis.failure_rate(occurrence),
            "mission_time_h": mission,
            "source": cause.uid,
            "data_source": (
                f"occurrence rating {occurrence} on analysis.yaml's occurrence scale (a ranking, "
                "not a sourced failure rate)"
            ),
            "assumption": True,
        }
        functions = [
            f
            for link in guards
            if isinstance(f := records.records.get(link.uid), SafetyFunction) and f.active
        ]
        if not functions:
            top_inputs.append(cause_id)
            continue
        for fn in functions:
            events.setdefault(f"F-{fn.uid}", _sf_failure(fn, mission, rates))
        gate_id = f"G-{cause.uid}"
        gates.append(
            {
                "id": gate_id,
                "kind": "and",
                "inputs": [cause_id, *(f"F-{fn.uid}" for fn in functions)],
                "label": f"{cause.uid} not caught by {', '.join(fn.uid for fn in functions)}",
            }
        )
        top_inputs.append(gate_id)
    if len(top_inputs) > 1:
        gates.insert(0, {"id": "TOP", "kind": "or", "inputs": top_inputs, "label": hazard.title})
        top = "TOP"
    else:
        top = top_inputs[0]
    number = hazard_uid.split("-", 1)[1]
    return FaultTree.model_validate(
        {
            "schema_version": SCHEMA_VERSION,
            "uid": f"FT-HZ-{number}",
            "revision": 1,
            "status": Status.DRAFT.value,
            "title": f"Generated: {hazard.title}",
            "top_event": top,
            "hazard": {"uid": hazard.uid, "fingerprint": hazard.fingerprint},
            "description": (
                f"Generated from the records for {hazard.uid}: OR over its {len(causes)} "
                "FMEA/HAZOP causes; a cause mitigated by safety functions is "
                "AND(cause, their failures). "
                f"Cause rates from the occurrence scale, function rates = the PFHd verified for "
                f"the implemented architecture (no credit without one), mission time "
                f"{mission:g} h."
            ),
            "gates": gates,
            "basic_events": [events[k] for k in sorted(events)],
        }
    )


def generate_all(records: RecordSet) -> dict[str, FaultTree]:
    """Generated trees of every active hazard that has causes, keyed by hazard uid."""
    trees: dict[str, FaultTree] = {}
    rates = verified_pfhd(records)
    for hazard in records.hazards:
        if hazard.active and cause_records(records, hazard.uid):
            trees[hazard.uid] = generate_fault_tree(records, hazard.uid, rates)
    return trees


__all__ = ["NoCauseError", "generate_all", "generate_fault_tree", "verified_pfhd"]
