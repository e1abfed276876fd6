"""Detection budgets from the hazard: the time to harm is the edge of the unguarded hazard."""

from __future__ import annotations

import dataclasses

import pytest

from monitors import Reaction
from sim.faults.budgets import RESOLUTION, stopping, time_to_harm
from sim.faults.scenarios import SCENARIOS, run_scenario

pytestmark = pytest.mark.slow


def test_time_to_harm_is_the_shortest_harmful_window() -> None:
    sc = SCENARIOS["torque_loss"]
    pst = time_to_harm(sc)
    assert pst is not None and 0.0 < pst <= sc.window
    at = run_scenario(dataclasses.replace(sc, window=pst), guarded=False)
    before = run_scenario(dataclasses.replace(sc, window=pst - RESOLUTION), guarded=False)
    assert sc.hazard(at) and not sc.hazard(before)


def test_a_category_0_stop_is_faster_than_a_category_1_stop() -> None:
    t0, d0 = stopping("modified-hybrid", Reaction.STOP0)
    t1, d1 = stopping("modified-hybrid", Reaction.STOP1)
    assert 0.0 < t0 < t1 and 0.0 <= d0 <= d1
