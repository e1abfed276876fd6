"""A new records folder for a user's cell: ``forceguard init DIR --robot NAME --task NAME``.

It writes, from forceguard's own assessment and the user's robot and task:

* ``analysis.yaml``: the system and scope of the cell (robot, task, force set-point), the
  operating modes, the monitors, the fault kinds and the occurrence table of forceguard's own,
  and one exposure task the user must estimate;
* ``functions/``: the safety functions of the default monitors, each with the limits the
  monitors enforce on this robot (its joint, speed and torque limits, the keep-in box and lever
  arm from its reach; see :mod:`sim.monitor_set`) stated explicitly;
* ``hazard-log/`` and ``requirements/``: the generic hazards of a force-controlled cell and one
  requirement each, every hazard ``status: draft`` with its fields to complete marked
  :data:`safety.validation.rules_draft.TO_COMPLETE`;
* ``hazop/``: a HAZOP study header; ``fmea/``: one row per component of the cell;
* ``tests/``: example hazard-trace checks running forceguard's fault scenarios on this robot
  with the monitors of this folder.

The result validates (``forceguard hazards validate --hazards DIR``: the drafts as warnings),
traces (``forceguard trace --hazards DIR --tests DIR/tests``) and reports.
"""

from __future__ import annotations

import datetime
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from controllers.robot.interface import Robot
from safety import store
from safety.records import Guideword
from safety.store import canonical
from safety.validation.rules_draft import TO_COMPLETE
from sim.errors import ConfigError
from sim.init_content import COMPONENTS, HAZARDS, check_file
from sim.monitor_set import monitor_set

#: The records folders a new assessment has, each with the ``_document.yaml`` of forceguard's.
FOLDERS = ("hazard-log", "requirements", "functions", "hazop", "fmea", "fault-trees")
#: Config fields a new assessment states explicitly, per monitor (robot- and cell-dependent).
_EXPLICIT = {
    "joint_speed": ("max_speed", "rad/s", "the robot's rated joint speeds ({robot})"),
    "torque_limit": ("max_torque", "N·m", "the robot's rated joint torques ({robot})"),
    "joint_limits": ("lower", "rad", "the robot's joint range ({robot})"),
    "workspace": ("lower", "m", "keep-in box from the reach of {robot}; TO COMPLETE: the cell"),
    "sensor_sanity": ("residual_reach", "m", "the reach of {robot}"),
}
_ALSO = {"joint_limits": ("upper",), "workspace": ("upper",)}
_DROPPED = {"joint_speed": "fraction_of_rated", "torque_limit": "fraction_of_rated"}


@dataclass(frozen=True)
class CellTask:
    """What a new assessment needs to know of the task.

    Attributes:
        name: The task's name.
        description: One sentence: the surface, the path, the force.
        force: The force set-point [N].
    """

    name: str
    description: str
    force: float


def resolve_task(spec: str, robot: Robot) -> CellTask:
    """The task ``spec`` names (a built-in task's name or a task file), placed for ``robot``.

    This is the one place ``forceguard init`` looks a task up: ``paper-circle`` is the paper's
    circle placed in the arm's reach; any other name or file is read by
    :func:`sim.tasks.load_task`.

    Raises:
        ConfigError: An unknown task name or a task file that does not load (the message lists
            the built-in names or names the file's field).
    """
    from sim.task import make_task

    if spec == "paper-circle":
        task = make_task("hybrid", robot=robot)
        return CellTask(
            "paper-circle",
            f"pressing a tool tip with {task.force:g} N on a rigid plane at x = "
            f"{task.wall_x:.3f} m (normal to base X) while drawing a {task.diameter:g} m circle "
            f"centred at (y, z) = ({task.center[0]:.3f}, {task.center[1]:.3f}) m, with approach "
            "and retract",
            float(task.force),
        )
    from sim.errors import SimError
    from sim.tasks import load_task
    from sim.tasks.spec import ConstantForce, RampForce

    try:
        loaded = load_task(spec)
    except SimError as exc:
        raise ConfigError("--task", spec, str(exc)) from None
    t = loaded.spec
    f = t.force
    force = (
        f.force
        if isinstance(f, ConstantForce)
        else max(f.start, f.end)
        if isinstance(f, RampForce)
        else max(s.force for s in f.segments)
    )
    kind = type(t.surface).__name__.lower()
    description = t.description or f"a {type(t.path).__name__.lower()} path on a {kind}"
    return CellTask(t.name, f"{description} (largest force {force:g} N)", float(force))


