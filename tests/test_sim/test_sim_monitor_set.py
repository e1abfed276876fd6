"""The monitor set built from a records folder: the records' limits, and nothing else.

A changed limit in a copy of the records is the limit the guard enforces; a record that cannot
configure its monitor is refused naming file, record and field; a set changed after it was
built is refused by the guard (parameter integrity).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import Puma560, make_scheme
from monitors import ParameterIntegrityError, guard, limits_fingerprint
from safety import store
from safety.cli import main
from sim.cli_simulate import run_scheme
from sim.faults.spec import FaultSpecError
from sim.faults.tamper import Tamper, parse_tamper, tamper
from sim.monitor_set import INTEGRITY, MonitorSetError, monitor_set

ROBOT = Puma560()
OWN = Path(store.default_hazards_dir())
#: A contact-force limit below the nominal circle's 15 N set-point [N], and its tolerance.
LOW_FORCE_LIMIT = 12.0
LOW_FORCE_TOLERANCE = 2.0


def _copy(tmp_path: Path) -> Path:
    dst = tmp_path / "hazards"
    shutil.copytree(OWN, dst)
    return dst


def _set_parameter(folder: Path, uid: str, name: str, value: float) -> None:
    path = folder / "functions" / f"{uid}.yaml"
    data = store.parse(path.read_text(encoding="utf-8"))
    for p in data["parameters"]:
        if p["name"] == name:
            p["value"] = value
    path.write_text(store.emit(data), encoding="utf-8")


def _config(mset: object, monitor_id: str) -> object:
    return next(m for m in mset if m.monitor_id == monitor_id).config  # type: ignore[attr-defined]


def test_the_set_carries_every_record_limit_and_the_integrity_monitor_last() -> None:
    mset = monitor_set(ROBOT, channels=2)
    records = store.load(OWN)
    active = {f.monitor_id for f in records.safety_functions if f.active and f.monitor_id}
    assert {m.monitor_id for m in mset} == active
    channel_checks = {"encoder_cross", "force_cross", "drive_feedback"}  # two-channel mode only
    assert {m.monitor_id for m in monitor_set(ROBOT)} == active - channel_checks
    assert mset.monitors[0].monitor_id == "finite_values"
    assert mset.monitors[-1].monitor_id == INTEGRITY
    sf = records.safety_function("SF-CONTACT-FORCE")
    stated = {p.name: p.value for p in sf.parameters}
    assert _config(mset, "contact_force").max_force == stated["max_force"]  # type: ignore[attr-defined]
    assert mset.fingerprint == limits_fingerprint(mset.limits)
    assert monitor_set(ROBOT, channels=2).fingerprint == mset.fingerprint  # stable across builds


def test_robot_limits_come_from_the_robot_and_reduced_speed_from_the_record() -> None:
    mset = monitor_set(ROBOT, reduced_speed=True)
    speeds = _config(mset, "joint_speed").max_speed  # type: ignore[attr-defined]
    assert speeds == tuple(float(v) for v in ROBOT.limits.velocity)
    assert _config(mset, "tcp_speed").max_speed == 0.25  # type: ignore[attr-defined]


def test_a_changed_limit_in_a_copy_of_the_records_is_the_limit_the_guard_enforces(
    tmp_path: Path,
) -> None:
    own = run_scheme("modified-hybrid", None, duration=1.5, use_guard=True)
    assert own["safe_state"] == "RUN"
    copy = _copy(tmp_path)
    _set_parameter(copy, "SF-CONTACT-FORCE", "max_force", LOW_FORCE_LIMIT)
    _set_parameter(copy, "SF-CONTACT-FORCE", "tolerance", LOW_FORCE_TOLERANCE)
    assert _config(monitor_set(ROBOT, copy), "contact_force").max_force == LOW_FORCE_LIMIT  # type: ignore[attr-defined]
    assert monitor_set(ROBOT, copy).fingerprint != monitor_set(ROBOT).fingerprint
    out = tmp_path / "out"
    code = main([
        "simulate", "--scheme", "modified-hybrid", "--duration", "1.5", "--guard",
        "--hazards", str(copy), "--out", str(out), "--json",
    ])  # fmt: skip
    assert code == 0
    metrics = json.loads((out / "modified-hybrid" / "metrics.json").read_text())
    assert metrics["safe_state"].startswith("STOP")
    first = metrics["events"][0]
    assert first["monitor_id"] == "contact_force"
    assert first["limit"] == pytest.approx(LOW_FORCE_LIMIT, abs=1e-9)


def test_a_parameter_that_is_not_a_limit_is_refused_naming_file_record_and_field(
    tmp_path: Path,
) -> None:
    copy = _copy(tmp_path)
    path = copy / "functions" / "SF-FORCE-RATE.yaml"
    data = store.parse(path.read_text(encoding="utf-8"))
    data["parameters"].append({"name": "max_rat", "value": 1.0, "unit": "N/s", "source": "typo"})
    path.write_text(store.emit(data), encoding="utf-8")
    with pytest.raises(
        MonitorSetError,
        match=r"SF-FORCE-RATE\.yaml \[SF-FORCE-RATE\] "
        r"parameters\.max_rat: not a limit of monitor 'force_rate'.*max_rate",
    ):
        monitor_set(ROBOT, copy)


def test_a_limit_the_monitor_refuses_is_refused_naming_the_record(tmp_path: Path) -> None:
    copy = _copy(tmp_path)
    _set_parameter(copy, "SF-TCP-SPEED", "max_speed", -1.0)
    with pytest.raises(MonitorSetError, match=r"\[SF-TCP-SPEED\] parameters: .*max_speed"):
        monitor_set(ROBOT, copy)


@settings(max_examples=20, deadline=None)
@given(
    monitor=st.sampled_from(["contact_force", "force_rate", "tcp_speed", "workspace"]),
    factor=st.floats(1.001, 10.0),
)
def test_the_guard_refuses_a_set_with_a_limit_raised(monitor: str, factor: float) -> None:
    mset = monitor_set(ROBOT)
    field = {"contact_force": "max_force", "force_rate": "max_rate", "tcp_speed": "max_speed",
             "workspace": "tolerance"}[monitor]  # fmt: skip
    tampered = tamper(mset, Tamper(monitor, field, factor))
    with pytest.raises(ParameterIntegrityError, match=rf"{monitor}\.{field} = .*the records state"):
        guard(make_scheme("modified-hybrid", ROBOT), tampered, kinematics=ROBOT)


def test_the_guard_refuses_a_set_with_a_monitor_removed_and_accepts_the_set_as_built() -> None:
    mset = monitor_set(ROBOT)
    guard(make_scheme("modified-hybrid", ROBOT), mset, kinematics=ROBOT)  # as built: accepted
    with pytest.raises(ParameterIntegrityError, match=r"monitor 'watchdog' removed"):
        guard(make_scheme("modified-hybrid", ROBOT), tamper(mset, Tamper("watchdog")),
              kinematics=ROBOT)  # fmt: skip


@pytest.mark.parametrize(
    ("spec", "field"),
    [("config_tamper", "action"), ("config_tamper:raise=contact_force", "raise"),
     ("config_tamper:raise=a.b,factor=-1", "factor"), ("wall_shift:dx=1", "kind")],
)  # fmt: skip
def test_bad_tamper_specs_are_refused_naming_the_field(spec: str, field: str) -> None:
    with pytest.raises(FaultSpecError) as info:
        parse_tamper(spec)
    assert info.value.field == field
    assert parse_tamper("config_tamper:remove=watchdog") == Tamper("watchdog")


def test_a_campaign_with_other_records_names_them_and_their_fingerprint(tmp_path: Path) -> None:
    from sim.evidence import META, run_evidence

    copy = _copy(tmp_path)
    _set_parameter(copy, "SF-TCP-SPEED", "max_speed", 1.2)
    out = tmp_path / "campaign"
    data = run_evidence(out, kinds=["force_nan"], seeds=[0], commit="0123abc", hazards=copy)
    meta = json.loads((out / META).read_text())
    assert meta["hazards"] == str(copy)
    assert meta["monitor_set_fingerprint"] == monitor_set(ROBOT, copy).fingerprint
    assert meta["monitor_set_fingerprint"] != monitor_set(ROBOT).fingerprint
    assert data["fault_kinds"]["force_nan"]["injected"] == 1
