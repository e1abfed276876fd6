"""What ``forceguard init`` writes: the generic hazards, components and checks of a cell.

The generic hazards of a force-controlled cell, each with the safety functions of the default
monitors that mitigate it and the fault kinds that create its cause in the simulator; the
components of the FMEA skeleton; and the example hazard-trace checks (a Python file).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from safety.validation.rules_draft import TO_COMPLETE

if TYPE_CHECKING:
    from sim.init_records import CellTask

_MODES = ["approach", "contact", "retract"]


@dataclass(frozen=True)
class GenericHazard:
    """A generic hazard of a force-controlled cell.

    Attributes:
        hazard: A short key (used by the FMEA rows).
        title: The hazard.
        harm: The harm.
        situation: The hazardous situation.
        causes: Typical causes.
        faults: Fault kinds that create a cause in the simulator.
        functions: Safety functions (uids) that mitigate it.
        requirement: The requirement's text ({force} is the task's set-point).
        check: The fault kind of its example check ("" for none).
    """

    hazard: str
    title: str
    harm: str
    situation: str
    causes: tuple[str, ...]
    faults: tuple[str, ...]
    functions: tuple[str, ...]
    requirement: str
    check: str = ""

    def hazard_record(self, uid: str, task: CellTask) -> dict[str, Any]:
        """The draft hazard record."""
        return {
            "schema_version": "1", "uid": uid, "revision": 1, "status": "draft",
            "active": True, "title": self.title, "harm": self.harm,
            "hazardous_situation": f"{self.situation} ({task.name})",
            "operating_modes": list(_MODES),
            "causes": [*self.causes, f"{TO_COMPLETE}: the causes particular to this cell"],
            "faults": list(self.faults), "verification": "simulation",
            "risk_before": {
                "severity": "S2", "frequency": "F1", "avoidance": "P2",
                "frequency_basis": "exposure", "exposure": "working_area_presence",
                "lowered": False,
                "justification": f"{TO_COMPLETE}: argue S, F (from the exposure task in "
                "analysis.yaml) and P for this cell, without the safety functions; S2 F1 P2 "
                "is the starting point of forceguard's own assessment.",
            },
        }  # fmt: skip

    def requirement_record(self, uid: str, hazard: str, task: CellTask) -> dict[str, Any]:
        """The requirement that the hazard's safety functions implement."""
        return {
            "schema_version": "1", "uid": uid, "revision": 1, "status": "draft",
            "active": True, "title": f"Mitigate: {self.title}",
            "text": self.requirement.format(force=task.force),
            "rationale": f"The hazard {hazard} of the starter hazard log.",
            "hazards": [{"uid": hazard}], "verification": "test",
            "acceptance": "The example check in tests/ passes, and fails with the safety "
            "functions switched off (forceguard trace --mutate).",
        }  # fmt: skip


