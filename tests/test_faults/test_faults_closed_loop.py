"""Closed-loop fault scenarios, one per fault kind the single channel mitigates (seed 0).

(The kinds that need the monitoring channel: ``test_faults_two_channel.py``.)

With the default guard: detected within the scenario's budget, safe state reached, peak
contact force ≤ limit + stated overshoot, TCP speed ≤ limit + tolerance, no exception, no
non-finite torque, hazard absent. Without the guard: the same scenario shows the hazard.
"""

from __future__ import annotations

import pytest

from sim.faults.scenarios import SCENARIOS, guarded_ok, run_scenario

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("kind", sorted(k for k, s in SCENARIOS.items() if s.channels == 1))
def test_guard_mitigates_and_bare_shows_the_hazard(kind):
    sc = SCENARIOS[kind]
    bare = run_scenario(sc, guarded=False, seed=0)
    assert not bare.exception
    assert sc.hazard(bare), f"no hazard without the guard: {bare}"
    guarded = run_scenario(sc, guarded=True, seed=0)
    assert guarded_ok(sc, guarded) == [], guarded
    assert guarded.events and guarded.safe_state in sc.safe_states


def test_six_nominal_tasks_do_not_trip():
    from controllers import Puma560
    from controllers.schemes import SCHEMES, make_scheme
    from monitors import SafeState, default_monitors, guard
    from sim.loop import simulate
    from sim.plant import Plant, PlantConfig
    from sim.task import make_task

    robot, plant = Puma560(), Plant(PlantConfig())
    for scheme in SCHEMES:
        task = make_task(scheme)
        plant.reset(task.q0)
        g = guard(make_scheme(scheme, robot), default_monitors(robot), kinematics=robot)
        trace = simulate(plant, g, task, task.nominal_duration)
        assert g.events == [], (scheme, g.events[:3])
        assert g.safe_state == SafeState.RUN
        assert trace.nonfinite_torques == 0 and trace.controller_errors == 0
