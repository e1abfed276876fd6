"""Benchmark: ``forceguard simulate`` as a whole process, against the closed loop alone.

Usage: ``python benchmarks/bench_cli.py [--json] [--repeat N] [--duration S] [--scheme S]``

Method: each repeat runs, one after the other (interleaved, so noise bursts of a shared machine
spread over all of them), as separate processes in a fresh temporary working directory:

* ``short``: ``forceguard simulate --scheme S --duration 1 --json`` (the start-up: imports,
  numba cache loading, the MJCF generated and compiled, one simulated second);
* ``json``: the same with ``--duration D`` (60 s by default);
* ``out``: the same with ``--out DIR`` too (figures, compressed trace and metrics written);
* ``loop``: a process that builds the same plant, task and scheme and times
  :func:`sim.loop.simulate` alone for D seconds (the loop's own real-time factor).

The whole-process real-time factor is ``(D − 1) / (t_json − t_short)``: the extra simulated
seconds over the extra wall seconds, so start-up cancels (and likewise ``cpu``: the children's
user + system CPU time from ``resource.getrusage``, which other processes on a shared machine
inflate less). ``cli_over_loop`` is the ratio of the two real-time factors measured in the same
run: 1 means the command adds nothing per simulated second to the loop. Medians of the repeats;
the load average is printed with the figures. The ``json`` run's working directory is checked
to stay empty (``files_without_out``).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: Simulated time of the start-up run [s].
SHORT = 1.0

_LOOP = """
import sys, time
from controllers.schemes.factory import make_scheme
from sim.loop import simulate
from sim.workspace import arm, scheme_settings, setup
scheme, duration = sys.argv[1], float(sys.argv[2])
plant, task = setup(scheme, arm("puma560"))
controller = make_scheme(scheme, plant.robot, **scheme_settings(task))
w0, c0 = time.perf_counter(), time.process_time()
simulate(plant, controller, task, duration, scheme=scheme)
print(time.perf_counter() - w0, time.process_time() - c0)
"""


def _forceguard() -> list[str]:
    script = Path(sys.executable).with_name("forceguard")
    if script.is_file():
        return [str(script)]
    return [sys.executable, "-c", "import sys; from safety.cli import main; sys.exit(main())"]


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _timed(argv: list[str], cwd: Path) -> tuple[float, float, str]:
    """Run ``argv`` in ``cwd``; its wall and CPU seconds and its standard output."""
    c0, w0 = _children_cpu(), time.perf_counter()
    done = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, check=False)
    wall, cpu = time.perf_counter() - w0, _children_cpu() - c0
    if done.returncode != 0:
        raise SystemExit(f"{argv[-1]!r} failed: {done.stderr.strip().splitlines()[-1:]}")
    return wall, cpu, done.stdout


def bench(repeat: int, duration: float, scheme: str) -> dict[str, object]:
    cmd = [*_forceguard(), "simulate", "--scheme", scheme, "--json"]
    walls: dict[str, list[float]] = {k: [] for k in ("short", "json", "out", "loop")}
    cpus: dict[str, list[float]] = {k: [] for k in walls}
    leftovers = 0
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as tmp:
            cwd = Path(tmp)
            runs = {
                "short": [*cmd, "--duration", str(SHORT)],
                "json": [*cmd, "--duration", str(duration)],
                "out": [*cmd, "--duration", str(duration), "--out", str(cwd / "files")],
            }
            for key, argv in runs.items():
                wall, cpu, _ = _timed(argv, cwd)
                walls[key].append(wall)
                cpus[key].append(cpu)
                if key == "json":
                    leftovers += sum(1 for _ in cwd.iterdir())
            _, _, printed = _timed([sys.executable, "-c", _LOOP, scheme, str(duration)], cwd)
            loop_wall, loop_cpu = (float(x) for x in printed.split())
            walls["loop"].append(loop_wall)
            cpus["loop"].append(loop_cpu)
    wall = {k: statistics.median(v) for k, v in walls.items()}
    cpu = {k: statistics.median(v) for k, v in cpus.items()}
    extra = duration - SHORT

    def rtf(t: dict[str, float], key: str) -> float:
        return extra / (t[key] - t["short"])

    out: dict[str, object] = {
        "command": f"forceguard simulate --scheme {scheme} --duration {duration:g} --json",
        "repeat": repeat,
        "load_average_1min": os.getloadavg()[0],
        "files_without_out": leftovers,
        "process_s": {
            "start-up run (1 s simulated)": wall["short"],
            f"--json ({duration:g} s simulated)": wall["json"],
            f"--json --out ({duration:g} s simulated)": wall["out"],
            f"loop alone ({duration:g} s simulated)": wall["loop"],
        },
        "real_time_factor": {
            "simulate --json": rtf(wall, "json"),
            "simulate --json --out": rtf(wall, "out"),
            "loop alone": duration / wall["loop"],
        },
        "real_time_factor_cpu": {
            "simulate --json": rtf(cpu, "json"),
            "simulate --json --out": rtf(cpu, "out"),
            "loop alone": duration / cpu["loop"],
        },
    }
    out["cli_over_loop"] = rtf(wall, "json") * wall["loop"] / duration
    out["cli_over_loop_cpu"] = rtf(cpu, "json") * cpu["loop"] / duration
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", action="store_true")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument("--scheme", default="modified-hybrid")
    a = p.parse_args(argv)
    r = bench(a.repeat, a.duration, a.scheme)
    if a.json:
        print(json.dumps(r, indent=2))
        return 0
    print(f"{r['command']}: load average {r['load_average_1min']:.2f}, {a.repeat} repeats")
    for k, v in r["process_s"].items():  # type: ignore[attr-defined]
        print(f"  {k:<36} {v:8.2f} s")
    for k, v in r["real_time_factor"].items():  # type: ignore[attr-defined]
        c = r["real_time_factor_cpu"][k]  # type: ignore[index]
        print(f"  RTF {k:<32} {v:8.1f} ×   cpu {c:6.1f} ×")
    ratio, ratio_cpu = r["cli_over_loop"], r["cli_over_loop_cpu"]
    print(f"  whole process / loop alone: {ratio:.2f} (cpu {ratio_cpu:.2f})")
    print(f"  files written without --out: {r['files_without_out']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
