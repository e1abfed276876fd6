"""Run every benchmark script in this folder and write the documentation's performance page.

Usage: ``python benchmarks/run_all.py [--no-write] [--only NAME ...]`` (``make bench``). Each
``bench_*.py`` runs in its own interpreter with its default arguments and ``--json``, so that
one benchmark's caches do not colour the next; their results, with the machine and the moment
of the run, become ``docs/performance.md`` and ``docs/performance.json`` (:mod:`perf_page`).
``--only bench_cli`` re-runs the named benchmarks and replaces their results in the existing
``performance.json`` (the others kept as they were measured); each replaced result carries
the moment and load average of its own run (``measured``).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import perf_page  # noqa: E402

#: Benchmarks whose ``--json`` takes a file name (the others print JSON on stdout).
JSON_TO_FILE = {"bench_robot"}


def run_one(script: Path) -> dict[str, Any]:
    """Run one benchmark with ``--json``; its result, or ``{"skipped": why}``."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "result.json"
        args = ["--json", str(out)] if script.stem in JSON_TO_FILE else ["--json"]
        done = subprocess.run(
            [sys.executable, str(script), *args], capture_output=True, text=True, check=False
        )
        if done.returncode != 0:
            why = (done.stderr.strip().splitlines() or [f"exit {done.returncode}"])[-1]
            return {"skipped": perf_page.without_paths(why)}
        text = out.read_text() if script.stem in JSON_TO_FILE else done.stdout
    try:
        result: dict[str, Any] = json.loads(text)
    except json.JSONDecodeError:
        return {"skipped": "no JSON output"}
    return result


def _loads(machine: dict[str, Any]) -> str:
    return " ".join(f"{x:g}" for x in machine["load_average"])


def main() -> int:
    """Run the benchmarks; write the page unless ``--no-write``."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-write", action="store_true", help="print the JSON, write no page")
    ap.add_argument(
        "--only", nargs="+", metavar="NAME", help="re-run these benchmarks only (e.g. bench_cli)"
    )
    args = ap.parse_args()
    scripts = sorted(HERE.glob("bench_*.py"))
    run: dict[str, Any] = {"machine": perf_page.machine(), "benchmarks": {}}
    if args.only:
        unknown = set(args.only) - {s.stem for s in scripts}
        if unknown:
            ap.error(f"unknown benchmark {sorted(unknown)}; valid: {[s.stem for s in scripts]}")
        scripts = [s for s in scripts if s.stem in args.only]
        run = json.loads(perf_page.DATA.read_text(encoding="utf-8"))
    failed = []
    for script in scripts:
        print(f"=== {script.name} ===", flush=True)
        result = run_one(script)
        if args.only and "skipped" not in result:
            m = perf_page.machine()
            result = {"measured": f"{m['date']}, load {_loads(m)}", **result}
        run["benchmarks"][script.stem] = result
        if "skipped" in result:
            print(f"  not run: {result['skipped']}", file=sys.stderr)
            failed.append(script.name)
    if args.no_write:
        print(json.dumps(run, indent=2))
    else:
        print(f"wrote {perf_page.write(run).relative_to(HERE.parent)}")
    if failed:
        print("not run: " + ", ".join(failed), file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