def _write(path: Path, data: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(canonical.emit(data), encoding="utf-8")


def _analysis(own: dict[str, Any], robot: Robot, task: CellTask) -> dict[str, Any]:
    data = dict(own)
    data["title"] = f"Safety assessment of the {robot.name} force-control cell ({task.name})"
    data["version"] = "0.1.0"
    data["system"] = (
        f"A {robot.name} arm under a forceguard position/force control scheme, wrapped in the "
        f"runtime safety monitors of this folder's safety functions (monitors.guard), "
        f"{task.description}. Control period 1 ms; a 6-axis force sensor at the tip."
    )
    data["scope"] = (
        "In scope: the control and monitoring software, the force sensor, encoders, drives and "
        "brakes, the communication link, the tool and the surface, in the operating modes "
        f"below. {TO_COMPLETE}: what is out of scope for this cell and who mitigates it; the "
        "persons at risk."
    )
    data["operating_modes"] = {k: v for k, v in own["operating_modes"].items() if k in (
        "approach", "contact", "retract", "standstill")}  # fmt: skip
    data["exposure"] = [
        {
            "id": "working_area_presence",
            "task": f"{TO_COMPLETE}: the task that brings a person into the working area",
            "persons": "Operator",
            "operating_modes": ["approach", "contact", "retract", "standstill"],
            "accesses_per_hour": 2.0,
            "duration_s": 60.0,
            "source": f"{TO_COMPLETE}: an access and task analysis of the cell",
            "assumption": True,
        }
    ]
    data.pop("sources", None)
    data["sources"] = list(own.get("sources", ()))
    return data


def _functions(robot: Robot, own: Path) -> dict[str, dict[str, Any]]:
    """The own safety functions, limits as the monitors enforce them on ``robot``."""
    records = store.load(own)
    configs = {m.monitor_id: getattr(m, "config", None) for m in monitor_set(robot, own)}
    out: dict[str, dict[str, Any]] = {}
    for sf in records.safety_functions:
        if not sf.active:
            continue
        data = canonical.parse((own / records.files[sf.uid]).read_text(encoding="utf-8"))
        mid = str(sf.monitor_id)
        params = [p for p in data["parameters"] if p["name"] != _DROPPED.get(mid)]
        if mid in _EXPLICIT:
            name, unit, source = _EXPLICIT[mid]
            for field in (name, *_ALSO.get(mid, ())):
                value = getattr(configs[mid], field)
                value = [float(v) for v in value] if isinstance(value, tuple) else float(value)
                params.append({"name": field, "value": value, "unit": unit,
                               "source": source.format(robot=robot.name)})  # fmt: skip
        data.update(revision=1, status="draft", parameters=params)
        data.pop("review", None)
        out[sf.uid] = data
    return out


def _links(uids: list[str]) -> list[dict[str, str]]:
    return [{"uid": u} for u in uids]


def init_records(folder: Path, robot: Robot, task: CellTask, *, own: Path | None = None) -> Path:
    """Write a new records folder for ``robot`` and ``task`` (see the module docstring).

    Args:
        folder: The new folder (must not exist or be empty).
        robot: The cell's arm.
        task: The cell's task (:func:`resolve_task`).
        own: The records to start from (default: forceguard's own).

    Returns:
        ``folder``.

    Raises:
        ConfigError: ``folder`` exists and is not empty.
    """
    if folder.exists() and any(folder.iterdir()):
        raise ConfigError("DIR", str(folder), "exists and is not empty; choose a new folder")
    own = own or Path(store.default_hazards_dir())
    own_analysis = canonical.parse((own / store.ANALYSIS_FILE).read_text(encoding="utf-8"))
    _write(folder / store.ANALYSIS_FILE, _analysis(own_analysis, robot, task))
    for sub in FOLDERS:
        (folder / sub).mkdir(parents=True, exist_ok=True)
        doc = own / sub / store.DOCUMENT_FILE
        (folder / sub / store.DOCUMENT_FILE).write_text(doc.read_text(encoding="utf-8"))
    functions = _functions(robot, own)
    served: dict[str, list[str]] = {uid: [] for uid in functions}
    for i, hz in enumerate(HAZARDS, start=1):
        hid, sid = f"HZ-{i:03d}", f"SR-{i:03d}"
        for uid in hz.functions:
            served[uid].append(hid)
        _write(folder / "hazard-log" / f"{hid}.yaml", hz.hazard_record(hid, task))
        _write(folder / "requirements" / f"{sid}.yaml", hz.requirement_record(sid, hid, task))
    sr_of = {f"HZ-{i:03d}": f"SR-{i:03d}" for i in range(1, len(HAZARDS) + 1)}
    for uid, data in functions.items():
        hazards = served[uid]
        data["hazards"] = _links(hazards)
        data["requirements"] = _links([sr_of[h] for h in hazards])
        _write(folder / "functions" / f"{uid}.yaml", data)
    today = datetime.date.today().isoformat()
    _write(folder / "hazop" / "HS-001.yaml", {
        "schema_version": "1", "uid": "HS-001", "revision": 1, "status": "draft",
        "active": True, "title": f"HAZOP of the {robot.name} force-control cell",
        "system": f"{robot.name}, {task.name}",
        "design_representation": f"{TO_COMPLETE}: the drawings and data flow, with revision",
        "design_intent": f"Follow the task's path with {task.force:g} N contact force, never "
        "exceeding the safety functions' limits, and stop safely on any fault.",
        "team": [{"name": TO_COMPLETE, "role": "HAZOP leader"}], "dates": [today],
        "elements": [{
            "name": "force_set_point",
            "description": "The contact force the task asks for, along the surface normal.",
            "characteristics": [{
                "name": "value",
                "intent": f"{task.force:g} N along the surface normal while in contact.",
                "not_meaningful": {g.value: f"{TO_COMPLETE}: a HAZOP entry for this deviation "
                                   "(hazop/HAZOP-NNN.yaml), or why it is not meaningful"
                                   for g in Guideword},
            }],
        }],
    })  # fmt: skip
    hazard_of = {c.hazard: f"HZ-{i:03d}" for i, c in enumerate(HAZARDS, start=1)}
    for i, comp in enumerate(COMPONENTS, start=1):
        _write(folder / "fmea" / f"FMEA-{i:03d}.yaml", comp.row(f"FMEA-{i:03d}", hazard_of))
    _stamp(folder)
    tests = folder / "tests"
    tests.mkdir(exist_ok=True)
    (tests / "test_cell_checks.py").write_text(check_file(robot.name, task.name), encoding="utf-8")
    return folder


def _stamp(folder: Path) -> None:
    """Stamp every link of the new records with its target's fingerprint; canonical files."""
    records = store.load(folder)
    if records.analysis is not None:
        store.write_record(folder / store.ANALYSIS_FILE, records.analysis)
    for uid, record in store.restamp(records).items():
        store.write_record(store.record_path(folder, records, uid), record)


__all__ = ["FOLDERS", "CellTask", "init_records", "resolve_task"]
