"""Guard overhead per control step, default monitor set, on recorded nominal inputs.

For each scheme (default: the three modified ones), records the (state, reference, wrench)
inputs of a nominal closed-loop run (the steady part: in contact, circling), then replays them —
side by side, alternating repeats, fresh objects each repeat — through

(a) the bare controller,
(b) the controller guarded by the default monitor set with the default independent channel
    (the guard's own copy of the model: its own FK, Jacobian, RNEA and IK of the reference),
(c) the same with ``share_model=True`` (the observation from the controller's own model terms:
    the common-cause opt-in),

and reports per-step medians [µs], the guard's overhead (b − a), the ratios b/a and c/a, and
b/c (what the independent channel costs over sharing). The split of
(b) comes from one more, instrumented replay: the controller's ``compute`` inside the guard
(slower than alone, (a): the guard's work between two calls evicts the controller's data and
code from the CPU caches — that difference is part of the overhead), the observation
(``ObservationBuilder.assemble``), the monitors (``MonitorRunner.run``: every monitor's own
``quick``) and the rest (the guard's bookkeeping: input conversion, escalation, the torque
check) = the instrumented step minus those three (the instrumentation adds ≈ 0.1 µs per timed
part). Each monitor's own ``quick`` median on the recorded observations is listed too.
Target: (b) ≤ 30 µs median on a quiet machine.

Usage::

    .venv/bin/python benchmarks/bench_guard.py [--scheme S ...] [--steps 2000] [--repeats 7]
        [--json]
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import statistics
import time
from collections.abc import Callable
from typing import Any

MODIFIED = ("modified-impedance", "modified-admittance", "modified-hybrid")
Inputs = list[tuple[Any, Any, Any]]


def record(scheme: str, steps: int) -> tuple[Any, Inputs]:
    """The robot and every controller input of a nominal run of ``scheme``.

    The run lasts 1.6 s + ``steps`` cycles; only the last ``steps`` (the steady part: in
    contact, circling) are timed, but every replay starts at t = 0, so that the replayed
    controller's state (filters, integrals) matches the recorded states.
    """
    from controllers import Puma560
    from controllers.schemes import make_scheme
    from sim.plant import Plant, PlantConfig
    from sim.replay import record_inputs
    from sim.task import make_task

    robot, plant, task = Puma560(), Plant(PlantConfig()), make_task(scheme)
    plant.reset(task.q0)
    ctl = make_scheme(scheme, robot)
    inputs: Inputs = record_inputs(plant, ctl, task, 1.6 + steps * plant.control_period)
    return robot, inputs


def per_step_us(fn: Callable[[Any, Any, Any], Any], inputs: Inputs, steps: int) -> list[float]:
    """Wall time of each of the last ``steps`` calls [µs] (every input is replayed)."""
    out = []
    clock = time.perf_counter_ns
    for s, r, w in inputs:
        t0 = clock()
        fn(s, r, w)
        out.append((clock() - t0) * 1e-3)
    return out[-steps:]


def _split(scheme: str, robot: Any, inputs: Inputs, steps: int) -> dict[str, float]:
    """Medians [µs] of the parts of a guarded step, from one instrumented replay."""
    from controllers.schemes import make_scheme
    from monitors import default_monitors, guard

    clock = time.perf_counter_ns
    g = guard(make_scheme(scheme, robot), default_monitors(robot), kinematics=robot)
    acc: dict[str, list[float]] = {"controller": [], "observation": [], "monitors": []}

    def timed(key: str, fn: Callable[..., Any]) -> Callable[..., Any]:
        times = acc[key]

        def run(*args: Any) -> Any:
            t0 = clock()
            out = fn(*args)
            times.append(clock() - t0)  # [ns] (converted and cut to the last steps below)
            return out

        return run

    g.controller.compute = timed("controller", g.controller.compute)  # type: ignore[method-assign]
    g._builder.assemble = timed("observation", g._builder.assemble)  # type: ignore[method-assign]
    g._runner.run = timed("monitors", g._runner.run)  # type: ignore[method-assign]
    total = per_step_us(g.compute, inputs, steps)
    assert not g.events and g.safe_state == 0, g.events[:3]  # nominal: no trip, still RUN
    parts = {k: statistics.median(v[-steps:]) * 1e-3 for k, v in acc.items()}
    parts["instrumented_step"] = statistics.median(total)
    parts["rest"] = parts["instrumented_step"] - sum(parts[k] for k in acc)
    return parts


def _per_monitor(scheme: str, robot: Any, inputs: Inputs, steps: int) -> dict[str, float]:
    """Each default monitor's ``quick`` alone, on recorded inputs [µs]."""
    import numpy as np

    from controllers.schemes import make_scheme
    from monitors import ObservationBuilder, default_monitors

    b = ObservationBuilder(copy.deepcopy(robot), 1e-3)
    ctl = make_scheme(scheme, robot)
    obs = []
    for s, r, w in inputs:  # as in the guard: the controller first, the guard's own model
        tau = np.asarray(ctl.compute(s, r, w))
        obs.append(b.build(s, r, w))
        b.tau_applied, b.tau_request = tau, tau.tolist()
    clock = time.perf_counter_ns
    out = {}
    for m in default_monitors(robot):
        ts = []
        for o in obs[-steps:]:
            t0 = clock()
            m.quick(o)  # type: ignore[attr-defined]
            ts.append((clock() - t0) * 1e-3)
        out[m.monitor_id] = statistics.median(ts)
    return out


