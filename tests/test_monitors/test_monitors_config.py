"""Every invalid gain or limit gets its dedicated error naming the field and the valid range."""

from __future__ import annotations

import math

import pytest

from monitors import (
    CartesianErrorConfig,
    ContactForceConfig,
    ContactNotPermitted,
    ForceRateConfig,
    GuardConfig,
    IkJumpConfig,
    InvalidDuration,
    InvalidLimit,
    InvalidReaction,
    InvalidScale,
    InvalidTolerance,
    JointErrorConfig,
    JointLimitsConfig,
    JointSpeedConfig,
    MonitorConfigError,
    MonitorsError,
    PointSpeedConfig,
    Reaction,
    SensorSanityConfig,
    SingularityConfig,
    TorqueLimitConfig,
    UnknownPreset,
    WatchdogConfig,
    WorkspaceConfig,
    body_region_force,
)

SIX = (1.0,) * 6

BAD = [
    (ContactForceConfig, {"max_force": 0.0}, InvalidLimit, "max_force"),
    (ContactForceConfig, {"max_force": math.nan}, InvalidLimit, "max_force"),
    (ContactForceConfig, {"tolerance": 200.0}, InvalidTolerance, "tolerance"),
    (ContactForceConfig, {"tolerance": -1.0}, InvalidTolerance, "tolerance"),
    (ContactForceConfig, {"max_axis": (10.0, 10.0)}, InvalidLimit, "max_axis"),
    (ContactForceConfig, {"limit_scale": 0.0}, InvalidScale, "limit_scale"),
    (ContactForceConfig, {"limit_scale": 1.5}, InvalidScale, "limit_scale"),
    (ContactForceConfig, {"stop": Reaction.LIMIT}, InvalidReaction, "stop"),
    (ForceRateConfig, {"max_rate": -5.0}, InvalidLimit, "max_rate"),
    (CartesianErrorConfig, {"max_position": math.inf}, InvalidLimit, "max_position"),
    (CartesianErrorConfig, {"orientation_tolerance": 1.0}, InvalidTolerance, "orientation"),
    (JointErrorConfig, {"unreachable": Reaction.PASS}, InvalidReaction, "unreachable"),
    (JointSpeedConfig, {"max_speed": (1.0,) * 5}, InvalidLimit, "max_speed"),
    (JointSpeedConfig, {"max_speed": (*SIX[:5], -1.0)}, InvalidLimit, "max_speed[5]"),
    (PointSpeedConfig, {"max_speed": 0.0}, InvalidLimit, "max_speed"),
    (PointSpeedConfig, {"tolerance": 2.0}, InvalidTolerance, "tolerance"),
    (JointLimitsConfig, {"lower": SIX, "upper": SIX}, InvalidLimit, "upper[0]"),
    (TorqueLimitConfig, {"max_torque": SIX, "max_saturated_cycles": 0}, InvalidLimit, "cycles"),
    (TorqueLimitConfig, {"max_torque": (*SIX[:5], 0.0)}, InvalidLimit, "max_torque[5]"),
    (SensorSanityConfig, {"stale_deadline": 0.0}, InvalidDuration, "stale_deadline"),
    (SensorSanityConfig, {"frozen_cycles": 1}, InvalidLimit, "frozen_cycles"),
    (SingularityConfig, {"min_wrist": -0.1}, InvalidLimit, "min_wrist"),
    (IkJumpConfig, {"max_jump": 0.0}, InvalidLimit, "max_jump"),
    (WatchdogConfig, {"max_missed": -1}, InvalidLimit, "max_missed"),
    (WatchdogConfig, {"max_missed": True}, InvalidLimit, "max_missed"),
    (WorkspaceConfig, {"planes": ((2.0, 0.0, 0.0, 1.0),)}, InvalidLimit, "planes[0]"),
    (WorkspaceConfig, {"lower": (0.0, 0.0, 0.0), "upper": (0.05, 1, 1)}, InvalidLimit, "upper"),
    (GuardConfig, {"control_period": 0.0}, InvalidDuration, "control_period"),
    (GuardConfig, {"max_release": 1.0}, InvalidLimit, "max_release"),
    (GuardConfig, {"contact_release": 1}, InvalidLimit, "contact_release"),
    (GuardConfig, {"suspect_hold_tolerance": 0.0}, InvalidLimit, "suspect_hold_tolerance"),
    (GuardConfig, {"suspect_hold_tolerance": 0.06}, InvalidLimit, "suspect_hold_tolerance"),
    (SensorSanityConfig, {"residual_contact_force": 0.0}, InvalidLimit, "residual_contact_force"),
    (
        SensorSanityConfig,
        {"residual_contact_stop": Reaction.LIMIT},
        InvalidReaction,
        "residual_contact_stop",
    ),
]


