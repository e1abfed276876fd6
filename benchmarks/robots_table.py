"""The paper's nominal circle on several arms, side by side: one Markdown table.

For each arm and each of the six schemes: the rms force error and rms radial error over the
steady part (the paper's figures), the peak contact force, the time to contact, and how many
events the default monitors (:func:`sim.monitor_set.monitor_set`) raise on the same run guarded
(0 expected). Each arm's task is placed in its workspace by :func:`sim.workspace.setup`.

Usage::

    .venv/bin/python benchmarks/robots_table.py --robots puma560,ur5e,kr6r700sixx --workers 2
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from typing import Any


def _run(job: tuple[str, str, bool]) -> dict[str, Any]:
    from sim.cli_simulate import run_scheme

    name, scheme, guarded = job
    return run_scheme(scheme, None, use_guard=guarded, robot=name, figures=False)


def _fmt(value: Any, spec: str) -> str:
    return "n/a" if value is None else format(value, spec)


def table(robots: list[str], workers: int) -> str:
    """The Markdown table (one row per arm and scheme)."""
    from controllers.schemes.factory import SCHEMES

    jobs = [(r, s, g) for r in robots for s in SCHEMES for g in (False, True)]
    with ProcessPoolExecutor(workers) as ex:
        results = dict(zip(jobs, ex.map(_run, jobs), strict=True))
    lines = [
        "| arm | scheme | rms force error [N] | rms radial error [mm] | peak force [N] "
        "| contact at [s] | diverged | guard events (first) |",
        "|---|---|---:|---:|---:|---:|---|---|",
    ]
    for r in robots:
        for s in SCHEMES:
            m, g = results[(r, s, False)], results[(r, s, True)]
            radial = m.get("rms_radial_error_m")
            first = g["events"][0]["monitor_id"] if g["events"] else ""
            lines.append(
                f"| {r} | {s} | {_fmt(m.get('rms_force_error_n'), '.3f')} "
                f"| {_fmt(None if radial is None else 1e3 * radial, '.3f')} "
                f"| {_fmt(m.get('peak_force_n'), '.1f')} "
                f"| {_fmt(m.get('time_to_contact_s'), '.3f')} | {m['diverged']} "
                f"| {len(g['events'])}{f' ({first})' if first else ''} |"
            )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", default="puma560,ur5e,kr6r700sixx", help="comma-separated arms")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    from controllers.robot import robot_names

    robots = [r.strip() for r in a.robots.split(",") if r.strip()]
    bad = [r for r in robots if r not in robot_names()]
    if bad:
        print(
            f"error: unknown robot {bad[0]!r}; valid: {', '.join(robot_names())}", file=sys.stderr
        )
        return 2
    print(table(robots, a.workers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
