"""A task's reference per control cycle, and the closed loop on every built-in task.

For each built-in task (:func:`sim.tasks.task_names`) and the paper's circle task object
(:class:`sim.task.CircleTask`, side by side), the references of a block of
``REFERENCE_BLOCK`` cycles, as the loop asks for them (:meth:`references`), timed in
interleaved repeats with the cyclic garbage collector paused (as the loop runs): the fastest
repeat per reference [µs] (its cost; a repeat preempted by another process costs a time slice,
which the median beside it shows). Targets on a quiet machine: ≤ 1 µs on a
plane, ≤ 3 µs on the cylinder. Then one closed loop (modified hybrid, Puma 560) per task,
and on the circle task object beside them: simulated time over wall time (the real-time
factor).

Usage::

    .venv/bin/python benchmarks/bench_tasks.py [--repeats 15] [--json]
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import time
from typing import Any


def main() -> int:
    """Run the benchmark; print a table or ``--json``."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    import numpy as np

    from controllers import Puma560, make_scheme
    from sim.loop import REFERENCE_BLOCK, simulate
    from sim.task import make_task
    from sim.tasks import build_task, load_task, task_names
    from sim.tasks.build import setup_surface_task, surface_scheme_settings
    from sim.workspace import PUMA_SITE, scheme_settings, setup

    robot = Puma560()
    tasks: dict[str, Any] = {"circle-task-object": make_task("hybrid")}
    for name in task_names():
        tasks[name] = build_task(load_task(name), "hybrid", robot, PUMA_SITE, check=False)
    times: dict[str, list[float]] = {n: [] for n in tasks}
    gc.disable()  # as in the loop (sim.loop.simulate pauses the cyclic collector)
    for _ in range(args.repeats):
        for name, task in tasks.items():
            t0 = 0.5 * task.nominal_duration
            block = (t0 + 1e-3 * np.arange(REFERENCE_BLOCK)).tolist()
            start = time.perf_counter()
            task.references(block)
            times[name].append((time.perf_counter() - start) / REFERENCE_BLOCK * 1e6)
    gc.enable()
    # the fastest repeat is the reference's cost; the median shows the machine's other load
    # (a block preempted by another process costs a time slice, milliseconds)
    reference_us = {n: round(min(v), 3) for n, v in times.items()}
    median_us = {n: round(statistics.median(v), 3) for n, v in times.items()}
    realtime: dict[str, float] = {}
    plant, circle = setup("modified-hybrid", robot)
    controller = make_scheme("modified-hybrid", robot, **scheme_settings(circle))
    start = time.perf_counter()
    simulate(plant, controller, circle, circle.nominal_duration)
    realtime["circle-task-object"] = round(
        circle.nominal_duration / (time.perf_counter() - start), 1
    )
    for name in task_names():
        plant, task = setup_surface_task(load_task(name), "modified-hybrid", robot)
        controller = make_scheme("modified-hybrid", robot, **surface_scheme_settings(task))
        start = time.perf_counter()
        simulate(plant, controller, task, task.nominal_duration)
        realtime[name] = round(task.nominal_duration / (time.perf_counter() - start), 1)
    result = {
        "reference_us_per_cycle": reference_us,
        "reference_us_per_cycle_median": median_us,
        "ratio_to_circle_task_object": {
            n: round(v / reference_us["circle-task-object"], 2) for n, v in reference_us.items()
        },
        "realtime_factor_modified_hybrid": realtime,
    }
    if args.json:
        print(json.dumps(result, indent=2, sort_keys=True))
        return 0
    for name, us in reference_us.items():
        print(f"{name:<20} {us:7.3f} µs per reference  (real time ×{realtime.get(name, '—')})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
