"""``forceguard init``: a new cell's records validate and report, from a temporary folder.

The whole quick-start path (init, edit one hazard, stamp, validate, trace, report) runs as the
tested snippet of ``docs/getting-started.md``; here the records themselves are checked.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from safety import store
from safety.cli import main
from sim.init_content import HAZARDS
from sim.monitor_set import monitor_set
from sim.workspace import arm


def test_init_then_validate_and_report(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("FORCEGUARD_HAZARDS", raising=False)
    assert main(["init", "cell", "--robot", "puma560", "--task", "paper-circle"]) == 0
    capsys.readouterr()

    assert main(["hazards", "validate", "--hazards", "cell"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"records in cell \(--hazards\): 0 error\(s\), [1-9]\d* warning\(s\)", out)
    drafts = set(re.findall(r"\[([A-Z]+-\d+)\] .*: warning: draft: .*\(draft\)", out))
    assert {f"HZ-{i:03d}" for i in range(1, len(HAZARDS) + 1)} <= drafts
    assert "FMEA-001" in drafts and "HS-001" in drafts

    checks = (tmp_path / "cell" / "tests" / "test_cell_checks.py").read_text(encoding="utf-8")
    for i, hazard in enumerate(HAZARDS, start=1):
        assert (f'@pytest.mark.hazard("HZ-{i:03d}")' in checks) == bool(hazard.check)
    compile(checks, "test_cell_checks.py", "exec")

    assert main(["report", "--hazards", "cell", "--out", "report"]) == 0
    html = (tmp_path / "report" / "safety-report.html").read_text(encoding="utf-8")
    assert "HZ-001" in html and "puma560" in html


def test_the_new_records_state_the_limits_the_monitors_enforce_on_the_arm(tmp_path: Path) -> None:
    assert main(["init", str(tmp_path / "cell"), "--robot", "kr6r700sixx"]) == 0
    robot = arm("kr6r700sixx")
    mine, own = monitor_set(robot, tmp_path / "cell"), monitor_set(robot)
    assert mine.limits["joint_speed"]["max_speed"] == tuple(float(v) for v in robot.limits.velocity)
    for monitor_id, fields in own.limits.items():  # the same monitors, the same values
        for name, value in fields.items():
            assert mine.limits[monitor_id][name] == pytest.approx(value, rel=1e-12), name
    analysis = store.load(tmp_path / "cell").analysis
    assert analysis is not None and "kr6r700sixx" in analysis.system


def test_init_refuses_a_folder_in_use_and_an_unknown_task(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "used").mkdir()
    (tmp_path / "used" / "notes.txt").write_text("mine")
    assert main(["init", str(tmp_path / "used")]) == 2
    assert "exists and is not empty" in capsys.readouterr().err
    assert main(["init", str(tmp_path / "new"), "--task", "paper-sqare"]) == 2
    err = capsys.readouterr().err
    assert "--task='paper-sqare'" in err and "cylinder-line, paper-circle, polish-raster" in err


def test_init_takes_any_built_in_task(tmp_path: Path) -> None:
    folder = tmp_path / "cell"
    assert main(["init", str(folder), "--robot", "ur5e", "--task", "cylinder-line"]) == 0
    analysis = store.load(folder).analysis
    assert analysis is not None and "cylinder-line" in analysis.title
