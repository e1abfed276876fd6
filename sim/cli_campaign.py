"""``forceguard campaign``: every fault kind × seeds guarded, summarised as ``campaign.json``.

Writes ``OUT/meta.json``, ``OUT/runs.jsonl`` (one record per run, as soon as it finishes) and,
when every run is done, ``OUT/campaign.json`` — the evidence ``forceguard pl --campaign`` reads
(see :mod:`sim.evidence`). ``--resume`` continues an interrupted campaign in OUT and skips the
runs already done; options not given take the campaign's own values. ``--executor`` is
``serial``, ``process`` (default; ``--workers`` local processes) or ``dask://HOST:PORT``.
Importing this module is cheap.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from safety.errors import SafetyError
from safety.folder import SOURCE_OWN, add_hazards_argument, hazards_of

DEFAULT_SEEDS = 20
#: ``--channels`` → the campaign's architecture.
ARCHITECTURE_OF = {1: "single_channel", 2: "two_channel"}
MAX_SEEDS = 10_000


def _progress(enabled: bool) -> Any:
    from sim.cli_sweep import Progress

    bar: list[Progress] = []

    def show(done: int, total: int) -> None:
        if not bar:
            bar.append(Progress(total, enabled, "campaign", "runs"))
        bar[0](done)

    return show


def _table(data: dict[str, Any]) -> str:
    lines = [
        f"{'fault kind':<18} {'runs':>4} {'in time':>7} {'late':>4} {'missed':>6} "
        f"{'LB ' + format(data['confidence'], '.0%'):>7} {'max latency':>11}  monitors"
    ]
    for kind, r in data["fault_kinds"].items():
        lat = r.get("latency")
        worst = f"{lat['max_s']:.3f} s" if lat else "-"
        monitors = ", ".join(f"{m} {n}" for m, n in r["monitors"].items()) or "-"
        lines.append(
            f"{kind:<18} {r['injected']:>4} {r['detected_in_time']:>7} {r['detected_late']:>4} "
            f"{r['missed']:>6} {r['lower_bound']:>7.3f} {worst:>11}  {monitors}"
        )
    return "\n".join(lines)


def handle(args: argparse.Namespace) -> int:
    """Run the sub-command; returns the exit code (2 on a usage error)."""
    from sim.cli_sweep import UsageError, make_executor, positive_int
    from sim.evidence import (
        CONFIDENCE,
        META,
        ROBOTS,
        TASKS,
        EvidenceError,
        git_commit,
        git_dirty,
        read_meta,
        run_evidence,
    )
    from sim.faults.scenarios import SCENARIOS

    out = Path(args.out)
    closer = None
    interrupted = False
    try:
        stored = read_meta(out / META) if args.resume else {}
        seeds: list[int] = (
            list(range(positive_int(args.seeds, "--seeds", MAX_SEEDS)))
            if args.seeds is not None
            else stored.get("seeds", list(range(DEFAULT_SEEDS)))
        )
        if args.kinds is not None:
            kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
        else:
            kinds = stored.get("kinds", list(SCENARIOS))
        workers = positive_int(args.workers, "--workers", 256)
        commit = args.commit or git_commit()
        if args.commit is None and git_dirty():
            print(
                f"forceguard campaign: warning: the work tree has uncommitted changes; "
                f"campaign.json names commit {commit}",
                file=sys.stderr,
            )
        folder = hazards_of(args)
        hazards = None if folder.source == SOURCE_OWN else folder.require()
        executor, closer = make_executor(args.executor, workers)
        data = run_evidence(
            out,
            kinds=kinds,
            seeds=seeds,
            commit=commit,
            robot=args.robot or stored.get("robot", ROBOTS[0]),
            task=args.task or stored.get("task", TASKS[0]),
            architecture=(
                ARCHITECTURE_OF[args.channels]
                if args.channels is not None
                else stored.get("architecture", "single_channel")
            ),
            confidence=stored.get("confidence", CONFIDENCE),
            hazards=hazards,
            resume=args.resume,
            executor=executor,
            window=max(4, 4 * workers),
            progress=_progress(not args.no_progress),
        )
    except (UsageError, EvidenceError, SafetyError) as exc:
        print(f"forceguard campaign: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        interrupted = True
        print(
            f"\nforceguard campaign: interrupted; the finished runs are kept in "
            f"{out / 'runs.jsonl'}; --resume continues",
            file=sys.stderr,
        )
        return 130
    finally:
        if closer is None:
            pass
        elif hasattr(closer, "shutdown"):
            closer.shutdown(wait=not interrupted, cancel_futures=True)
        else:
            closer.close()
    if args.json:
        print(json.dumps(data, indent=2, sort_keys=True))
    else:
        print(_table(data))
        print(f"evidence: {out / 'campaign.json'}; runs: {out / 'runs.jsonl'}")
    return 0


def register(subparsers: Any) -> None:
    """Add ``campaign`` to the ``forceguard`` command line."""
    from sim.cli_sweep import add_executor_options

    p = subparsers.add_parser(
        "campaign",
        help="fault campaign: every fault kind × seeds, guarded; writes campaign.json evidence",
        description=(
            "Inject every fault kind into its closed-loop scenario once per seed with the "
            "default guard, count the runs detected within the scenario's response time, "
            "late, or missed, and write OUT/campaign.json (the Clopper–Pearson lower bound of "
            "the in-time fraction per kind) for `forceguard pl --campaign`."
        ),
    )
    p.add_argument("--robot", default=None, metavar="NAME", help="built-in arm (default puma560)")
    p.add_argument(
        "--guard",
        action="store_true",
        help="run guarded (a campaign always is; accepted beside --hazards)",
    )
    add_hazards_argument(p)
    p.add_argument("--task", default=None, help="the task (default circle)")
    p.add_argument(
        "--seeds",
        default=None,
        metavar="N",
        help=f"guarded runs per fault kind, seeds 0…N-1 (default {DEFAULT_SEEDS})",
    )
    p.add_argument("--kinds", metavar="LIST", help="comma-separated subset of the fault kinds")
    p.add_argument(
        "--channels",
        type=int,
        choices=(1, 2),
        default=None,
        help="the guard's architecture: 1 (default) single channel; 2 the guard as the "
        "monitoring channel (second encoders, torque sensors, both STO and brake channels)",
    )
    add_executor_options(p)
    p.add_argument("--out", required=True, metavar="DIR", help="the campaign folder")
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue the interrupted campaign in DIR, skipping the runs already done",
    )
    p.add_argument(
        "--commit", default=None, help="the forceguard commit run (default: git rev-parse HEAD)"
    )
    p.add_argument("--json", action="store_true", help="print campaign.json instead of a table")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=handle)


__all__ = ["ARCHITECTURE_OF", "DEFAULT_SEEDS", "handle", "register"]
