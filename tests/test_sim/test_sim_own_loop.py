"""A hand-written loop around the guard (the monitors page's example) cannot lose a stop.

The loop sends only ``g.compute``'s torque; the guard, given ``actuators=plant``, switches the
plant's safe torque off and brakes itself. After a category 1 stop the arm is held; the same
loop with a guard that has no actuators lets the tool fall (so the check can fail).
"""

from __future__ import annotations

import numpy as np
import pytest

from controllers import Wrench, make_scheme
from monitors import SafeState, default_monitors, guard
from sim.plant import Plant
from sim.task import make_task

pytestmark = pytest.mark.slow

#: Largest sink of the tool after a stop with the brakes applied [m] (the brakes' damping
#: lets the joints creep under gravity: 0.5 mm measured over 2 s).
HELD = 0.005
#: A fall: what the tool sinks without brakes is far more [m] (0.9 m measured).
FALLEN = 0.1
STOP_CYCLE = 2000


def _own_loop(plant: Plant, *, actuators: bool) -> tuple[object, float]:
    task = make_task("modified-hybrid")
    g = guard(
        make_scheme("modified-hybrid", plant.robot),
        default_monitors(plant.robot),
        kinematics=plant.robot,
        control_period=plant.control_period,
        actuators=plant if actuators else None,
    )
    plant.reset(task.q0)
    z_stop, lowest = np.nan, np.inf
    for k in range(2 * STOP_CYCLE):
        state, wrench = plant.state(), plant.wrench()
        if k == STOP_CYCLE:  # a 200 N reading across the wall: a category 1 stop
            wrench = Wrench(wrench.vector + np.array([0, 200, 0, 0, 0, 0]), stamp=wrench.stamp)
        plant.step(g.compute(state, task.reference(plant.time), wrench))
        if k == STOP_CYCLE:
            z_stop = plant.tool_position()[2]
        elif k > STOP_CYCLE:
            lowest = min(lowest, plant.tool_position()[2])
    return g, float(z_stop - lowest)


def test_the_arm_does_not_fall_after_a_category_1_stop() -> None:
    plant = Plant()
    g, sank = _own_loop(plant, actuators=True)
    assert g.safe_state == SafeState.STOP1  # type: ignore[attr-defined]
    assert g.events[0].reaction.name == "STOP1"  # type: ignore[attr-defined]
    assert not plant.drive_powered and plant.brakes_on  # the plant's own drive state
    assert sank < HELD


def test_without_actuators_the_same_loop_drops_the_arm() -> None:
    plant = Plant()
    _, sank = _own_loop(plant, actuators=False)
    assert plant.drive_powered and not plant.brakes_on
    assert sank > FALLEN
