"""``forceguard pl``: verify the Performance Level of every safety function (ISO 13849-1).

Prints, per safety function and architecture: the category, the MTTFd of each channel (band),
DCavg (band; estimated beside measured), the CCF points, the PFHd and the PL achieved against
the PLr, and a verdict. Exit status: 0 when every safety function's implemented architecture
meets its PLr and target PFHd; 1 when one misses it; 2 when the records or the campaign file
cannot be used (each message names the file, uid and field).
"""

from __future__ import annotations

import argparse
import json
import sys
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from safety.errors import SafetyError

DEFAULT_ROBOT = "puma560"


def register(subparsers: Any) -> None:
    """Add the ``pl`` sub-command."""
    parser = subparsers.add_parser(
        "pl",
        help="verify each safety function's PL (ISO 13849-1) against its PLr",
        description=(
            "Compute each safety function's PFHd and PL achieved from its safety-related parts "
            "(category, MTTFd, DCavg, CCF; Annex K), compare with its PLr and target PFHd, and "
            "exit 1 when one misses it. --campaign adds the DC measured by a fault campaign."
        ),
    )
    parser.add_argument("--hazards", type=Path, default=None, metavar="DIR", help="records")
    parser.add_argument(
        "--campaign",
        type=Path,
        action="append",
        default=None,
        metavar="FILE",
        help="campaign.json evidence; give it twice for a single- and a two-channel campaign "
        "(each part's measured DC comes from the campaign of its architecture)",
    )
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument(
        "--robot",
        default=DEFAULT_ROBOT,
        help=f"the arm the records assess; a campaign of another is refused ({DEFAULT_ROBOT})",
    )
    parser.add_argument(
        "--commit",
        default=None,
        help="the records' commit (default: git HEAD of the records' tree)",
    )
    parser.set_defaults(func=run)


def _git(directory: Path, *args: str) -> str | None:
    """Git's output in ``directory``; ``None`` when git fails (not a work tree, no git)."""
    from safety.store.sources import _git as run_git

    try:
        return run_git(directory, *args).decode("utf-8", "replace").strip() or None
    except SafetyError:
        return None


def records_commit(directory: Path) -> str | None:
    """The git commit the records directory is at, ``None`` outside a git tree."""
    return _git(directory, "rev-parse", "HEAD")


def records_modified(directory: Path) -> datetime | None:
    """When the records last changed: uncommitted edits' mtime, else the last commit's time."""
    changed = _git(directory, "status", "--porcelain", "--", ".")
    if changed:
        times = [p.stat().st_mtime for p in directory.rglob("*.yaml")]
        return datetime.fromtimestamp(max(times), UTC) if times else None
    stamp = _git(directory, "log", "-1", "--format=%cI", "--", ".")
    return datetime.fromisoformat(stamp) if stamp else None


def run(args: argparse.Namespace) -> int:
    """Handle ``forceguard pl``."""
    from safety.pl.campaign import check_campaign, read_campaign
    from safety.pl.render import render_text, to_json
    from safety.pl.rules import safety_part_references
    from safety.pl.verify import function_verdicts, verify
    from safety.store import load
    from safety.store.sources import default_hazards_dir
    from safety.validation import Level

    hazards: Path = (args.hazards or default_hazards_dir()).resolve()
    warnings: list[str] = []
    try:
        records = load(hazards)
        campaigns = []
        for path in args.campaign or ():
            campaign = read_campaign(path)
            warnings += check_campaign(
                campaign,
                str(path),
                commit=args.commit or records_commit(hazards),
                robot=args.robot,
                records_modified=records_modified(hazards),
            )
            campaigns.append(campaign)
        results = verify(records, campaigns)
    except (SafetyError, LookupError) as exc:
        print(f"forceguard pl: {exc}", file=sys.stderr)
        return 2
    issues = list(safety_part_references(records))
    for found in issues:
        print(f"forceguard pl: {found}", file=sys.stderr)
    if any(i.level is Level.ERROR for i in issues):
        return 2
    verdicts = function_verdicts(records, results)
    failed = [v for v in verdicts if not v.passed]
    if args.json:
        data = to_json(results, warnings) | {
            "verdicts": [v._asdict() for v in verdicts],
            "ok": not failed,
        }
        print(json.dumps(data, indent=2, sort_keys=True))
    else:
        print(render_text(results, warnings))
        for v in verdicts:
            print(f"{'PASS' if v.passed else 'FAIL'} {v.function}: {v.summary}")
        print(
            f"{len(failed)} of {len(verdicts)} safety function(s) miss their PLr as implemented"
            if failed
            else "every safety function meets its PLr as implemented"
        )
    return 1 if failed else 0


__all__ = ["register", "run"]
