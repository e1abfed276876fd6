"""Detection budgets from the hazard: measure them and write them into the hazard records.

For each fault kind (default: every kind an active, in-scope hazard record names that has a
closed-loop scenario) :func:`sim.faults.budgets.measure` finds the process safety time (the
shortest unguarded fault window that shows the scenario's hazard), the stopping time and
distance of the stop the guard applies (ISO 10218-1 stopping performance, on the nominal task)
and the guarded detection time. ``--write`` puts them into every hazard record that names the
kind (``detection_budgets``, revision bumped); then review and stamp the links
(``forceguard hazards stamp HZ-… --yes``) and run ``forceguard hazards validate``, which
reports a kind whose detection misses its budget, or whose stop is slower than the process
safety time, as a finding. A kind whose unguarded scenario shows no hazard gets no budget.

Usage::

    .venv/bin/python benchmarks/detection_budgets.py --kinds torque_loss --write
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any


def _hazard_kinds(records: Any) -> dict[str, list[str]]:
    """Fault kind → uids of the active, in-scope hazards that name it."""
    out: dict[str, list[str]] = {}
    for hz in records.hazards:
        if hz.active and hz.out_of_scope is None:
            for kind in hz.faults:
                out.setdefault(kind, []).append(hz.uid)
    return out


def _entry(m: Any) -> dict[str, Any]:
    return {
        "fault": m.kind,
        "process_safety_time_s": m.process_safety_time_s,
        "stopping_time_s": m.stopping_time_s,
        "stopping_distance_m": m.stopping_distance_m,
        "measured_detection_s": m.measured_detection_s,
        "source": (
            f"benchmarks/detection_budgets.py, seed {m.seed}: shortest unguarded window of the "
            f"{m.kind} scenario showing its hazard; {m.stop} stopping time and TCP distance on "
            "the nominal task (stop_demand); guarded first detection"
        ),
    }


def _write(root: Path, records: Any, uid: str, entries: list[dict[str, Any]]) -> None:
    from safety.store.loader import record_path, write_record

    hz = records.hazard(uid)
    kinds = {e["fault"] for e in entries}
    kept = [b.model_dump() for b in (hz.detection_budgets or ()) if b.fault not in kinds]
    data = hz.model_dump(mode="json", exclude_none=True)
    data["detection_budgets"] = sorted([*kept, *entries], key=lambda e: e["fault"])
    data["revision"] = hz.revision + 1
    write_record(record_path(root, records, uid), type(hz).model_validate(data))


def main() -> None:
    """Measure, print, and with ``--write`` update the hazard records."""
    from safety.store import default_hazards_dir, load
    from sim.faults.budgets import measure
    from sim.faults.scenarios import SCENARIOS

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kinds", nargs="*", help="fault kinds (default: every recorded one)")
    parser.add_argument("--seed", type=int, default=0, help="scenario seed (default 0)")
    parser.add_argument("--hazards", type=Path, default=None, help="records folder")
    parser.add_argument("--write", action="store_true", help="write into the hazard records")
    args = parser.parse_args()
    root = Path(args.hazards or default_hazards_dir())
    records = load(root)
    named = _hazard_kinds(records)
    kinds = args.kinds or sorted(k for k in named if k in SCENARIOS)
    updates: dict[str, list[dict[str, Any]]] = {}
    for kind in kinds:
        m = measure(kind, args.seed)
        print(json.dumps(m.to_dict()))
        if m.process_safety_time_s is None:
            print(f"{kind}: the unguarded scenario shows no hazard: no budget")
            continue
        if m.budget_s is not None and m.budget_s <= 0.0:
            print(f"FINDING {kind}: the {m.stop} stop takes {m.stopping_time_s:g} s, longer "
                  f"than the process safety time {m.process_safety_time_s:g} s")  # fmt: skip
        elif m.measured_detection_s is None or m.measured_detection_s > (m.budget_s or 0.0):
            print(f"FINDING {kind}: detected after {m.measured_detection_s} s, beyond the "
                  f"budget {m.budget_s:g} s")  # fmt: skip
        for uid in named.get(kind, ()):
            updates.setdefault(uid, []).append(_entry(m))
    if args.write:
        for uid, entries in sorted(updates.items()):
            _write(root, records, uid, entries)
            print(f"wrote {uid}: review it, then `forceguard hazards stamp {uid} --yes`")


if __name__ == "__main__":
    main()
