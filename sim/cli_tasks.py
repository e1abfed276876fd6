"""``forceguard tasks`` (the built-in tasks) and ``forceguard schema NAME`` (JSON Schemas).

``forceguard schema task`` prints the JSON Schema of a task file; ``forceguard schema KIND``
that of a record kind (``hazard``, ``hazop-entry``, ``safety-function``, … — ``forceguard
schema --list``), so that an editor validates the files as a user types.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from safety.cli import UsageError


def _record_kinds() -> dict[str, Any]:
    """Schema name → model class: ``task``, the record kinds, the folder and analysis files."""
    import re

    from safety.records import RECORD_TYPES, Analysis, DocumentSettings
    from sim.tasks.spec import TaskSpec

    kinds: dict[str, Any] = {"task": TaskSpec}
    for cls in RECORD_TYPES.values():
        kinds[re.sub(r"(?<!^)(?=[A-Z])", "-", cls.__name__).lower()] = cls
    kinds["analysis"] = Analysis
    kinds["document"] = DocumentSettings
    return dict(sorted(kinds.items()))


def schema_names() -> tuple[str, ...]:
    """The names ``forceguard schema`` accepts."""
    return tuple(_record_kinds())


def schema(name: str) -> dict[str, Any]:
    """The JSON Schema of ``name`` (:func:`schema_names`).

    Raises:
        UsageError: On an unknown name, listing the valid ones.
    """
    kinds = _record_kinds()
    if name not in kinds:
        raise UsageError(f"unknown schema {name!r}; valid: {', '.join(kinds)}")
    out: dict[str, Any] = kinds[name].model_json_schema()
    return out


def _handle_schema(args: argparse.Namespace) -> int:
    if args.list or args.name is None:
        print("\n".join(schema_names()))
        return 0
    print(json.dumps(schema(args.name), indent=2, sort_keys=True))
    return 0


def _handle_tasks(args: argparse.Namespace) -> int:
    from sim.tasks import load_task, task_names

    rows = []
    for name in task_names():
        spec = load_task(name).spec
        rows.append(
            {
                "name": name,
                "description": spec.description,
                "surface": spec.surface.kind,
                "path": spec.path.kind,
                "orientation": spec.orientation.kind,
                "force": spec.force.kind,
                "friction": spec.surface.friction,
            }
        )
    if args.json:
        print(json.dumps(rows, indent=2, sort_keys=True))
        return 0
    for r in rows:
        print(f"{r['name']:<16} {r['surface']:<9} {r['path']:<10} {r['description']}")
    return 0


def register(subparsers: Any) -> None:
    """Add ``tasks`` and ``schema`` to the ``forceguard`` command line."""
    p = subparsers.add_parser(
        "tasks",
        help="list the built-in tasks (`simulate --task NAME`)",
        description="List the built-in tasks: name, surface, path and description.",
    )
    p.add_argument("--json", action="store_true", help="print them as JSON")
    p.set_defaults(func=_handle_tasks)
    s = subparsers.add_parser(
        "schema",
        help="print the JSON Schema of a task file or a record kind",
        description="Print the JSON Schema of a task file (task) or of a record kind.",
    )
    s.add_argument("name", nargs="?", metavar="NAME", help="task, hazard, … (see --list)")
    s.add_argument("--list", action="store_true", help="list the schema names")
    s.set_defaults(func=_handle_schema)


__all__ = ["register", "schema", "schema_names"]
