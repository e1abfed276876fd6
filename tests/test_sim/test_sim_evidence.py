"""``forceguard campaign``: campaign.json evidence, identical on every executor, resumable."""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from safety.cli import main
from safety.pl.campaign import Campaign, fault_kind_rates, read_campaign
from safety.pl.verify import verify
from safety.store import load
from safety.store.sources import default_hazards_dir
from sim import evidence
from sim.campaign import run_campaign
from sim.cli_sweep import Progress, make_executor
from sim.evidence import EvidenceError, git_commit, run_evidence, summarise
from sim.faults.scenarios import SCENARIOS

COMMIT = "c0ffee0"
EPOCH = "1800000000"  # SOURCE_DATE_EPOCH: a fixed `created`, so that files compare byte for byte
KINDS = ("force_nan", "packet_loss")  # two quick scenarios, caught by different monitors
SEEDS = (0, 1)
KILL_TIMEOUT_S = 300.0  # the killed campaign must have written a run by then (loaded machine)


@pytest.fixture(scope="module")
def serial_campaign(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    out = tmp_path_factory.mktemp("serial")
    with pytest.MonkeyPatch.context() as mp_:
        mp_.setenv("SOURCE_DATE_EPOCH", EPOCH)
        run_evidence(out, kinds=KINDS, seeds=SEEDS, commit=COMMIT)
    yield out


@pytest.mark.slow
def test_campaign_json_is_evidence_pl_reads(serial_campaign: Path) -> None:
    campaign = read_campaign(serial_campaign / "campaign.json")
    assert set(campaign.fault_kinds) == set(KINDS)
    assert campaign.seeds == SEEDS and campaign.commit == COMMIT
    for kind, result in campaign.fault_kinds.items():
        assert result.injected == len(SEEDS)
        assert result.response_time_s == SCENARIOS[kind].safe_within
    # the monitors the fault scenarios are built to exercise
    assert set(campaign.fault_kinds["force_nan"].monitors) == {"finite_values"}
    assert set(campaign.fault_kinds["packet_loss"].monitors) == {"watchdog"}
    runs = [json.loads(line) for line in (serial_campaign / "runs.jsonl").read_text().splitlines()]
    assert [r["index"] for r in runs] == list(range(len(KINDS) * len(SEEDS)))
    assert all("safe_within" in r["response_time_source"] for r in runs)


@pytest.mark.slow
def test_process_and_dask_give_the_same_campaign_json(
    serial_campaign: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    distributed = pytest.importorskip("distributed")
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    with ProcessPoolExecutor(2, mp_context=mp.get_context("spawn")) as ex:
        run_evidence(tmp_path / "p", kinds=KINDS, seeds=SEEDS, commit=COMMIT, executor=ex)
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        executor, client = make_executor("dask://" + cluster.scheduler_address, 2)
        try:
            run_evidence(tmp_path / "d", kinds=KINDS, seeds=SEEDS, commit=COMMIT, executor=executor)
        finally:
            client.close()
    for name in ("campaign.json", "runs.jsonl"):
        expected = (serial_campaign / name).read_bytes()
        assert (tmp_path / "p" / name).read_bytes() == expected, name
        assert (tmp_path / "d" / name).read_bytes() == expected, name


@pytest.mark.slow
def test_killed_campaign_resumes_to_the_same_campaign_json(
    serial_campaign: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "killed"
    argv = ["--out", str(out), "--executor", "serial", "--commit", COMMIT, "--no-progress"]
    env = {**os.environ, "SOURCE_DATE_EPOCH": EPOCH}
    cmd = [sys.executable, "-m", "safety.cli", "campaign", "--kinds", ",".join(KINDS)]
    proc = subprocess.Popen([*cmd, "--seeds", str(len(SEEDS)), *argv], env=env)
    runs = out / "runs.jsonl"
    deadline = time.monotonic() + KILL_TIMEOUT_S
    while not (runs.exists() and runs.read_bytes().count(b"\n") >= 1):
        assert proc.poll() is None and time.monotonic() < deadline, "no run finished"
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    kept = evidence.read_runs(runs)
    assert 1 <= len(kept) < len(KINDS) * len(SEEDS)
    assert not (out / "campaign.json").exists()
    # without --resume the unfinished campaign is refused, not overwritten
    assert main(["campaign", *argv]) == 2

    ran: list[int] = []
    run_fault = evidence.run_fault

    def counted(run: evidence.FaultRun) -> dict[str, Any]:
        ran.append(run.index)
        return run_fault(run)

    monkeypatch.setattr(evidence, "run_fault", counted)
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    assert main(["campaign", "--resume", *argv]) == 0
    assert sorted(ran) == sorted(set(range(len(KINDS) * len(SEEDS))) - set(kept))
    for name in ("campaign.json", "runs.jsonl"):
        assert (out / name).read_bytes() == (serial_campaign / name).read_bytes(), name


def _one_line_error(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("forceguard campaign: error:"), err
    return err


def _meta(out: Path, **fields: Any) -> None:
    out.mkdir()
    meta = {
        "commit": COMMIT,
        "robot": "puma560",
        "task": "circle",
        "kinds": list(KINDS),
        "seeds": list(SEEDS),
        "confidence": 0.95,
        "without": [],
    }
    (out / "meta.json").write_text(json.dumps(meta | fields))
    (out / "runs.jsonl").write_text("")


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--kinds", "force_nan,quake"], "unknown fault kind quake; valid: force_dropout"),
        (["--robot", "ur3"], "unknown robot 'ur3'; valid: puma560, kr6r700sixx"),
        (["--task", "spiral"], "unknown task 'spiral'; valid: circle"),
        (["--seeds", "0"], "invalid --seeds '0'; valid: an integer in [1,"),
        (["--executor", "mpi://x"], "valid: serial, process, dask://HOST:PORT"),
        (["--resume"], "no campaign to resume (no meta.json)"),
    ],
)
def test_bad_input_is_one_line(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, extra: list[str], needle: str
) -> None:
    argv = ["campaign", "--out", str(tmp_path / "c"), "--commit", COMMIT, "--no-progress"]
    assert needle in _one_line_error(capsys, [*argv, *extra])


@pytest.mark.parametrize(
    ("stored", "extra", "needle"),
    [
        ({"commit": "aaaaaaa"}, [], "field 'commit': the campaign ran 'aaaaaaa', this run has"),
        ({}, ["--robot", "puma560", "--task", "circle", "--commit", "bbbbbbb"], "'commit'"),
        ({"robot": "ur5e"}, ["--robot", "puma560"], "field 'robot': the campaign ran 'ur5e'"),
        ({}, ["--seeds", "5"], "field 'seeds'"),
    ],
)
def test_resume_refuses_another_campaign(
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    stored: dict[str, Any],
    extra: list[str],
    needle: str,
) -> None:
    out = tmp_path / "c"
    _meta(out, **stored)
    argv = ["campaign", "--out", str(out), "--resume", "--no-progress", "--commit", COMMIT]
    err = _one_line_error(capsys, [*argv, *extra])
    assert needle in err and str(out / "meta.json") in err


def test_commit_outside_a_git_checkout_is_refused(tmp_path: Path) -> None:
    with pytest.raises(EvidenceError, match=r"not a git checkout.*give --commit"):
        git_commit(tmp_path)


def test_every_fault_kind_weights_an_fmea_failure_mode() -> None:
    """Each kind represents ≥ 1 active FMEA failure mode, so its measured DC has a weight."""
    records = load(default_hazards_dir())
    assert records.analysis is not None
    rates = fault_kind_rates(
        (e.faults, records.analysis.failure_rate(e.ratings.occurrence))
        for e in records.fmea_entries
        if e.active
    )
    assert {k for k in SCENARIOS if rates.get(k, 0.0) <= 0.0} == set()


MUTATION_SEEDS = 8
"""8 of 8 in time is the fewest runs whose 95 % lower bound (0.63) reaches the low DC band."""


def _watchdog_measures(records: Any) -> set[str]:
    """Ids of the single-channel measures whose measured DC the watchdog implements.

    (A single-channel campaign's DC serves the single-channel parts only.)
    """
    from safety.records import SafetyRelatedPart

    return {
        m.id
        for part in records
        if isinstance(part, SafetyRelatedPart)
        and part.active
        and part.architecture == "single_channel"
        for sub in part.subsystems
        for m in sub.diagnostics
        if m.measured is not None and "watchdog" in m.measured.monitors
    }


@pytest.mark.slow
def test_removing_the_watchdog_lowers_the_dc_it_measures_not_the_category_b_pl(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Mutation: without the watchdog, packet loss is caught late by other monitors.

    A single-channel campaign's DC serves the single-channel parts, all of category B, whose
    PFHd is 1/MTTFd whatever the DC: their PL does not change.
    """
    kinds = ("comm_delay", "packet_loss")  # the watchdog's measures' fault kinds
    records = load(default_hazards_dir())
    results = []
    with ProcessPoolExecutor(2, mp_context=mp.get_context("spawn")) as ex:
        for name, without in (("guard", ()), ("no_watchdog", ("watchdog",))):
            run_evidence(
                tmp_path / name,
                kinds=kinds,
                seeds=range(MUTATION_SEEDS),
                commit=COMMIT,
                without=without,
                executor=ex,
            )
            results.append(verify(records, read_campaign(tmp_path / name / "campaign.json")))
    lowered: set[str] = set()
    changed_pl = 0
    for full, mutant in zip(*results, strict=True):
        assert full.part == mutant.part
        for sub, sub_m in zip(full.subsystems, mutant.subsystems, strict=True):
            for dc, dc_m in zip(sub.diagnostics, sub_m.diagnostics, strict=True):
                if dc.measured is None or dc_m.measured is None:
                    assert dc.measured == dc_m.measured
                elif dc_m.measured < dc.measured:
                    lowered.add(dc.id)
                else:
                    assert dc_m.measured == dc.measured
        if full.pl != mutant.pl:
            changed_pl += 1
            assert mutant.pl is None or (full.pl is not None and mutant.pl.rank < full.pl.rank)
    assert lowered == _watchdog_measures(records)
    assert changed_pl == 0, "a category B PL changed with the DC"
    # `forceguard pl --campaign` claims the measured DC for those measures
    argv = ["pl", "--campaign", str(tmp_path / "guard" / "campaign.json"), "--commit", COMMIT]
    assert main([*argv, "--json"]) in (0, 1)  # 1: a function misses its PLr
    shown = json.loads(capsys.readouterr().out)
    bases = {
        d["id"]: d["basis"]
        for f in shown["functions"]
        for sub in f["subsystems"]
        for d in sub["diagnostics"]
        if d["id"] in lowered
    }
    assert set(bases) == lowered and set(bases.values()) == {"measured"}


_VERDICT = st.sampled_from(("in_time", "late", "missed"))
_LATENCY = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)


@given(
    runs=st.dictionaries(
        st.sampled_from(sorted(SCENARIOS)),
        st.lists(st.tuples(_VERDICT, _LATENCY), min_size=1, max_size=12),
        min_size=1,
        max_size=4,
    )
)
def test_summary_counts_every_run_once_and_validates(
    runs: dict[str, list[tuple[str, float]]],
) -> None:
    records = [
        {
            "kind": kind,
            "detection": verdict,
            "detected_after_s": None if verdict == "missed" else latency,
            "monitor": None if verdict == "missed" else "watchdog",
            "response_time_s": SCENARIOS[kind].safe_within,
        }
        for kind, cases in runs.items()
        for verdict, latency in cases
    ]
    meta = {"commit": COMMIT, "robot": "puma560", "task": "circle", "kinds": list(runs),
            "seeds": [0], "confidence": 0.95}  # fmt: skip
    data = summarise(records, meta, "2027-01-15T08:00:00+00:00")
    campaign = Campaign.model_validate(data)  # counts add up, bounds are Clopper–Pearson's
    for kind, cases in runs.items():
        result = campaign.fault_kinds[kind]
        verdicts = [v for v, _ in cases]
        assert (result.detected_in_time, result.detected_late, result.missed) == tuple(
            verdicts.count(v) for v in ("in_time", "late", "missed")
        )
        detected = [t for v, t in cases if v != "missed"]
        assert result.monitors == ({"watchdog": len(detected)} if detected else {})
        if detected:
            assert result.latency is not None
            assert result.latency.max_s == pytest.approx(max(detected), abs=LATENCY_ROUNDING_S)
        else:
            assert result.latency is None


LATENCY_ROUNDING_S = 1e-6  # the file stores latencies to the microsecond


def _slow_fake(run: evidence.FaultRun) -> dict[str, object]:
    if run.index == 0:
        time.sleep(0.5)  # run 0 finishes after the others
    return {"index": run.index}


def test_unordered_stream_writes_each_run_when_it_finishes(tmp_path: Path) -> None:
    out = tmp_path / "runs.jsonl"
    runs = evidence.make_runs(KINDS, range(3))
    with ThreadPoolExecutor(2) as ex:
        assert run_campaign(runs, out, ex, window=2, fn=_slow_fake, ordered=False) == len(runs)
    indices = [json.loads(line)["index"] for line in out.read_text().splitlines()]
    assert sorted(indices) == list(range(len(runs))) and indices[0] != 0


def test_progress_bar_shows_the_share_done(capsys: pytest.CaptureFixture[str]) -> None:
    bar = Progress(4, True, "campaign", "runs")
    bar(0)
    bar(4)
    err = capsys.readouterr().err
    assert f"campaign: [{'#' * Progress.WIDTH}] 4/4 runs" in err and err.endswith("\n")
