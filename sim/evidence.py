"""The fault campaign as evidence: every fault kind × seeds, guarded, in ``campaign.json``.

Each run injects one fault kind into its closed-loop scenario (:mod:`sim.faults.scenarios`:
the scheme, the seeded onset and magnitude) with the default guard on, and is judged against
the scenario's budgets, which are the response time of the safety function the fault
challenges: detected **in time** when the first guard event comes within the scenario's
``detect_within`` and the safe state is reached within its ``safe_within`` after the onset;
detected **late** when a guard event comes, but not both in time; **missed** when no guard
event comes (an exception escaping the loop is recorded with the run and counts as missed).
``campaign.json`` holds the response time judged against (``safe_within``) per kind; each run
record in ``runs.jsonl`` also names both budgets and where they come from.

The guard runs in one architecture per campaign (``architecture`` in ``meta.json`` and
``campaign.json``): ``single_channel`` (the default: the guard on the controller's readings)
or ``two_channel`` (``GuardConfig.channels=2``: the guard as the monitoring channel with the
channel checks, switching both STO and brake channels; the drives' watchdog armed). A
campaign's measured DC serves the safety-related parts of its own architecture.

A campaign folder holds ``meta.json`` (commit, robot, task, kinds, seeds, confidence, the
monitors left out), ``runs.jsonl`` (one record per finished run, written as soon as the run
finishes, in any order) and, once every run is done, ``campaign.json``
(:class:`safety.pl.campaign.Campaign`) with ``runs.jsonl`` rewritten in run order. An
interrupted campaign keeps every finished run; resuming it runs only the missing ones, and the
result is the same as an uninterrupted campaign's (``created`` aside, which is the finishing
time unless ``SOURCE_DATE_EPOCH`` fixes it, as for reproducible builds).

The runs go through :func:`sim.campaign.run_campaign`, so any ``concurrent.futures.Executor``
(local processes, a Dask cluster) gives the same ``campaign.json``.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sim.evidence_files import (
    EvidenceError,
    _check_resumable,
    _created,
    git_commit,
    git_dirty,
    read_meta,
    read_runs,
)
from sim.evidence_summary import summarise


def _robots() -> tuple[str, ...]:
    from controllers.robot import robot_names
    from sim.workspace import DEFAULT_ROBOT

    return (DEFAULT_ROBOT, *(n for n in robot_names() if n != DEFAULT_ROBOT))


ROBOTS = _robots()
"""The arms a campaign can run (every built-in arm, the paper's Puma 560 first: the default)."""
TASKS = ("circle",)
"""The tasks a campaign can run (each scenario's scheme on the paper's circle task)."""
CONFIDENCE = 0.95
RESPONSE_TIME_SOURCE = (
    "fault scenario budgets: sim.faults.scenarios.SCENARIOS[kind].detect_within (first guard "
    "event) and .safe_within (safe state reached), seconds after the fault onset"
)
ARCHITECTURES = {"single_channel": 1, "two_channel": 2}
"""The architectures a campaign can measure, with the guard's ``channels``."""
META = "meta.json"
RUNS = "runs.jsonl"
CAMPAIGN = "campaign.json"


@dataclass(frozen=True)
class FaultRun:
    """One guarded run (picklable, small).

    Attributes:
        index: Position in the campaign.
        kind: Fault kind (a key of :data:`sim.faults.scenarios.SCENARIOS`).
        seed: The case's seed (onset time and magnitude).
        without: Default monitors left out of the guard (empty for evidence).
        channels: The guard's architecture (1 or 2).
        robot: The built-in arm (its plant, task site and monitors; see
            :func:`sim.faults.outcome.run_scenario`).
        hazards: The records folder whose safety functions define the monitors ("":
            forceguard's own).
    """

    index: int
    kind: str
    seed: int
    without: tuple[str, ...] = ()
    channels: int = 1
    robot: str = ROBOTS[0]
    hazards: str = ""


def make_runs(
    kinds: Iterable[str],
    seeds: Iterable[int],
    without: Iterable[str] = (),
    channels: int = 1,
    robot: str = ROBOTS[0],
    hazards: str = "",
) -> list[FaultRun]:
    """Every (kind, seed) in a fixed order: kind by kind, seeds ascending."""
    seeds, leave_out = tuple(seeds), tuple(sorted(without))
    kinds = tuple(kinds)
    return [
        FaultRun(i * len(seeds) + j, kind, seed, leave_out, channels, robot, hazards)
        for i, kind in enumerate(kinds)
        for j, seed in enumerate(seeds)
    ]


def run_fault(run: FaultRun) -> dict[str, Any]:
    """Run one case guarded and judge it against its scenario's budgets (JSON-ready)."""
    from sim.faults.scenarios import SCENARIOS, guarded_ok, run_scenario

    scenario = SCENARIOS[run.kind]
    o = run_scenario(
        scenario,
        guarded=True,
        seed=run.seed,
        without=run.without,
        channels=run.channels,
        robot=run.robot,
        hazards=run.hazards or None,
    )
    detected = o.detected_after
    if detected is None:
        verdict = "missed"
    elif (
        detected <= scenario.detect_within
        and o.safe_after is not None
        and o.safe_after <= scenario.safe_within
    ):
        verdict = "in_time"
    else:
        verdict = "late"
    record: dict[str, Any] = {
        "index": run.index,
        "kind": run.kind,
        "seed": run.seed,
        "scheme": o.scheme,
        "spec": o.spec,
        "onset_s": o.t0,
        "detection": verdict,
        "detected_after_s": detected,
        "safe_after_s": o.safe_after,
        "safe_state": o.safe_state,
        "monitor": o.events[0][1] if o.events else None,
        "events": [list(e) for e in o.events[:8]],
        "detect_within_s": scenario.detect_within,
        "response_time_s": scenario.safe_within,
        "response_time_source": RESPONSE_TIME_SOURCE,
        "hazard": scenario.hazard(o),
        "failures": guarded_ok(scenario, o),
        "exception": o.exception,
        "nonfinite_torques": o.nonfinite_torques,
    }
    if run.without:
        record["without"] = list(run.without)
    if run.channels != 1:
        record["channels"] = run.channels
    if run.robot != ROBOTS[0]:
        record["robot"] = run.robot
    return record


def run_evidence(
    out: Path,
    *,
    kinds: Sequence[str],
    seeds: Sequence[int],
    commit: str,
    robot: str = ROBOTS[0],
    task: str = TASKS[0],
    confidence: float = CONFIDENCE,
    without: Iterable[str] = (),
    architecture: str = "single_channel",
    hazards: Path | None = None,
    resume: bool = False,
    executor: Executor | None = None,
    window: int = 8,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """Run (or continue) a campaign in ``out`` and write its ``campaign.json``.

    Args:
        out: The campaign folder (created).
        kinds: Fault kinds.
        seeds: Seeds (one guarded run per kind and seed).
        commit: The forceguard commit being run (:func:`git_commit`).
        robot: The arm (one of :data:`ROBOTS`).
        task: The task (one of :data:`TASKS`).
        confidence: Confidence of the Clopper–Pearson lower bounds.
        without: Default monitors left out of the guard (to measure what each contributes;
            never for evidence of the guard as built).
        architecture: ``single_channel`` or ``two_channel`` (:data:`ARCHITECTURES`).
        hazards: The records folder whose safety functions define the monitors (default:
            forceguard's own); ``meta.json`` names it and the limits' fingerprint.
        resume: Continue the campaign in ``out``: check it ran the same commit, robot, task,
            kinds, seeds and monitors, and run only the runs not yet finished.
        executor: Where to run (``None``: serially here).
        window: Largest number of runs in flight.
        progress: Called with (runs finished, runs in all).

    Returns:
        The ``campaign.json`` content.

    Raises:
        EvidenceError: Unknown robot, task or kind; ``out`` holds an unfinished campaign and
            ``resume`` is false; or ``resume`` finds another campaign (or none).
    """
    from sim.campaign import run_campaign
    from sim.faults.scenarios import SCENARIOS

    kinds, seeds = list(dict.fromkeys(kinds)), list(dict.fromkeys(seeds))
    if robot not in ROBOTS:
        raise EvidenceError(f"unknown robot {robot!r}; valid: {', '.join(ROBOTS)}")
    if task not in TASKS:
        raise EvidenceError(f"unknown task {task!r}; valid: {', '.join(TASKS)}")
    if architecture not in ARCHITECTURES:
        raise EvidenceError(
            f"unknown architecture {architecture!r}; valid: {', '.join(ARCHITECTURES)}"
        )
    bad = [k for k in kinds if k not in SCENARIOS]
    if bad or not kinds:
        raise EvidenceError(
            f"unknown fault kind {', '.join(bad) or '(none)'}; valid: {', '.join(SCENARIOS)}"
        )
    meta = {
        "commit": commit,
        "robot": robot,
        "task": task,
        "kinds": kinds,
        "seeds": seeds,
        "confidence": confidence,
        "without": sorted(without),
        "architecture": architecture,
    }
    if hazards is not None:
        from sim.monitor_set import monitor_set
        from sim.workspace import arm

        meta["hazards"] = str(hazards)
        meta["monitor_set_fingerprint"] = monitor_set(arm(robot), hazards).fingerprint
    plan = make_runs(
        kinds,
        seeds,
        without,
        ARCHITECTURES[architecture],
        robot,
        "" if hazards is None else str(hazards),
    )
    out.mkdir(parents=True, exist_ok=True)
    meta_path, runs_path, campaign_path = out / META, out / RUNS, out / CAMPAIGN
    if resume:
        _check_resumable(meta_path, read_meta(meta_path), meta)
        done = read_runs(runs_path)
        for index, record in done.items():
            if index >= len(plan) or (record.get("kind"), record.get("seed")) != (
                plan[index].kind,
                plan[index].seed,
            ):
                raise EvidenceError(f"{runs_path}: run {index} is not a run of this campaign")
    else:
        if runs_path.exists() and not campaign_path.exists():
            raise EvidenceError(
                f"{out}: holds an unfinished campaign; --resume continues it, or choose "
                "another --out"
            )
        campaign_path.unlink(missing_ok=True)
        meta_path.write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n", encoding="utf-8")
        runs_path.write_text("", encoding="utf-8")
        done = {}
    todo = [r for r in plan if r.index not in done]
    finished = len(plan) - len(todo)
    if progress is not None:
        progress(finished, len(plan))
    run_campaign(
        todo,
        runs_path,
        executor,
        window=window,
        progress=None if progress is None else (lambda n: progress(finished + n, len(plan))),
        fn=run_fault,
        ordered=False,
        append=True,
    )
    done = read_runs(runs_path)
    runs = [done[r.index] for r in plan]
    data = summarise(runs, meta, _created())
    ordered = "".join(json.dumps(r, sort_keys=True) + "\n" for r in runs)
    tmp = runs_path.with_suffix(".tmp")
    tmp.write_text(ordered, encoding="utf-8")
    tmp.replace(runs_path)
    campaign_path.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return data


__all__ = [
    "ARCHITECTURES",
    "CAMPAIGN",
    "CONFIDENCE",
    "META",
    "RESPONSE_TIME_SOURCE",
    "ROBOTS",
    "RUNS",
    "TASKS",
    "EvidenceError",
    "FaultRun",
    "git_commit",
    "git_dirty",
    "make_runs",
    "read_meta",
    "read_runs",
    "run_evidence",
    "run_fault",
    "summarise",
]