HAZARDS: tuple[GenericHazard, ...] = (
    GenericHazard(
        "force",
        "Excessive contact force on the tool or a body part",
        "Crushing or bruising of a hand between the tool and the surface.",
        "The contact force rises above the permissible force while a person touches the part",
        ("Surface closer than planned or moving into the tool", "Force sensor reading low"),
        ("wall_shift", "force_gain"),
        ("SF-CONTACT-FORCE", "SF-FORCE-RATE", "SF-SENSOR-SANITY", "SF-FORCE-CROSS"),
        "The guarded controller shall stop the arm before the true contact force exceeds the "
        "contact-force limit plus its tolerance (the task presses {force:g} N).",
        "wall_shift",
    ),
    GenericHazard(
        "impact",
        "Impact at the contact onset or against an obstacle",
        "Impact injury to a hand or arm in the path.",
        "The tool meets the surface or an obstacle at speed",
        ("Surface met earlier than planned", "An obstacle or a body part in the path"),
        ("obstacle",),
        ("SF-CONTACT-FORCE", "SF-FORCE-RATE"),
        "The guarded controller shall cut off an impact force within the contact-force "
        "function's response time.",
    ),
    GenericHazard(
        "motion",
        "Unintended motion or overspeed of the tool or the elbow",
        "Impact injury from the moving arm.",
        "The arm moves faster than the speed limits while a person is near it",
        ("A drive adds a runaway torque", "An encoder offset"),
        ("torque_runaway", "encoder_offset"),
        (
            "SF-TCP-SPEED",
            "SF-JOINT-SPEED",
            "SF-ELBOW-SPEED",
            "SF-TORQUE-LIMIT",
            "SF-ENCODER-CROSS",
            "SF-DRIVE-FEEDBACK",
        ),
        "The guarded controller shall stop the arm before the tool, elbow or joint speeds "
        "exceed their limits plus tolerance.",
        "torque_runaway",
    ),
    GenericHazard(
        "position",
        "Loss of position control: the tool leaves its path",
        "Impact or crushing by the tool away from the planned path.",
        "The tool departs from the reference while the arm is powered",
        ("Reference frozen or jumping", "Contact lost", "Unexpected payload"),
        ("reference_freeze", "wall_removed", "payload"),
        ("SF-CART-ERROR", "SF-JOINT-ERROR", "SF-IK-JUMP", "SF-SINGULARITY"),
        "The guarded controller shall stop the arm when the tool's position error exceeds the "
        "Cartesian or joint error bound.",
    ),
    GenericHazard(
        "range",
        "Motion beyond the joint range or out of the cell",
        "Crushing between the arm and the cell's surroundings.",
        "The arm leaves its joint range or the keep-in region of the cell",
        ("Runaway torque near a joint limit", "A path planned outside the cell"),
        ("torque_runaway",),
        ("SF-JOINT-LIMITS", "SF-WORKSPACE"),
        "The guarded controller shall stop the arm before a joint leaves its range minus the "
        "margin or the tool leaves the keep-in box.",
    ),
    GenericHazard(
        "data",
        "The controller acts on invalid data or on lost control cycles",
        "Uncontrolled motion: impact or crushing.",
        "The loop runs on non-finite values or on a stale command",
        ("Non-finite sensor values", "Lost packets on the control link"),
        ("force_nan", "packet_loss"),
        ("SF-FINITE", "SF-WATCHDOG"),
        "The guarded controller shall stop the arm on any non-finite input or after the "
        "tolerated number of missed control cycles.",
        "packet_loss",
    ),
    GenericHazard(
        "presence",
        "A person in the working area during a stop or at full speed",
        "Impact or crushing of a person who entered the cell.",
        "The arm restarts after a protective stop without a reset, or moves above the reduced "
        "speed while a person is present",
        ("Guard door opened and closed", "A person enters during the task"),
        ("stop_demand", "presence"),
        ("SF-STOP-INPUT", "SF-REDUCED-SPEED"),
        "The guarded controller shall stop on the protective-stop input and stay stopped until "
        "an explicit reset, and keep the tool at the reduced speed while a person is present.",
    ),
    GenericHazard(
        "config",
        "The guard runs a monitor set that differs from these records",
        "Any harm a weakened or removed monitor lets through.",
        "A limit raised or a monitor removed after the set was built from the records",
        ("Configuration edited by hand", "A stale build"),
        ("config_tamper",),
        ("SF-PARAM-INTEGRITY",),
        "The guard shall refuse a monitor set that differs from the records' safety "
        "functions, naming each difference.",
    ),
)


