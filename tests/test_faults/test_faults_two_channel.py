"""The guard as the monitoring channel (``channels=2``): the second channel's and drives' faults.

Each kind that needs the monitoring channel shows its hazard without the guard and none with
the two-channel guard (detected and safe within its budgets, seed 0). The controller hang, the
stuck STO contact, the brake that does not hold and the second encoder's fault reach the safe
state within their budgets on every one of the six nominal tasks; the two-channel guard never
trips on them nominally; and a stop removes drive power through STO in the plant (read from
the plant's drive state, not from the commanded torque), even with one STO contact stuck.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from controllers.schemes import SCHEMES, make_scheme
from monitors import SafeState, guard
from sim.faults.scenarios import SCENARIOS, guarded_ok, run_scenario
from sim.loop import simulate
from sim.monitor_set import monitor_set
from sim.plant import Plant
from sim.task import make_task

pytestmark = pytest.mark.slow

TWO_CHANNEL = sorted(k for k, s in SCENARIOS.items() if s.channels == 2)
ON_EVERY_TASK = ("controller_hang", "sto_stuck", "brake_not_holding", "encoder2_offset")


def test_the_acceptance_kinds_need_the_monitoring_channel() -> None:
    assert set(ON_EVERY_TASK) < set(TWO_CHANNEL)
    assert {"torque_sensor_bias", "power_loss"} < set(TWO_CHANNEL)


@pytest.mark.parametrize("kind", TWO_CHANNEL)
def test_two_channel_guard_mitigates_and_bare_shows_the_hazard(kind: str) -> None:
    sc = SCENARIOS[kind]
    bare = run_scenario(sc, guarded=False, seed=0)
    assert not bare.exception
    assert sc.hazard(bare), f"no hazard without the guard: {bare}"
    guarded = run_scenario(sc, guarded=True, seed=0, channels=2)
    assert guarded_ok(sc, guarded) == [], guarded
    assert guarded.safe_state in sc.safe_states


@pytest.mark.parametrize("kind", ON_EVERY_TASK)
@pytest.mark.parametrize("scheme", [s for s in SCHEMES if s != "modified-hybrid"])
def test_safe_within_budget_on_the_other_nominal_tasks(kind: str, scheme: str) -> None:
    sc = dataclasses.replace(SCENARIOS[kind], scheme=scheme)
    guarded = run_scenario(sc, guarded=True, seed=0, channels=2)
    assert guarded_ok(sc, guarded) == [], guarded


def test_six_nominal_tasks_do_not_trip_the_monitoring_channel() -> None:
    plant = Plant()
    robot = plant.robot
    for scheme in SCHEMES:
        task = make_task(scheme)
        plant.reset(task.q0)
        g = guard(make_scheme(scheme, robot), monitor_set(robot, channels=2),
                  kinematics=robot, actuators=plant, channels=2)  # fmt: skip
        trace = simulate(plant, g, task, task.nominal_duration)
        assert g.events == [], (scheme, g.events[:3])
        assert g.safe_state == SafeState.RUN and plant.drive_powered
        assert trace.nonfinite_torques == 0 and trace.controller_errors == 0


def test_a_stop_removes_drive_power_through_sto_even_with_one_contact_stuck() -> None:
    # contact A stuck closed to the end of the run, an actuator running away from 0.1 s on
    sc = dataclasses.replace(SCENARIOS["sto_stuck"], window=math.inf)
    two = run_scenario(sc, guarded=True, seed=0, channels=2)
    assert two.safe_state == "STOP0" and not two.drive_powered_at_end  # contact B opened
    assert any(monitor == "drive_feedback" for _, monitor, _ in two.events)  # A is seen stuck
    one = run_scenario(sc, guarded=True, seed=0, channels=1)
    assert one.safe_state == "STOP0" and one.drive_powered_at_end  # A alone: power stays on
