"""Benchmark: ``compute`` per scheme (median µs) and the closed loop's real-time factor.

Usage: ``python benchmarks/bench_schemes.py [--json] [--repeat N] [--control-period S]``

Method: the nominal task is run once per scheme (5.5 s) and its 5500 cycles' inputs (state,
reference, wrench) are recorded; ``compute`` is then timed replaying that sequence in order
(fresh controller, ``--repeat`` replays, per-call median of the replays' means, and the median
of individual calls from ``perf_counter_ns``), for each scheme's step (compiled: its one
implementation). Replaying distinct inputs
matters: the robot model caches its last IK answer, so timing one repeated input measures the
cache, not the solver.

Real-time factor (RTF) = simulated s / wall s of :func:`sim.loop.simulate` on each scheme's
nominal circle task (5.5 s simulated, no hooks, trace recorded), at the stated control period
and physics timestep, median of 3 × ``--repeat`` runs with the schemes interleaved (noise
bursts of the shared machine spread over all schemes); ``bare plant`` is the plant alone
(``state()``, ``wrench()``, ``step()``) replaying the modified hybrid's torques. Beside the
wall-clock RTF, ``cpu RTF`` uses the process's CPU time (``time.process_time``), which other
processes on a shared machine inflate less; the load average is printed with the figures.
The robot model's, the plant's and the task's per-call costs are measured in the same run, for
attribution (``task.references`` per cycle: the loop asks for blocks of ``REFERENCE_BLOCK``).
On a shared machine quote ratios, and repeat.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import timeit

import mujoco
import numpy as np

from controllers import SCHEMES, make_scheme
from controllers.schemes.servo import ModelTerms
from sim.loop import REFERENCE_BLOCK, simulate
from sim.plant import Plant, PlantConfig
from sim.replay import record_inputs
from sim.task import make_task


def _median_us(fn, number: int, repeat: int) -> float:  # type: ignore[no-untyped-def]
    times = timeit.repeat(fn, number=number, repeat=repeat)
    return statistics.median(times) / number * 1e6


def _record(plant: Plant, scheme: str, task) -> list:  # type: ignore[no-untyped-def,type-arg]
    plant.reset(task.q0)
    return record_inputs(plant, make_scheme(scheme, plant.robot), task, task.nominal_duration)


def _loop_rtfs(plant: Plant, robot, repeat: int) -> tuple[dict[str, float], dict[str, float]]:  # type: ignore[no-untyped-def]
    """Closed-loop RTF per scheme, the schemes interleaved (one run of each per repeat).

    Interleaving spreads the shared machine's noise bursts over every scheme instead of
    concentrating one burst on the scheme that happens to run then; medians per scheme.
    """
    ctrls = {s: make_scheme(s, robot) for s in SCHEMES}
    tasks = {s: make_task(s) for s in SCHEMES}
    walls: dict[str, list[float]] = {s: [] for s in SCHEMES}
    cpus: dict[str, list[float]] = {s: [] for s in SCHEMES}
    for _ in range(repeat):
        for s in SCHEMES:
            ctrl, task = ctrls[s], tasks[s]
            ctrl.reset()
            plant.reset(task.q0)
            w0, c0 = time.perf_counter(), time.process_time()
            simulate(plant, ctrl, task, task.nominal_duration)
            walls[s].append(task.nominal_duration / (time.perf_counter() - w0))
            cpus[s].append(task.nominal_duration / (time.process_time() - c0))
    return (
        {s: statistics.median(v) for s, v in walls.items()},
        {s: statistics.median(v) for s, v in cpus.items()},
    )


def _bare_rtf(plant: Plant, task, taus: np.ndarray, repeat: int) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    walls, cpus = [], []
    state, wrench, step = plant.state, plant.wrench, plant.step
    for _ in range(repeat):
        plant.reset(task.q0)
        w0, c0 = time.perf_counter(), time.process_time()
        for tau in taus:
            state()
            wrench()
            step(tau)
        walls.append(time.perf_counter() - w0)
        cpus.append(time.process_time() - c0)
    d = len(taus) * plant.control_period
    return d / statistics.median(walls), d / statistics.median(cpus)


def bench(repeat: int, control_period: float) -> dict[str, object]:
    plant = Plant(PlantConfig(control_period=control_period))
    robot = plant.robot
    out: dict[str, object] = {
        "control_period_s": control_period,
        "timestep_s": plant.config.timestep,
        "load_average_1min": os.getloadavg()[0],
        "rtf_for": "sim.loop.simulate on each scheme's nominal circle task (5.5 s simulated, "
        "no hooks, trace recorded); bare plant: state()+wrench()+step() replaying the "
        "modified hybrid's torques",
    }
    compute: dict[str, float] = {}
    per_call: dict[str, float] = {}
    for scheme in SCHEMES:
        task = make_task(scheme)
        inputs = _record(plant, scheme, task)
        means: list[float] = []
        for _ in range(repeat):
            # one call first, so that loading the compiled code from its cache is not timed
            for acc in (means,):
                c_ = make_scheme(scheme, robot)
                c_.compute(*inputs[0])
                c_.reset()
                compute_ = c_.compute
                t_start = time.perf_counter()
                for s, r, w in inputs:
                    compute_(s, r, w)
                acc.append((time.perf_counter() - t_start) / len(inputs) * 1e6)
        c = make_scheme(scheme, robot)
        c.compute(*inputs[0])
        c.reset()
        ns = time.perf_counter_ns
        calls = []
        for s, r, w in inputs:
            t0 = ns()
            c.compute(s, r, w)
            calls.append(ns() - t0)
        compute[scheme] = statistics.median(means)
        per_call[scheme] = statistics.median(calls) / 1e3
    # the closed loops after the compute timings, interleaved (3× the repeats: 0.13 s each)
    loop, loop_cpu = _loop_rtfs(plant, robot, 3 * repeat)
    task = make_task("modified-hybrid")
    plant.reset(task.q0)
    taus = simulate(plant, make_scheme("modified-hybrid", robot), task, task.nominal_duration).tau
    loop["bare plant"], loop_cpu["bare plant"] = _bare_rtf(plant, task, taus, repeat)
    q = task.q0
    dq = np.full(6, 0.1)
    T = robot.fk(q)
    pose, ql = T.ravel().tolist(), (q + 0.01).tolist()
    terms = ModelTerms(robot)
    ref = task.reference
    model_us = {
        "fk": _median_us(lambda: robot.fk(q), 5000, repeat),
        "jacobian": _median_us(lambda: robot.jacobian(q), 5000, repeat),
        "mass_matrix": _median_us(lambda: robot.mass_matrix(q), 5000, repeat),
        "nonlinear_effects": _median_us(lambda: robot.nonlinear_effects(q, dq), 5000, repeat),
        "ik(T, near=q)": _median_us(lambda: robot.ik(T, near=q), 5000, repeat),
        "ik_near solve": _median_us(lambda: robot._ik.solve_near(pose, ql), 5000, repeat),
        "scheme model terms": _median_us(lambda: terms.update(q, dq), 5000, repeat),
        "task.reference": _median_us(lambda: ref(2.0), 5000, repeat),
    }
    # What the loop pays per cycle instead: a block of REFERENCE_BLOCK references at once.
    times = [2.0 + k * control_period for k in range(REFERENCE_BLOCK)]
    model_us["task.references (per cycle)"] = (
        _median_us(lambda: task.references(times), 50, repeat) / REFERENCE_BLOCK
    )
    # The trace's tool poses, batched at the end of a run (per recorded cycle).
    q_rows = np.tile(task.q0, (5500, 1))
    model_us["plant.tool_poses (per cycle)"] = (
        _median_us(lambda: plant.tool_poses(q_rows), 5, repeat) / 5500
    )
    plant.reset(q)
    n = plant.config.substeps
    model_us[f"mj_step_x{n}"] = _median_us(
        lambda: mujoco.mj_step(plant.model, plant.data, nstep=n), 2000, repeat
    )
    model_us["plant.state"] = _median_us(plant.state, 5000, repeat)
    model_us["plant.wrench"] = _median_us(plant.wrench, 5000, repeat)
    out["compute_median_us"] = compute
    out["compute_per_call_median_us"] = per_call
    out["real_time_factor"] = loop
    out["real_time_factor_cpu"] = loop_cpu
    out["model_median_us"] = model_us
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", action="store_true")
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--control-period", type=float, default=1e-3)
    a = p.parse_args(argv)
    r = bench(a.repeat, a.control_period)
    if a.json:
        print(json.dumps(r, indent=2))
        return 0
    print(
        f"control period {r['control_period_s']} s, timestep {r['timestep_s']} s, "
        f"load average {r['load_average_1min']:.2f}"
    )
    print(f"RTF: {r['rtf_for']}")
    print(f"{'scheme':<22} {'compute µs':>11} {'per call µs':>12} {'RTF ×':>8} {'cpu RTF ×':>10}")
    rtf, cpu = r["real_time_factor"], r["real_time_factor_cpu"]
    for s in (*SCHEMES, "bare plant"):
        c = r["compute_median_us"].get(s)  # type: ignore[attr-defined]
        pc = r["compute_per_call_median_us"].get(s)  # type: ignore[attr-defined]
        cs = f"{c:>11.1f} {pc:>12.1f}" if c is not None else f"{'-':>11} {'-':>12}"
        print(f"{s:<22} {cs} {rtf[s]:>8.1f} {cpu[s]:>10.1f}")  # type: ignore[index]
    print(
        "model per call [µs]: " + ", ".join(f"{k} {v:.2f}" for k, v in r["model_median_us"].items())
    )  # type: ignore[union-attr]
    return 0


if __name__ == "__main__":
    sys.exit(main())
