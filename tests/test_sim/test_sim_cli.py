"""``forceguard simulate`` and ``forceguard sweep``: outputs and one-line usage errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from safety.cli import main


def _one_line_error(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    return err


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["simulate", "--scheme", "modified-stiffness"], "valid: customary-impedance"),
        (
            ["simulate", "--scheme", "modified-hybrid", "--duration", "-1"],
            "valid: a number of seconds",
        ),
        (["simulate", "--scheme", "modified-hybrid", "--duration", "abc"], "invalid duration"),
        (
            ["simulate", "--scheme", "modified-hybrid", "--fault", "no_such_fault@1-2"],
            "no_such_fault",
        ),
        (["simulate", "--scheme", "modified-hybrid", "--set", "kj=1"], "valid: approach_depth"),
        (["simulate", "--scheme", "modified-hybrid", "--set", "ki=-1"], "must be ≥ 0"),
        (["simulate", "--scheme", "modified-hybrid", "--set", "ki"], "valid: KEY=VALUE"),
        (["sweep", "--samples", "0"], "valid: an integer in [1,"),
        (["sweep", "--schemes", "modified-hybrid,foo"], "valid: customary-impedance"),
        (["sweep", "--kinds", "quake"], "valid: pose, push, freeze, delay"),
        (["sweep", "--executor", "mpi://x"], "valid: serial, process, dask://HOST:PORT"),
        *(
            (argv, "unknown robot 'r2d2'; valid: kr6r700sixx, puma560, puma560-paper, ur10e, ur5")
            for argv in (
                ["info", "--robot", "r2d2"],
                ["simulate", "--scheme", "modified-hybrid", "--robot", "r2d2"],
                ["sweep", "--robot", "r2d2"],
                ["faults", "--robot", "r2d2"],
            )
        ),
    ],
)
def test_usage_errors_are_one_line_with_choices(
    capsys: pytest.CaptureFixture[str], argv: list[str], needle: str
) -> None:
    assert needle in _one_line_error(capsys, argv)


def test_simulate_writes_figures_trace_and_metrics(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = [
        "simulate",
        "--scheme",
        "modified-admittance",
        "--duration",
        "0.6",
        "--out",
        str(tmp_path),
        "--json",
    ]
    assert main(argv) == 0
    metrics = json.loads(capsys.readouterr().out)
    folder = tmp_path / "modified-admittance"
    for name in ("circle.png", "force.png", "trace.npz", "metrics.json"):
        assert (folder / name).stat().st_size > 0
    assert json.loads((folder / "metrics.json").read_text()) == metrics
    for key in (
        "rms_radial_error_m", "rms_force_error_n", "peak_force_n", "time_to_contact_s",
        "contact_fraction", "diverged",
    ):  # fmt: skip
        assert key in metrics
    assert metrics["diverged"] is False and metrics["duration_s"] == pytest.approx(0.6)


@pytest.mark.parametrize("json_flag", [["--json"], []], ids=["json", "summary"])
def test_simulate_without_out_writes_no_file(
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    json_flag: list[str],
) -> None:
    monkeypatch.chdir(tmp_path)
    argv = ["simulate", "--scheme", "modified-hybrid", "--duration", "0.3", *json_flag]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert sorted(p.name for p in tmp_path.rglob("*")) == []
    if json_flag:
        metrics = json.loads(printed)
        assert "files" not in metrics and metrics["duration_s"] == pytest.approx(0.3)
    else:
        assert printed.startswith("modified-hybrid") and "under" not in printed


def test_simulate_with_fault_and_guard_reports_events(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("monitors.guard")
    argv = [
        "simulate", "--scheme", "modified-hybrid", "--duration", "1.0", "--out", str(tmp_path),
        "--json", "--guard", "--fault", "force_nan@0.5-0.6",
    ]  # fmt: skip
    assert main(argv) == 0
    m = json.loads(capsys.readouterr().out)
    assert m["faults"] == ["force_nan@0.5-0.6"]
    assert m["safe_state"] != "RUN"
    assert any(e["monitor_id"] == "finite_values" for e in m["events"])


def test_sweep_serial_tiny(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = [
        "sweep", "--samples", "1", "--executor", "serial", "--schemes", "modified-hybrid",
        "--kinds", "delay", "--out", str(tmp_path), "--json", "--no-progress",
    ]  # fmt: skip
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    cells = summary["delay"]["modified-hybrid"]
    assert [c["level"] for c in cells] == list(range(6))
    assert len((tmp_path / "sweep.jsonl").read_text().splitlines()) == 6
    assert (tmp_path / "convergence.png").stat().st_size > 0
