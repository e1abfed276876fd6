"""Any built-in arm in the plant, the task and the CLI: ``--robot NAME``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from controllers import robot
from controllers.schemes.factory import SCHEMES
from safety.cli import main
from sim.monitor_set import monitor_set
from sim.task import BRANCH_HINT, make_task
from sim.workspace import LIMIT_MARGIN, PUMA_SITE, find_site, site_for

#: The paper's nominal figures the modified admittance and hybrid schemes must meet.
MAX_RMS_FORCE_ERROR = 1.0  # [N]
MAX_RMS_RADIAL_ERROR = 2e-3  # [m]
#: A short run: settle, ramp and 1.5 s at full speed (the steady part the figures measure).
SHORT = "3.0"
#: Jacobian condition number a found site may reach along the largest circle [-] (the
#: Puma's paper site reaches 9.2).
MAX_CONDITION = 12.0
#: Grid step of the stretched-elbow search [rad] (0.25°).


def test_the_puma_keeps_the_papers_site_and_start() -> None:
    puma = robot("puma560")
    assert site_for(puma) is PUMA_SITE
    assert (PUMA_SITE.wall_x, PUMA_SITE.center) == (0.61, (-0.15, 0.60))
    np.testing.assert_array_equal(PUMA_SITE.hint, BRANCH_HINT)
    for family in ("impedance", "admittance", "hybrid"):
        np.testing.assert_array_equal(make_task(family, robot=puma).q0, make_task(family).q0)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["ur5e", "kr6r700sixx"])
def test_a_found_site_is_regular_and_inside_the_limits(name: str) -> None:
    arm = robot(name)
    site = find_site(arm)
    assert site.condition <= MAX_CONDITION
    for family in ("impedance", "admittance", "hybrid"):
        task = make_task(family, robot=arm)
        assert task.wall_x == site.wall_x and task.center == site.center
        assert arm.limits.within(task.q0, margin=LIMIT_MARGIN)


def test_guard_monitors_build_for_every_built_in_arm() -> None:
    for name in ("puma560", "ur5e", "kr6r700sixx"):
        arm = robot(name)
        ids = [m.monitor_id for m in monitor_set(arm)]
        assert "singularity" in ids and len(ids) == len(set(ids))


def _simulate(
    name: str, scheme: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> dict[str, Any]:
    argv = ["simulate", "--robot", name, "--scheme", scheme, "--duration", SHORT, "--json"]
    assert main([*argv, "--out", str(tmp_path)]) == 0
    metrics: dict[str, Any] = json.loads(capsys.readouterr().out)
    return metrics


def test_simulate_ur5e_modified_hybrid_meets_the_nominal_figures(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    m = _simulate("ur5e", "modified-hybrid", tmp_path, capsys)
    assert m["robot"] == "ur5e" and not m["diverged"]
    assert m["rms_force_error_n"] <= MAX_RMS_FORCE_ERROR
    assert m["rms_radial_error_m"] <= MAX_RMS_RADIAL_ERROR


@pytest.mark.slow
@pytest.mark.parametrize("scheme", SCHEMES)
def test_kr6_runs_every_scheme_and_the_modified_ones_meet_the_figures(
    scheme: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    m = _simulate("kr6r700sixx", scheme, tmp_path, capsys)
    assert not m["diverged"] and m["contact_fraction"] == 1.0
    if scheme in ("modified-admittance", "modified-hybrid"):
        assert m["rms_force_error_n"] <= MAX_RMS_FORCE_ERROR
        assert m["rms_radial_error_m"] <= MAX_RMS_RADIAL_ERROR


@pytest.mark.slow
def test_a_sweep_sample_runs_on_the_named_arm() -> None:
    from sim.campaign import Sample, run_sample

    r = run_sample(Sample(0, "modified-hybrid", "push", 0, 0, 0, robot="ur5e"))
    assert r["robot"] == "ur5e" and r["in_workspace"] and r["converged"]
    assert "robot" not in run_sample(Sample(0, "modified-hybrid", "push", 0, 0, 0))


def test_faults_lists_the_examples_for_the_named_arm(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["faults", "--robot", "ur5e"]) == 0
    examples = [ln for ln in capsys.readouterr().out.splitlines() if "example:" in ln]
    assert examples and all("forceguard simulate --robot ur5e --scheme" in ln for ln in examples)
    assert main(["faults"]) == 0
    assert "--robot" not in capsys.readouterr().out


def test_torque_saturation_acts_on_the_plant_arms_limits() -> None:
    from types import SimpleNamespace

    from sim.faults import FaultSet

    limits = robot("ur5e").limits.torque
    faults = FaultSet(["torque_saturation:fraction=0.5@0-1"])
    faults.plant(0.5, SimpleNamespace(torque_limits=limits))  # type: ignore[arg-type]
    out = faults.command(0.5, 1e3 * np.ones(6))
    np.testing.assert_array_equal(out, 0.5 * limits)


#: Agreement of the plant's tool site with the arm's forward kinematics [m] (both evaluate the
#: same chain in double precision; 1e-9 leaves room for round-off over six joints).
TOOL_POSE_ATOL = 1e-9


@pytest.mark.parametrize("name", ["puma560", "puma560-paper"])
def test_a_zero_tool_offset_is_a_valid_arm_in_the_closed_loop(name: str) -> None:
    from controllers.schemes.factory import make_scheme
    from sim.loop import simulate
    from sim.metrics import compute_metrics
    from sim.workspace import scheme_settings, setup

    arm = robot(name, tool_offset=0.0)
    plant, task = setup("modified-hybrid", arm)
    assert site_for(arm) != PUMA_SITE  # the paper's site is for the built-in 0.1 m tool
    controller: Any = make_scheme("modified-hybrid", plant.robot, **scheme_settings(task))
    trace = simulate(plant, controller, task, 0.8)  # the found site's approach: 0.5 s
    np.testing.assert_allclose(
        trace.tool_pos[0], arm.fk(trace.q[1])[:3, 3], atol=TOOL_POSE_ATOL, rtol=0.0
    )
    m = compute_metrics(trace, task)
    assert not m["diverged"] and m["time_to_contact_s"] is not None
