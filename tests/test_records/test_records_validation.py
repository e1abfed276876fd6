"""Validation rules: the minimal corpus is clean, each invalid case fails with its own message."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from safety.store import default_hazards_dir, load
from safety.validation import RULES, Level, has_errors, validate, validate_path

HERE = Path(__file__).parent
MINIMAL = HERE / "minimal"
INVALID = HERE / "invalid"

# case folder -> (rule id, message fragment, level, reported file)
EXPECTED: dict[str, tuple[str, str, Level, str]] = {
    "schema-yaml-bool": (
        "schema",
        "Input should be a valid string",
        Level.ERROR,
        "hazard-log/HZ-002.yaml",
    ),
    "schema-extra-field": (
        "schema",
        "unknown field (not allowed here)",
        Level.ERROR,
        "hazard-log/HZ-002.yaml",
    ),
    "schema-version": (
        "schema-version",
        "unsupported schema_version '2'",
        Level.ERROR,
        "hazard-log/HZ-002.yaml",
    ),
    "schema-gate-arity": ("schema", "at most 1 item", Level.ERROR, "fault-trees/FT-002.yaml"),
    "schema-basic-event": (
        "schema",
        "either probability or failure_rate",
        Level.ERROR,
        "fault-trees/FT-002.yaml",
    ),
    "yaml-malformed": ("yaml", "not valid YAML", Level.ERROR, "hazard-log/HZ-002.yaml"),
    "yaml-duplicate-key": (
        "yaml",
        "found duplicate key 'title'",
        Level.ERROR,
        "hazard-log/HZ-002.yaml",
    ),
    "filename": (
        "filename",
        "uid 'HZ-004' must equal the file name 'HZ-003'",
        Level.ERROR,
        "hazard-log/HZ-003.yaml",
    ),
    "duplicate-uid": (
        "duplicate-uid",
        "duplicate uid: also defined in requirements/SR-001.yaml",
        Level.ERROR,
        "requirements/extra/SR-001.yaml",
    ),
    "folder": (
        "folder",
        "a hazard does not belong in folder 'requirements'",
        Level.ERROR,
        "requirements/HZ-002.yaml",
    ),
    "dangling-link": (
        "dangling-link",
        "dangling link to HZ-099",
        Level.ERROR,
        "requirements/SR-002.yaml",
    ),
    "link-kind": (
        "link-kind",
        "is a safety_function; hazards must point at hazard",
        Level.ERROR,
        "requirements/SR-002.yaml",
    ),
    "suspect-link": (
        "suspect-link",
        "suspect link to HZ-001",
        Level.ERROR,
        "requirements/SR-001.yaml",
    ),
    "retirement": (
        "retirement",
        "inactive record without retired_reason",
        Level.ERROR,
        "hazard-log/HZ-002.yaml",
    ),
    "hazard-mitigation": (
        "hazard-mitigation",
        "hazard without mitigation: no active safety requirement",
        Level.ERROR,
        "hazard-log/HZ-002.yaml",
    ),
    "requirement-implemented": (
        "requirement-implemented",
        "requirement implemented by no active safety function",
        Level.ERROR,
        "requirements/SR-002.yaml",
    ),
    "function-monitor-missing": (
        "function-monitor",
        "safety function without monitor id",
        Level.ERROR,
        "functions/SF-CONTACT-FORCE.yaml",
    ),
    "function-monitor-unknown": (
        "function-monitor",
        "unknown monitor id 'force_guess'",
        Level.ERROR,
        "functions/SF-CONTACT-FORCE.yaml",
    ),
    "function-plr": (
        "function-integrity",
        "PLr c is below PLr d of HZ-001",
        Level.ERROR,
        "functions/SF-CONTACT-FORCE.yaml",
    ),
    "function-pfhd": (
        "function-integrity",
        "target PFHd 5e-06/h does not reach PL d",
        Level.ERROR,
        "functions/SF-CONTACT-FORCE.yaml",
    ),
    "hazard-verification": (
        "hazard-verification",
        "needs at least one fault kind",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "fault-kind": (
        "fault-kind",
        "unknown fault kind 'sensor_gremlin'",
        Level.ERROR,
        "fmea/FMEA-001.yaml",
    ),
    "fmea-severity": (
        "fmea-severity",
        "severity must not change through mitigation (8 → 5)",
        Level.ERROR,
        "fmea/FMEA-001.yaml",
    ),
    "hazop-coverage": (
        "hazop-coverage",
        "plate/position not examined against guideword 'less'",
        Level.ERROR,
        "hazop/HS-001.yaml",
    ),
    "hazop-undeclared": (
        "hazop-coverage",
        "lever/angle is not declared in study HS-001",
        Level.ERROR,
        "hazop/HAZOP-002.yaml",
    ),
    "tree-undefined": (
        "tree-undefined",
        "gate 'TOP' input 'BE-9' is not defined",
        Level.ERROR,
        "fault-trees/FT-002.yaml",
    ),
    "tree-cycle": (
        "tree-cycle",
        "gate 'G-1' is on a cycle",
        Level.ERROR,
        "fault-trees/FT-002.yaml",
    ),
    "tree-unreachable": (
        "tree-unreachable",
        "'UE-1' is not reachable from the top event 'TOP'",
        Level.ERROR,
        "fault-trees/FT-002.yaml",
    ),
    "tree-duplicate-id": (
        "tree-duplicate-id",
        "id 'BE-1' defined 2 times",
        Level.ERROR,
        "fault-trees/FT-002.yaml",
    ),
    "canonical": (
        "canonical",
        "file is not in canonical form",
        Level.WARNING,
        "hazard-log/HZ-001.yaml",
    ),
    "function-trace": (
        "function-trace",
        "lists HZ-002 but implements no requirement that links HZ-002",
        Level.WARNING,
        "functions/SF-WATCHDOG.yaml",
    ),
    "fmea-action": (
        "fmea-action",
        "action priority H (S=9, O=8, D=3) without actions",
        Level.WARNING,
        "fmea/FMEA-001.yaml",
    ),
    "record-review": (
        "record-review",
        "status 'approved' needs a review with reviewer and date",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "unstamped-link": (
        "unstamped-link",
        "unstamped link to HZ-001: not yet reviewed",
        Level.WARNING,
        "requirements/SR-001.yaml",
    ),
    "action-owner": (
        "action-owner",
        "open actions without action_owner and action_due",
        Level.ERROR,
        "fmea/FMEA-001.yaml",
    ),
    "fmea-revised-open": (
        "fmea-revised",
        "revised ratings credit actions that are 'open'",
        Level.ERROR,
        "fmea/FMEA-001.yaml",
    ),
    "fmea-done-evidence": (
        "fmea-revised",
        "action_status 'done' without action_evidence",
        Level.ERROR,
        "fmea/FMEA-001.yaml",
    ),
    "risk-after": (
        "risk-after",
        "risk after lowers PLr d to c: the PLr comes from the unmitigated risk graph",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "risk-frequency": (
        "risk-frequency",
        "F justified by failure probability",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "risk-frequency-exposure": (
        "risk-frequency",
        "F2 disagrees with exposure task 'plate_reach' (1/h x 60 s = 0.0167 of the time → F1)",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "risk-severity": (
        "risk-severity",
        "S1 claimed without severity_evidence",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "detection-budget": (
        "detection-budget",
        "wall_moved: detected after 0.25 s, beyond its budget 0.2 s (process safety time 0.3 s",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "risk-lowered": (
        "risk-lowered",
        "lowered: true without a lowering_justification",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
    "chain-analysis": (
        "chain-analysis",
        "chain analysis for HZ-007, which SR-001 does not link",
        Level.ERROR,
        "requirements/SR-001.yaml",
    ),
    "tree-data-source": (
        "tree-data-source",
        "event 'BE-2' gives a number without data_source",
        Level.ERROR,
        "fault-trees/FT-001.yaml",
    ),
    "tree-target-rate": (
        "tree-target-rate",
        "event 'BE-2' takes SF-CONTACT-FORCE's target PFHd (5e-07/h) as its failure rate",
        Level.ERROR,
        "fault-trees/FT-001.yaml",
    ),
    "tree-systematic": (
        "tree-systematic",
        "event 'BE-1' gives FMEA-001, a systematic fault, a random probability or rate",
        Level.ERROR,
        "fault-trees/FT-001.yaml",
    ),
    "tree-dc-split": (
        "tree-dc-split",
        "event 'BE-1': failure_rate 1e-06 is not λD·(1 − DC) = 2e-07/h",
        Level.ERROR,
        "fault-trees/FT-001.yaml",
    ),
    "tree-ccf": (
        "tree-ccf",
        "AND gate 'TOP' combines events of channel 'plc' without a common-cause (β) event",
        Level.ERROR,
        "fault-trees/FT-001.yaml",
    ),
    "retired-link": (
        "retired-link",
        "active record links to retired HZ-002",
        Level.WARNING,
        "fmea/FMEA-002.yaml",
    ),
    "draft-placeholder": (
        "draft",
        "harm still say 'TO COMPLETE': complete them or set status: draft",
        Level.ERROR,
        "hazard-log/HZ-001.yaml",
    ),
}


def test_minimal_corpus_is_clean() -> None:
    assert validate_path(MINIMAL) == []


def test_every_case_folder_has_an_expectation() -> None:
    assert sorted(p.name for p in INVALID.iterdir()) == sorted(EXPECTED)


def test_every_rule_function_is_exercised_by_a_case(tmp_path: Path) -> None:
    hit: set[str] = set()
    for case, (rule_id, fragment, _, _) in EXPECTED.items():
        root = tmp_path / case
        shutil.copytree(MINIMAL, root)
        shutil.copytree(INVALID / case, root, dirs_exist_ok=True)
        records = load(root, strict=False)
        for rule in RULES:
            if any(i.rule == rule_id and fragment in i.message for i in rule(records)):
                hit.add(rule.__name__)
    assert hit == {rule.__name__ for rule in RULES}


@pytest.mark.parametrize("case", sorted(EXPECTED))
def test_invalid_case_fails_with_its_message(case: str, tmp_path: Path) -> None:
    rule, fragment, level, file = EXPECTED[case]
    root = tmp_path / "records"
    shutil.copytree(MINIMAL, root)
    shutil.copytree(INVALID / case, root, dirs_exist_ok=True)
    issues = validate(load(root, strict=False))
    matching = [i for i in issues if i.rule == rule and fragment in i.message]
    assert matching, f"{case}: expected {rule!r} with {fragment!r}; got {[str(i) for i in issues]}"
    assert {i.level for i in matching} == {level}
    assert file in {i.file for i in matching}
    assert has_errors(issues) == (level is Level.ERROR)


def test_repository_hazards_validate_without_errors_or_warnings() -> None:
    issues = validate(load(default_hazards_dir(), strict=False))
    assert [str(i) for i in issues] == []


def test_issue_text_names_file_uid_field_and_rule(tmp_path: Path) -> None:
    root = tmp_path / "records"
    shutil.copytree(MINIMAL, root)
    shutil.copytree(INVALID / "fault-kind", root, dirs_exist_ok=True)
    lines = [str(i) for i in validate(load(root, strict=False))]
    assert (
        "fmea/FMEA-001.yaml [FMEA-001] faults: error: unknown fault kind 'sensor_gremlin'"
        in lines[0]
    )
    assert lines[0].endswith("(fault-kind)")
