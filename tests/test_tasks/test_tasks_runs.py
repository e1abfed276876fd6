"""Closed loops on the built-in tasks: the force follows the turning normal, friction included."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from controllers import Puma560, make_scheme
from controllers.types import CartesianReference
from sim.loop import simulate
from sim.plant import PlantConfig
from sim.plant_model import build_mjcf
from sim.tasks import build_task, load_task
from sim.tasks.build import setup_surface_task, surface_scheme_settings
from sim.tasks.metrics import surface_metrics
from sim.workspace import PUMA_SITE

#: The acceptance bounds in the steady part: rms normal-force error [N], rms path error in the
#: tangent plane [m], rms force off the normal without friction [N].
MAX_FORCE_ERROR_N = 1.0
MAX_PATH_ERROR_M = 2e-3
MAX_TANGENTIAL_N = 0.5
#: With μ = 0.3 the measured friction force over the normal force while sliding [-].
MU = 0.3
MU_TOL = 0.02


def _run(
    task_name: str, scheme: str = "modified-hybrid", friction: float | None = None
) -> dict[str, Any]:
    robot = Puma560()
    plant, task = setup_surface_task(load_task(task_name), scheme, robot, friction=friction)
    controller = make_scheme(scheme, robot, **surface_scheme_settings(task))
    trace = simulate(plant, controller, task, task.nominal_duration, scheme=scheme)
    return surface_metrics(trace, task)


@pytest.mark.parametrize("name", ["polish-raster", "cylinder-line"])
def test_modified_hybrid_follows_the_surface(name: str) -> None:
    m = _run(name)
    assert m["rms_force_error_n"] <= MAX_FORCE_ERROR_N
    assert m["rms_path_error_m"] <= MAX_PATH_ERROR_M
    assert m["rms_tangential_force_n"] <= MAX_TANGENTIAL_N
    assert m["converged"] and not m["diverged"]


@pytest.mark.parametrize("name", ["polish-raster", "cylinder-line"])
def test_with_friction_the_friction_force_is_reported_and_the_run_converges(name: str) -> None:
    m = _run(name, friction=MU)
    assert m["friction"] == MU
    assert abs(m["friction_ratio"] - MU) <= MU_TOL
    assert m["rms_force_error_n"] <= MAX_FORCE_ERROR_N
    assert m["converged"] and not m["diverged"]


def test_a_normal_along_base_x_is_the_force_axes_mask_bitwise() -> None:
    """The force axes from the reference's normal (1, 0, 0) are the configured ones.

    The hybrid's mask is x alone (any tangential force is the position subspace's); the
    impedance and admittance act on all three base axes without a normal, so they agree
    with the normal's single axis when the force has no tangential part.
    """
    robot = Puma560()
    task = build_task(load_task("paper-circle"), "hybrid", robot, PUMA_SITE, check=False)
    q = np.array(task.q0)
    from controllers.types import RobotState, Wrench

    for scheme, side in (("modified-hybrid", (0.2, -0.1)), ("customary-admittance", (0.0, 0.0)),
                         ("customary-impedance", (0.0, 0.0))):  # fmt: skip
        torques = []
        for normal in (None, np.array((1.0, 0.0, 0.0))):
            c = make_scheme(scheme, robot)
            ref0 = task.reference(2.0)
            ref = CartesianReference(ref0.position, ref0.rotation, ref0.velocity,
                                     ref0.acceleration, ref0.wrench, normal)  # fmt: skip
            out = []
            for k in range(30):  # touch, then press: contact and the force law both act
                w = Wrench(np.array((-3.0 - 0.5 * k, *side, 0, 0, 0)), stamp=1e-3 * k)
                out.append(c.compute(RobotState(1e-3 * k, q, np.zeros(6)), ref, w))
            torques.append(np.array(out))
        np.testing.assert_array_equal(torques[0], torques[1], err_msg=scheme)


def test_the_paper_wall_as_a_task_surface_is_the_same_plant() -> None:
    robot = Puma560()
    task = build_task(load_task("paper-circle"), "hybrid", robot, PUMA_SITE, check=False)
    plane = PlantConfig(wall_x=PUMA_SITE.wall_x, surface=task.surface)
    default = PlantConfig(wall_x=PUMA_SITE.wall_x)
    import mujoco

    a = mujoco.MjModel.from_xml_string(build_mjcf(plane, robot))
    b = mujoco.MjModel.from_xml_string(build_mjcf(default, robot))
    for name in ("body_pos", "body_quat", "jnt_axis", "jnt_stiffness", "geom_size", "geom_pos"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_cli_simulate_task_and_tasks_and_schema(tmp_path: Path) -> None:
    exe = str(Path(sys.executable).with_name("forceguard"))
    done = subprocess.run([exe, "tasks", "--json"], capture_output=True, text=True, check=True)
    assert [t["name"] for t in json.loads(done.stdout)] == [
        "cylinder-line", "paper-circle", "polish-raster",
    ]  # fmt: skip
    schema = json.loads(subprocess.run([exe, "schema", "task"], capture_output=True,
                                       text=True, check=True).stdout)  # fmt: skip
    assert schema["additionalProperties"] is False and "surface" in schema["properties"]
    names = subprocess.run([exe, "schema", "--list"], capture_output=True, text=True,
                           check=True).stdout.split()  # fmt: skip
    assert {"task", "hazard", "safety-function", "fault-tree"} <= set(names)
    bad = subprocess.run([exe, "schema", "nothing"], capture_output=True, text=True, check=False)
    assert bad.returncode == 2 and "valid: " in bad.stderr
