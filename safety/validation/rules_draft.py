"""Drafts: what a record still leaves for its author to complete.

A records folder written from a template (``forceguard init``) marks every value the author
must supply with :data:`TO_COMPLETE` and every such record ``status: draft``. A draft record's
placeholders are warnings that list what is still to do; a placeholder left in a record that is
no longer a draft is an error (it would be reviewed as if complete).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from safety.records import Status
from safety.store import RecordSet
from safety.validation.issue import Issue, Level, issue

#: The marker of a value the author must still supply.
TO_COMPLETE = "TO COMPLETE"


def _placeholders(value: Any, path: str) -> Iterator[str]:
    if isinstance(value, str):
        if TO_COMPLETE in value:
            yield path
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _placeholders(item, f"{path}.{key}" if path else str(key))
    elif isinstance(value, list | tuple):
        for i, item in enumerate(value):
            yield from _placeholders(item, f"{path}[{i}]")


def draft_fields(records: RecordSet) -> Iterator[Issue]:
    """Placeholders: a warning per draft record (naming its fields), an error otherwise."""
    for record in records:
        fields = list(_placeholders(record.model_dump(mode="json"), ""))
        draft = record.status is Status.DRAFT
        if draft and fields:
            yield issue(
                records,
                record.uid,
                fields[0],
                f"draft: still to complete {', '.join(fields)}; then set status: proposed",
                Level.WARNING,
                "draft",
            )
        elif fields:
            yield issue(
                records,
                record.uid,
                fields[0],
                f"status {record.status.value!r} but {', '.join(fields)} still say "
                f"{TO_COMPLETE!r}: complete them or set status: draft",
                Level.ERROR,
                "draft",
            )
    analysis = records.analysis
    if analysis is not None:
        fields = list(_placeholders(analysis.model_dump(mode="json"), ""))
        if fields:
            yield Issue(
                "analysis.yaml",
                "",
                fields[0],
                f"still to complete {', '.join(fields)}",
                Level.WARNING,
                "draft",
            )


__all__ = ["TO_COMPLETE", "draft_fields"]
