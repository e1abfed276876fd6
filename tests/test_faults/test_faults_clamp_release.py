"""A wall moving into the tool while it presses on it: the stop must release, not clamp.

The ``wall_shift`` example of ``forceguard faults`` (dx = −5 cm toward the robot at 0.2 m/s
from t = 3 s; here the window is shortened to 0.6 s, the wall stops after 0.25 s anyway). The
stop it causes happens in contact; a stop that brakes (or holds) the arm there lets the wall
clamp the tool (measured with the release off: 280-290 N held). With the release
(``GuardConfig.contact_release``), the controlled stop backs the tool off first.
"""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from sim.faults.scenarios import FORCE_LIMIT, run_scenario

pytestmark = pytest.mark.slow

#: Allowed true force above the contact-force limit [N]: the fault scenarios' default
#: overshoot (``FaultScenario.force_overshoot``, UR e-Series tool-force tolerance).
OVERSHOOT = 25.0
#: A force still held at the end of the window above this is a clamp [N]: 2× the task's 15 N
#: set-point (the ``obstacle`` scenario's clamp criterion).
CLAMPED = 30.0


@dataclass(frozen=True)
class _WallIntoTool:
    """The example's fault at a fixed onset (a ``ScenarioLike`` for ``run_scenario``)."""

    scheme: str
    kind: str = "wall_shift"
    window: float = 0.6
    safe_states: tuple[str, ...] = ("STOP2", "STOP1", "STOP0")

    def spec(self, seed: int) -> tuple[str, float]:
        t0 = 3.0 + 0.1 * seed
        return f"wall_shift:dx=-0.05,speed=0.2@{t0:g}-{t0 + self.window:g}", t0

    def demand_spec(self, t0: float) -> str:
        """No demand: the fault itself is the hazard."""
        return ""


@pytest.mark.parametrize("scheme", ["modified-hybrid", "modified-admittance"])
def test_stop_in_contact_releases_the_wall_instead_of_clamping(scheme):
    sc = _WallIntoTool(scheme)
    released = run_scenario(sc, guarded=True, post=0.2)
    assert not released.exception and released.nonfinite_torques == 0
    assert released.events and released.safe_state in sc.safe_states
    assert released.peak_force <= FORCE_LIMIT + OVERSHOOT, released
    assert released.final_force <= CLAMPED, released
    # the same run with the release switched off: the stop clamps (the check can fail)
    clamped = run_scenario(sc, guarded=True, post=0.2, guard_options={"contact_release": False})
    assert clamped.peak_force > FORCE_LIMIT + OVERSHOOT or clamped.final_force > CLAMPED, clamped
