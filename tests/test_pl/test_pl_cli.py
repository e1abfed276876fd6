"""``forceguard pl``: a verdict per function, exit 1 on a miss, 2 on refused input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from pl_corpus import (
    CorpusFactory,
    campaign_data,
    component,
    part,
    passing_parts,
    subsystem,
)

from safety.cli import main
from safety.store import default_hazards_dir, load


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(["pl", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_forceguard_records_miss_their_plr(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys)
    assert code == 1
    for uid in ("SRP-CONTACT-FORCE-1CH", "SRP-CONTACT-FORCE-2CH", "SRP-WATCHDOG-1CH"):
        block = out.split(f"\n  {uid}  ", 1)[1]
        assert "vs PLr" in block.split("\n  SRP-", 1)[0]
    assert "single channel (implemented)" in out
    assert "two channel (design, not implemented)" in out
    functions = load(default_hazards_dir()).safety_functions
    for function in functions:
        assert f"FAIL {function.uid}: PLr {function.plr.value}; as implemented" in out
    n = len(functions)
    assert f"{n} of {n} safety function(s) miss their PLr as implemented" in out


def test_a_passing_architecture_exits_0(
    corpus: CorpusFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = run(capsys, "--hazards", str(corpus(passing_parts())))
    assert code == 0, out
    assert "PL d vs PLr d: PASS" in out
    assert "PASS SF-CONTACT-FORCE: PLr d; as implemented SRP-CONTACT-FORCE-2CH PL d (pass)" in out
    assert "every safety function meets its PLr as implemented" in out


def test_json_names_each_verdict(corpus: CorpusFactory, capsys: pytest.CaptureFixture[str]) -> None:
    files = passing_parts()
    files["CMP-WEAK"] = component("CMP-WEAK", mttfd_years=5.0)
    files["SRP-CONTACT-FORCE-1CH"] = part(
        "SRP-CONTACT-FORCE-1CH",
        [subsystem("logic", "B", [["CMP-WEAK"]])],
        architecture="single_channel",
    )
    code, out, _ = run(capsys, "--hazards", str(corpus(files)), "--json")
    data = json.loads(out)
    verdicts = {f["part"]: (f["verdict"], f["pl"]) for f in data["functions"]}
    assert verdicts == {
        "SRP-CONTACT-FORCE-1CH": ("fail", "a"),
        "SRP-CONTACT-FORCE-2CH": ("pass", "d"),
    }
    assert code == 1
    weak = next(f for f in data["functions"] if f["part"] == "SRP-CONTACT-FORCE-1CH")
    assert weak["subsystems"][0]["pfhd"] == 2.43e-5  # category B, MTTFd 5 y read at row 4.7 y
    assert "too high" in weak["gap"]


def test_category_requirements_are_checked(
    corpus: CorpusFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    files = passing_parts()
    sub = subsystem("input", "3", [["CMP-GOOD"], ["CMP-GOOD"]], ccf=[])
    files["SRP-CONTACT-FORCE-2CH"]["subsystems"][0] = sub
    code, out, _ = run(capsys, "--hazards", str(corpus(files)))
    assert code == 1
    assert "CCF score 0 < 65 required for category 3" in out


def _campaign(tmp_path: Path, **changes: object) -> Path:
    data = campaign_data(wall_moved=(200, 0, 0))
    data.update(changes)
    path = tmp_path / "campaign.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_measured_dc_is_shown_beside_the_estimate(
    corpus: CorpusFactory, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    records = corpus(passing_parts())
    campaign = _campaign(tmp_path)
    code, out, _ = run(
        capsys, "--hazards", str(records), "--campaign", str(campaign), "--commit", "abcdef1"
    )
    assert "DCavg estimated 90.0 % / measured 98.2 %" in out  # 0.025^(1/200) = 0.9817
    assert code == 0


@pytest.mark.parametrize(
    ("changes", "field"), [({"commit": "1234567"}, "'commit'"), ({"robot": "ur5e"}, "'robot'")]
)
def test_a_campaign_of_another_commit_or_robot_is_refused(
    corpus: CorpusFactory,
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    changes: dict[str, str],
    field: str,
) -> None:
    campaign = _campaign(tmp_path, **changes)
    code, _, err = run(
        capsys,
        "--hazards",
        str(corpus(passing_parts())),
        "--campaign",
        str(campaign),
        "--commit",
        "abcdef1",
    )
    assert code == 2
    assert str(campaign) in err and field in err


def test_an_old_campaign_is_warned_about(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    campaign = _campaign(tmp_path, created="2000-01-01T00:00:00+00:00")
    code, out, _ = run(
        capsys,
        "--hazards",
        str(default_hazards_dir()),
        "--campaign",
        str(campaign),
        "--commit",
        "abcdef1",
    )
    assert code == 1
    assert out.startswith("warning: ") and "older than the records" in out.splitlines()[0]


def test_a_measured_dc_above_99_9_percent_counts_as_99_9(
    corpus: CorpusFactory, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    data = campaign_data(wall_moved=(20_000, 0, 0))  # lower bound 0.025^(1/20000) = 0.99982
    path = tmp_path / "campaign.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    records = str(corpus(passing_parts()))
    args = ("--hazards", records, "--campaign", str(path), "--commit", "abcdef1", "--json")
    code, out, _ = run(capsys, *args)
    measure = json.loads(out)["functions"][0]["subsystems"][0]["diagnostics"][0]
    assert measure["used"] == 0.999
    assert "counted as 0.999" in measure["notes"][0]
    assert code == 0


def test_unknown_fault_kinds_and_monitors_are_refused(
    corpus: CorpusFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    files = passing_parts()
    measured = files["SRP-CONTACT-FORCE-2CH"]["subsystems"][1]["diagnostics"][0]["measured"]
    measured["fault_kinds"] = ["gremlins"]
    measured["monitors"] = ["hope"]
    code, _, err = run(capsys, "--hazards", str(corpus(files)))
    assert code == 2
    where = "safety-parts/SRP-CONTACT-FORCE-2CH.yaml [SRP-CONTACT-FORCE-2CH] "
    assert f"{where}subsystems.1.diagnostics.0.measured.fault_kinds" in err
    assert "unknown fault kind 'gremlins'" in err
    assert f"{where}subsystems.1.diagnostics.0.measured.monitors" in err
    assert "unknown monitor 'hope'" in err


def test_a_function_without_parts_is_not_verified(
    corpus: CorpusFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    files = passing_parts()
    files["SRP-CONTACT-FORCE-2CH"]["implemented"] = False
    code, out, _ = run(capsys, "--hazards", str(corpus(files)))
    assert code == 1
    assert "FAIL SF-CONTACT-FORCE: PLr d; no implemented safety-related parts" in out
