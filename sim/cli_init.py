"""``forceguard init DIR --robot NAME --task NAME``: a records folder for a new cell.

Writes the folder :func:`sim.init_records.init_records` describes and prints the next steps:
complete the drafts (``forceguard hazards validate --hazards DIR`` lists them), run the example
checks (``forceguard trace --hazards DIR --tests DIR/tests``) and write the report
(``forceguard report --hazards DIR``). Importing this module is cheap: the arm and the task are
built by the handler.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from safety.cli import UsageError


def handle(args: argparse.Namespace) -> int:
    """Run the sub-command; returns the exit code (2 on a usage error)."""
    from controllers.errors import ConfigError as RobotConfigError
    from sim.errors import ConfigError
    from sim.init_records import init_records, resolve_task
    from sim.workspace import arm

    folder = Path(args.dir)
    try:
        robot = arm(args.robot)
        task = resolve_task(args.task, robot)
        init_records(folder, robot, task)
    except (ConfigError, RobotConfigError) as exc:
        raise UsageError(str(exc)) from None
    print(f"records for {robot.name} / {task.name} written to {folder}/")
    print(f"next: edit the drafts that `forceguard hazards validate --hazards {folder}` lists,")
    print(f"      `forceguard trace --hazards {folder} --tests {folder}/tests`,")
    print(f"      `forceguard report --hazards {folder} --out {folder}/report`")
    return 0


def register(subparsers: Any) -> None:
    """Add ``init`` to the ``forceguard`` command line."""
    p = subparsers.add_parser(
        "init",
        help="write a records folder for a new cell (robot, task) to complete and trace",
        description=(
            "Write DIR/: analysis.yaml, the safety functions of the default monitors with "
            "this robot's limits, a draft hazard log of a force-controlled cell with one "
            "requirement per hazard, a HAZOP study header, an FMEA skeleton and tests/ with "
            "example hazard-trace checks."
        ),
    )
    p.add_argument("dir", metavar="DIR", help="the new records folder (absent or empty)")
    p.add_argument("--robot", default="puma560", help="built-in arm (default puma560)")
    p.add_argument(
        "--task",
        default="paper-circle",
        metavar="NAME|FILE",
        help="a built-in task (forceguard tasks) or a task file (default paper-circle)",
    )
    p.set_defaults(func=handle)


__all__ = ["handle", "register"]