@dataclass(frozen=True)
class Component:
    """One component of the FMEA skeleton.

    Attributes:
        item: The component.
        function: What it does.
        failure_mode: Its generic dangerous failure mode.
        hazard: The key of the generic hazard it leads to.
        control: The safety function that detects it.
        fault: The fault kind that simulates it.
    """

    item: str
    function: str
    failure_mode: str
    hazard: str
    control: str
    fault: str

    def row(self, uid: str, hazard_of: dict[str, str]) -> dict[str, Any]:
        """The FMEA row (draft)."""
        return {
            "schema_version": "1", "uid": uid, "revision": 1, "status": "draft",
            "active": True, "title": f"{self.item}: {self.failure_mode}", "item": self.item,
            "function": self.function, "failure_mode": self.failure_mode,
            "causes": [f"{TO_COMPLETE}: the causes for this cell's {self.item.lower()}"],
            "local_effect": f"{TO_COMPLETE}: the local effect",
            "next_higher_effect": f"{TO_COMPLETE}: the effect on the control loop",
            "end_effect": f"{TO_COMPLETE}: the effect on the person",
            "hazards": [{"uid": hazard_of[self.hazard]}],
            "detection_method": f"The safety function {self.control}",
            "prevention_controls": [], "detection_controls": [{"uid": self.control}],
            "faults": [self.fault],
            "ratings": {"severity": 9, "occurrence": 5, "detection": 5},
            "actions": [], "action_status": "none",
        }  # fmt: skip


COMPONENTS: tuple[Component, ...] = (
    Component("Force/torque sensor", "Measure the contact wrench at the tool tip",
              "Reads low (gain error)", "force", "SF-SENSOR-SANITY", "force_gain"),
    Component("Joint encoders", "Measure the joint positions",
              "Offset", "motion", "SF-TCP-SPEED", "encoder_offset"),
    Component("Servo drives", "Deliver the commanded joint torques",
              "Runaway torque", "motion", "SF-TORQUE-LIMIT", "torque_runaway"),
    Component("Communication link", "Carry commands and measurements every cycle",
              "Packets lost", "data", "SF-WATCHDOG", "packet_loss"),
    Component("Control computer", "Run the controller and the guard",
              "Non-finite values in the loop", "data", "SF-FINITE", "force_nan"),
)  # fmt: skip


_CHECKS_HEAD = '''"""Example hazard-trace checks of this cell: forceguard's scenarios on {robot}.

Each check runs one fault scenario (``sim.faults.scenarios``) guarded by the monitors this
folder's safety functions define, and states the scenario's hazard as the promise. With
``forceguard trace --mutate`` the monitors of the marked requirement are left out, and the
promise must break. Edit the scenarios, seeds and promises to match your cell ({task}).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from safety.pytest_plugin import promise
from sim.faults.scenarios import SCENARIOS, run_scenario
from sim.monitor_set import monitor_set
from sim.workspace import arm

RECORDS = Path(__file__).resolve().parents[1]
ROBOT = "{robot}"


def _guarded(kind: str, mitigation: Any, seed: int = 0) -> Any:
    monitors = list(monitor_set(arm(ROBOT), RECORDS))
    kept = mitigation.apply(monitors)
    without = tuple(m.monitor_id for m in monitors if m not in kept)
    return run_scenario(
        kind, guarded=True, seed=seed, without=without, robot=ROBOT, hazards=RECORDS
    )
'''

_CHECK = '''

@pytest.mark.hazard("{hazard}")
@pytest.mark.requirement("{requirement}@1")
def test_{kind}_does_not_lead_to_the_hazard(mitigation: Any) -> None:
    """{title}: the {kind} scenario, guarded."""
    outcome = _guarded("{kind}", mitigation)
    scenario = SCENARIOS["{kind}"]
    promise(
        not scenario.hazard(outcome),
        f"{{scenario.hazard_text}} (peak force {{outcome.peak_force:.0f}} N, peak TCP speed "
        f"{{outcome.peak_tcp_speed:.2f}} m/s)",
    )
'''


def check_file(robot: str, task: str) -> str:
    """The example checks' Python source for ``robot`` and ``task``."""
    text = _CHECKS_HEAD.format(robot=robot, task=task)
    for i, hz in enumerate(HAZARDS, start=1):
        if hz.check:
            text += _CHECK.format(
                hazard=f"HZ-{i:03d}", requirement=f"SR-{i:03d}", kind=hz.check, title=hz.title
            )
    return text


__all__ = ["COMPONENTS", "HAZARDS", "Component", "GenericHazard", "check_file"]