@pytest.mark.parametrize(("cls", "kwargs", "error", "field"), BAD)
def test_invalid_value_names_field_and_range(cls, kwargs, error, field):
    full = dict(kwargs)
    if cls is JointSpeedConfig and "max_speed" not in full:
        full["max_speed"] = SIX
    with pytest.raises(error) as info:
        cls(**full)
    err = info.value
    assert isinstance(err, MonitorConfigError)
    assert isinstance(err, MonitorsError)
    assert isinstance(err, ValueError)
    assert field in err.field
    assert cls.__name__ in str(err)
    assert "must be" in str(err)


def test_iso_ts_15066_presets():
    assert body_region_force("hand_fingers") == 140.0
    assert body_region_force("hand_fingers", "transient") == 280.0
    assert body_region_force("abdomen") == 110.0
    assert ContactForceConfig.for_body_region("chest", "transient").max_force == 280.0
    for region in ("face", "skull_forehead"):
        with pytest.raises(ContactNotPermitted, match=r"A\.3\.2"):
            body_region_force(region, "transient")
    with pytest.raises(UnknownPreset, match="hand_fingers"):
        body_region_force("elbow_pit")
    with pytest.raises(UnknownPreset, match="quasi_static"):
        body_region_force("chest", "impact")  # type: ignore[arg-type]


def test_reduced_speed_preset_is_250_mm_per_s():
    assert PointSpeedConfig.reduced().max_speed == pytest.approx(0.250, abs=1e-12)


def test_monitor_ids_and_safety_functions_match_the_contract(robot):
    from monitors import SAFETY_FUNCTIONS, default_monitors

    contract = {
        "finite_values": "SF-FINITE", "contact_force": "SF-CONTACT-FORCE",
        "force_rate": "SF-FORCE-RATE", "cartesian_error": "SF-CART-ERROR",
        "joint_error": "SF-JOINT-ERROR", "joint_speed": "SF-JOINT-SPEED",
        "tcp_speed": "SF-TCP-SPEED", "elbow_speed": "SF-ELBOW-SPEED",
        "joint_limits": "SF-JOINT-LIMITS", "torque_limit": "SF-TORQUE-LIMIT",
        "sensor_sanity": "SF-SENSOR-SANITY", "singularity": "SF-SINGULARITY",
        "ik_jump": "SF-IK-JUMP", "watchdog": "SF-WATCHDOG", "workspace": "SF-WORKSPACE",
        "stop_input": "SF-STOP-INPUT", "reduced_speed": "SF-REDUCED-SPEED",
        "parameter_integrity": "SF-PARAM-INTEGRITY",
    }  # fmt: skip
    assert contract == SAFETY_FUNCTIONS
    mons = default_monitors(robot)  # the built-in set: no records, so nothing to audit against
    runtime = {k: v for k, v in contract.items() if k != "parameter_integrity"}
    assert {m.monitor_id: m.safety_function_id for m in mons} == runtime
    assert mons[0].monitor_id == "finite_values"
