"""Validation: pure rules over a :class:`~safety.store.RecordSet`, each yielding every issue."""

from __future__ import annotations

from pathlib import Path

from safety.store import RecordSet, load
from safety.validation.issue import Issue, Level, Rule, issue
from safety.validation.rules_analysis import fault_tree_structure, hazop_coverage
from safety.validation.rules_draft import draft_fields
from safety.validation.rules_files import canonical_form, load_problems, retirement
from safety.validation.rules_fta import (
    tree_common_cause,
    tree_data_sources,
    tree_dc_split,
    tree_systematic,
    tree_target_rates,
)
from safety.validation.rules_lifecycle import action_ownership, fmea_revision, record_review
from safety.validation.rules_links import (
    dangling_links,
    link_kinds,
    links_to_retired,
    suspect_links,
    unstamped_links,
)
from safety.validation.rules_risk import (
    detection_budgets,
    risk_after,
    risk_frequency,
    risk_lowering,
    risk_severity,
)
from safety.validation.rules_safety import (
    chain_analysis,
    fault_kinds,
    fmea_ratings,
    function_integrity,
    function_monitor,
    function_trace,
    hazard_mitigation,
    hazard_verification,
    requirement_implemented,
)

RULES: tuple[Rule, ...] = (
    load_problems,
    canonical_form,
    retirement,
    dangling_links,
    link_kinds,
    suspect_links,
    unstamped_links,
    links_to_retired,
    record_review,
    draft_fields,
    hazard_mitigation,
    risk_after,
    risk_frequency,
    risk_severity,
    risk_lowering,
    detection_budgets,
    requirement_implemented,
    chain_analysis,
    function_monitor,
    function_integrity,
    function_trace,
    hazard_verification,
    fault_kinds,
    fmea_ratings,
    fmea_revision,
    action_ownership,
    hazop_coverage,
    fault_tree_structure,
    tree_data_sources,
    tree_target_rates,
    tree_systematic,
    tree_dc_split,
    tree_common_cause,
)
"""Every rule, in reporting order."""


def validate(records: RecordSet, rules: tuple[Rule, ...] = RULES) -> list[Issue]:
    """All issues the rules find, in rule order then as each rule yields them."""
    return [found for rule in rules for found in rule(records)]


def validate_path(path: str | Path | None = None) -> list[Issue]:
    """Load the records under ``path`` leniently and validate them (default: the repo's)."""
    return validate(load(path, strict=False))


def has_errors(issues: list[Issue]) -> bool:
    """Whether any issue is an error."""
    return any(i.level is Level.ERROR for i in issues)


__all__ = [
    "RULES",
    "Issue",
    "Level",
    "Rule",
    "has_errors",
    "issue",
    "validate",
    "validate_path",
]
