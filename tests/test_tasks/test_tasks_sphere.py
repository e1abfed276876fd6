"""A task file of the user's own: a spiral on a sphere, with a ramped force, checked and run."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from controllers import Puma560, make_scheme
from sim.loop import simulate
from sim.tasks import load_task
from sim.tasks.build import setup_surface_task, surface_scheme_settings
from sim.tasks.metrics import surface_metrics

SPHERE_TASK = """
schema_version: 1
name: sphere-spiral
placement: site
surface: {kind: sphere, center: [0.15, 0.0, 0.0], radius: 0.15, stiffness: 10000.0}
path: {kind: spiral, r_start: 0.0, r_end: 0.04, turns: 1.5}
speed: {speed: 0.05, ramp: 0.4}
force: {kind: ramp, start: 10.0, end: 15.0}
approach: {distance: 0.02, settle: 0.8}
retract: {distance: 0.03, duration: 0.4}
"""
#: Bounds of the run: rms normal-force error [N] (the ramp is tracked), rms path error [m].
MAX_FORCE_ERROR_N = 1.0
MAX_PATH_ERROR_M = 2e-3


def test_a_spiral_on_a_sphere_is_followed(tmp_path: Path) -> None:
    path = tmp_path / "sphere.yaml"
    path.write_text(SPHERE_TASK)
    robot = Puma560()
    plant, task = setup_surface_task(load_task(path), "modified-hybrid", robot)
    m = plant.model
    stiff = [float(m.jnt_stiffness[j]) for j in range(m.njnt) if m.jnt_stiffness[j] > 0.0]
    assert stiff == [1.0e4, 1.0e4, 1.0e4]  # the mount: K_E along every normal of a sphere
    controller = make_scheme("modified-hybrid", robot, **surface_scheme_settings(task))
    trace = simulate(plant, controller, task, task.nominal_duration, scheme="modified-hybrid")
    metrics = surface_metrics(trace, task)
    assert metrics["rms_force_error_n"] <= MAX_FORCE_ERROR_N
    assert metrics["rms_path_error_m"] <= MAX_PATH_ERROR_M
    assert metrics["converged"]
    # the force ramps from 10 N to 15 N along the path
    start = task.reference(task.path_start).wrench[:3]
    end = task.reference(task.path_end - 1e-6).wrench[:3]
    np.testing.assert_allclose(
        (np.linalg.norm(start), np.linalg.norm(end)), (10.0, 15.0), atol=1e-3, rtol=0
    )