def bench(scheme: str, steps: int, repeats: int) -> dict[str, Any]:
    """The figures of one scheme."""
    from controllers.schemes import make_scheme
    from monitors import default_monitors, guard

    robot, inputs = record(scheme, steps)
    med: dict[str, list[float]] = {"bare": [], "guarded": [], "shared": []}
    for _ in range(repeats):  # alternating, fresh controllers and guards each repeat
        bare = make_scheme(scheme, robot)
        g = guard(make_scheme(scheme, robot), default_monitors(robot), kinematics=robot)
        gs = guard(
            make_scheme(scheme, robot),
            default_monitors(robot),
            kinematics=robot,
            share_model=True,
        )
        med["bare"].append(statistics.median(per_step_us(bare.compute, inputs, steps)))
        med["guarded"].append(statistics.median(per_step_us(g.compute, inputs, steps)))
        med["shared"].append(statistics.median(per_step_us(gs.compute, inputs, steps)))
        assert not g.events and not gs.events, (g.events[:3], gs.events[:3])  # nominal: no trip
    bare_us, guarded_us, shared_us = (statistics.median(med[k]) for k in med)
    r2 = 2  # decimals
    return {
        "scheme": scheme,
        "steps": steps,
        "repeats": repeats,
        "controller_us": round(bare_us, r2),
        "guarded_step_us": round(guarded_us, r2),
        "guard_overhead_us": round(guarded_us - bare_us, r2),
        "ratio": round(guarded_us / bare_us, 3),
        "shared_model_step_us": round(shared_us, r2),
        "shared_model_overhead_us": round(shared_us - bare_us, r2),
        "shared_model_ratio": round(shared_us / bare_us, 3),
        "own_over_shared": round(guarded_us / shared_us, 3),
        "acceptance_30us": guarded_us <= 30.0,
        "split_us": {k: round(v, r2) for k, v in _split(scheme, robot, inputs, steps).items()},
        "monitor_quick_us": {
            k: round(v, r2) for k, v in _per_monitor(scheme, robot, inputs, steps).items()
        },
        "repeat_medians_us": {k: [round(x, r2) for x in v] for k, v in med.items()},
    }


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark and print the figures (text or JSON)."""
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--scheme", nargs="+", default=list(MODIFIED))
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    results = [bench(s, a.steps, a.repeats) for s in a.scheme]
    load = os.getloadavg()[0]
    if a.json:
        print(json.dumps({"load_average_1min": load, "schemes": results}, indent=2))
        return 0
    print(f"load average (1 min) {load:.2f}")
    for r in results:
        print(
            f"{r['scheme']}: controller {r['controller_us']:.1f} µs, guarded step "
            f"{r['guarded_step_us']:.1f} µs (overhead {r['guard_overhead_us']:.1f} µs, "
            f"×{r['ratio']:.2f}; ≤ 30 µs: {r['acceptance_30us']}), share_model=True "
            f"{r['shared_model_step_us']:.1f} µs (overhead "
            f"{r['shared_model_overhead_us']:.1f} µs, ×{r['shared_model_ratio']:.2f}); own model / "
            f"shared ×{r['own_over_shared']:.2f}"
        )
        print("    repeats " + ", ".join(f"{k} {v}" for k, v in r["repeat_medians_us"].items()))
        print("    split   " + ", ".join(f"{k} {v:.2f}" for k, v in r["split_us"].items()))
        print("    quick   " + ", ".join(f"{k} {v:.2f}" for k, v in r["monitor_quick_us"].items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
