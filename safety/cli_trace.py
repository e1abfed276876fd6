"""``forceguard trace``: run the hazard-trace checks, write the evidence, print the matrix.

Exit status: 0 when every active hazard is traced, every check passes (and, with
``--mutate``, every check fails on its promise with its mitigation off) and no link is
suspect; 1 when a trace rule is broken (each finding is printed); 2 when the run itself
could not be made (bad arguments, unreadable records, pytest breaking down).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import re
from pathlib import Path
from typing import Any

from safety.cli import UsageError
from safety.errors import SafetyError
from safety.folder import add_hazards_argument, resolve_hazards

DEFAULT_EVIDENCE = Path("out") / "evidence" / "trace-junit.xml"
"""Where the evidence goes by default (relative to ``--root``); never under ``hazards/``."""


def register(subparsers: Any) -> None:
    """Add the ``trace`` sub-command."""
    parser = subparsers.add_parser(
        "trace",
        help="run the hazard-trace tests and print the traceability matrix",
        description=(
            "Run every pytest test marked @pytest.mark.hazard/requirement (hypothesis profile "
            "'thorough'), write the JUnit evidence, and print hazard → requirement@revision → "
            "safety function → monitor → tests → result. Exits 1 on an untraced hazard, a "
            "failing or vacuous check, an orphan test, an outdated requirement revision or a "
            "suspect link."
        ),
    )
    parser.add_argument(
        "--mutate",
        action="store_true",
        help="also run every check with its monitor removed; a check still passing is vacuous",
    )
    parser.add_argument("--json", action="store_true", help="print the matrix as JSON")
    parser.add_argument(
        "--junit",
        type=Path,
        default=None,
        metavar="FILE",
        help=f"evidence file to write (default: ROOT/{DEFAULT_EVIDENCE})",
    )
    parser.add_argument(
        "--root",
        type=Path,
        default=None,
        help="working tree to run in (default: . when it holds tests/, else the source tree)",
    )
    add_hazards_argument(parser)
    parser.add_argument(
        "--tests",
        action="append",
        default=None,
        metavar="PATH",
        help="test path to search for checks, relative to ROOT (repeatable; default: tests)",
    )
    parser.add_argument(
        "--profile",
        default=None,
        help="hypothesis profile for the checks (default: $FORCEGUARD_TRACE_PROFILE or thorough)",
    )
    parser.set_defaults(func=run)


_PROFILE = re.compile(r"register_profile\(\s*[\"']([\w.-]+)[\"']")
#: Profiles hypothesis itself registers.
BUILTIN_PROFILES = ("ci", "default")


def known_profiles(root: Path, tests: tuple[str, ...]) -> tuple[str, ...]:
    """The hypothesis profiles the checks can load.

    Hypothesis' own, and those registered in a ``conftest.py`` of ``root`` or of the test paths.
    """
    names = set(BUILTIN_PROFILES)
    folders = {root, *(root / t for t in tests)}
    for folder in folders:
        for conftest in (folder / "conftest.py", *folder.glob("*/conftest.py")):
            with contextlib.suppress(OSError, UnicodeDecodeError):
                names.update(_PROFILE.findall(conftest.read_text(encoding="utf-8")))
    return tuple(sorted(names))


def run(args: argparse.Namespace) -> int:
    """Handle ``forceguard trace``."""
    from safety.trace import (
        TraceRunConfig,
        build_matrix,
        load_view,
        render_text,
        run_trace,
    )
    from safety.trace.runner import default_profile, default_root

    root: Path = (args.root or default_root()).resolve()
    if not root.is_dir():
        raise UsageError(f"--root {args.root}: not a directory")
    # a relative test path is under --root; one found only from the working directory is that
    tests = tuple(
        str(Path(t).resolve()) if not (root / t).exists() and Path(t).exists() else t
        for t in (args.tests or ("tests",))
    )
    profile = args.profile or default_profile()
    valid = known_profiles(root, tests)
    registers = set(valid) - set(BUILTIN_PROFILES)  # checks that register none pick none
    if registers and profile not in valid:
        raise UsageError(
            f"unknown hypothesis profile {profile!r}; valid: {', '.join(valid)} "
            f"(hypothesis' own and those registered in the conftest.py files under {root})"
        )
    try:
        folder = resolve_hazards(args.hazards)
        hazards = folder.require().resolve()
        evidence_path = args.junit.resolve() if args.junit else root / DEFAULT_EVIDENCE
        if hazards in evidence_path.parents:
            raise UsageError(
                f"--junit {evidence_path}: evidence never goes into the records directory {folder}"
            )
        view = load_view(hazards)
        config = TraceRunConfig(
            root=root,
            tests=tests,
            hazards_dir=hazards,
            profile=profile,
            mutate=bool(args.mutate),
        )
        result = run_trace(config, evidence_path)
        matrix = build_matrix(view, result.evidence)
    except UsageError:
        raise
    except SafetyError as exc:
        raise UsageError(str(exc)) from exc
    if args.json:
        data = matrix.to_json() | {
            "evidence": str(evidence_path),
            "records": str(hazards),
            "seconds": {"normal": result.seconds_normal, "mutated": result.seconds_mutated},
        }
        print(json.dumps(data, indent=2, sort_keys=True))
    else:
        print(render_text(matrix))
        print(f"records: {folder}")
        print(
            f"evidence: {evidence_path} (checks {result.seconds_normal:.1f} s"
            + (f", mutants {result.seconds_mutated:.1f} s)" if args.mutate else ")")
        )
    return 0 if matrix.ok else 1


__all__ = ["DEFAULT_EVIDENCE", "register", "run"]
