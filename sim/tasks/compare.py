"""Customary against modified on a task file, as the stability study compares them.

The study's ``pose`` disturbance (:mod:`sim.campaign`) on a task's surface: each sample starts
the tool ``p`` metres from the task's start pose (a random direction away from the surface)
with its orientation turned ``θ`` (a random axis), at the study's magnitude levels
:data:`sim.campaign.LEVELS` ``["pose"]``; every scheme sees the same start for the same
(level, repetition) (``numpy.random.default_rng((seed, level, repetition))``). A start with no
IK solution inside the joint limits is *outside the workspace*: recorded, not run, not
counted. A run has converged as :func:`sim.tasks.metrics.surface_metrics` says (over its last
0.25 s within 1 cm and 3° of the reference, not diverged).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class PoseSample:
    """One run: ``scheme`` on ``task`` from the start error of (``level``, ``repetition``)."""

    task: str
    scheme: str
    level: int
    repetition: int
    seed: int = 0
    robot: str = "puma560"


def _unit(rng: np.random.Generator) -> Any:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def run_pose_sample(sample: PoseSample) -> dict[str, Any]:
    """Run one sample; its result (JSON-ready): converged, diverged and the run's metrics."""
    from controllers.errors import UnreachablePose
    from controllers.schemes.factory import make_scheme
    from controllers.schemes.rotation import so3_exp
    from sim.campaign import LEVELS
    from sim.loop import simulate
    from sim.tasks.build import setup_surface_task, surface_scheme_settings
    from sim.tasks.load import load_task
    from sim.tasks.metrics import surface_metrics
    from sim.workspace import arm

    robot = arm(sample.robot)
    plant, task = setup_surface_task(load_task(sample.task), sample.scheme, robot)
    p, deg = LEVELS["pose"][sample.level]
    rng = np.random.default_rng((sample.seed, sample.level, sample.repetition))
    out_n = -task.reference(0.0).normal  # type: ignore[operator]
    d = _unit(rng)
    if d @ out_n < 0.0:
        d = d - 2.0 * (d @ out_n) * out_n  # away from the surface
    T = robot.fk(np.asarray(task.q0))
    T[:3, 3] += p * d
    T[:3, :3] = so3_exp(_unit(rng) * math.radians(deg)) @ T[:3, :3]
    result: dict[str, Any] = {
        "task": sample.task, "scheme": sample.scheme, "level": sample.level,
        "repetition": sample.repetition, "magnitude": [p, deg],
    }  # fmt: skip
    try:
        q0 = robot.ik(T, near=np.asarray(task.q0))
    except UnreachablePose:
        return {**result, "outside_workspace": True}
    if not robot.limits.within(q0):
        return {**result, "outside_workspace": True}
    plant.reset(q0)
    controller = make_scheme(sample.scheme, robot, **surface_scheme_settings(task))
    trace = simulate(plant, controller, task, task.nominal_duration, scheme=sample.scheme)
    m = surface_metrics(trace, task)
    keys = ("converged", "diverged", "rms_force_error_n", "rms_path_error_m", "peak_force_n")
    return {**result, "outside_workspace": False, **{k: m[k] for k in keys}}


def summarise(results: list[dict[str, Any]]) -> dict[str, dict[int, dict[str, Any]]]:
    """Per scheme and level: runs, converged and diverged rates, the converged runs' medians."""
    out: dict[str, dict[int, dict[str, Any]]] = {}
    for r in results:
        if r.get("outside_workspace"):
            continue
        cell = out.setdefault(r["scheme"], {}).setdefault(
            r["level"],
            {"runs": 0, "converged": 0, "diverged": 0, "force": [], "path": [], "peak": []},
        )
        cell["runs"] += 1
        cell["converged"] += int(r["converged"])
        cell["diverged"] += int(r["diverged"])
        if r["converged"]:
            cell["force"].append(r["rms_force_error_n"])
            cell["path"].append(r["rms_path_error_m"])
            cell["peak"].append(r["peak_force_n"])
    for levels in out.values():
        for cell in levels.values():
            n = cell["runs"]
            cell["converged_rate"] = cell["converged"] / n
            cell["diverged_rate"] = cell["diverged"] / n
            cell["median_force_error_n"] = (
                float(np.median(cell.pop("force"))) if cell["converged"] else None
            )
            for key, name in (("path", "median_path_error_m"), ("peak", "median_peak_force_n")):
                values = cell.pop(key)
                cell[name] = float(np.median(values)) if values else None
    return out


__all__ = ["PoseSample", "run_pose_sample", "summarise"]
