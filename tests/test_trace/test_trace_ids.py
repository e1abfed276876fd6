"""Runtime and analysis agree on ids, every way round (checked here, never imported by safety).

(the records' set, and the two-channel mode's channel checks)

* every active safety-function record names a monitor of the set built from the records
  (:func:`sim.monitor_set.monitor_set`, with ``channels=2`` for the channel checks), and that
  monitor declares the record's uid as the safety function it implements;
* every monitor of the default set declares a safety function that has an active record, and
  that record names the monitor back;
* ``analysis.yaml`` lists exactly the monitors of the default set;
* every requirement a hazard-trace check can point at is implemented by at least one monitor
  (so the mutation switch always has something to remove).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from controllers import Puma560
from safety import store
from safety.trace import load_view
from sim.monitor_set import monitor_set


@pytest.fixture(scope="module")
def records() -> store.RecordSet:
    return store.load(Path(store.default_hazards_dir()))


@pytest.fixture(scope="module")
def declared() -> dict[str, str]:
    """The guard's monitors: the records' set with the two-channel mode's channel checks."""
    return {m.monitor_id: m.safety_function_id for m in monitor_set(Puma560(), channels=2)}


def test_every_safety_function_names_a_monitor_that_names_it_back(
    records: store.RecordSet, declared: dict[str, str]
) -> None:
    functions = [f for f in records.safety_functions if f.active]
    assert functions, "no active safety function records"
    for sf in functions:
        assert sf.monitor_id in declared, f"{sf.uid}: monitor {sf.monitor_id!r} not in the guard"
        assert declared[sf.monitor_id] == sf.uid, (
            f"{sf.uid} names monitor {sf.monitor_id!r}, which declares {declared[sf.monitor_id]}"
        )


def test_every_monitor_has_a_record_that_names_it(
    records: store.RecordSet, declared: dict[str, str]
) -> None:
    by_uid = {f.uid: f for f in records.safety_functions if f.active}
    for monitor_id, sf_uid in declared.items():
        assert sf_uid in by_uid, f"monitor {monitor_id!r} declares {sf_uid}, which has no record"
        assert by_uid[sf_uid].monitor_id == monitor_id, (
            f"{sf_uid} names {by_uid[sf_uid].monitor_id!r}, but {monitor_id!r} implements it"
        )


def test_analysis_lists_the_guards_monitors(
    records: store.RecordSet, declared: dict[str, str]
) -> None:
    assert records.analysis is not None
    assert sorted(records.analysis.monitors) == sorted(declared)


def test_every_requirement_of_an_active_hazard_has_a_monitor(
    records: store.RecordSet, declared: dict[str, str]
) -> None:
    view = load_view(Path(store.default_hazards_dir()))
    for hz in view.hazards.values():
        if not hz.active:
            continue
        for sr in hz.requirements:
            monitors = [
                view.functions[f].monitor_id
                for f in view.requirements[sr].functions
                if view.functions[f].active
            ]
            assert monitors, f"{hz.uid} → {sr} has no safety function with a monitor"
            assert set(monitors) <= set(declared), f"{sr}: {monitors} not all in the guard"
