schema_version: '1'
uid: FMEA-001
revision: 1
status: proposed
active: true
title: '6-axis force/torque sensor at the tool tip: Output frozen at the last value'
item: 6-axis force/torque sensor at the tool tip
function: Measure the contact wrench on the tool in the base frame at 1 kHz
failure_mode: Output frozen at the last value
causes:
- Sensor electronics lock-up
- Driver thread blocked
local_effect: Force reading constant
next_higher_effect: Force loop acts on a constant value
end_effect: Real contact force drifts without bound
hazards:
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
detection_method: Frozen-signal and stale-sample checks
prevention_controls:
- Sensor with watchdog-supervised interface
detection_controls:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- force_freeze
ratings:
  severity: 9
  occurrence: 3
  detection: 3
actions: []
action_status: none
