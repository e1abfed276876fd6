schema_version: '1'
uid: FMEA-102
revision: 1
status: proposed
active: true
title: 'Joint torque sensors: bias'
item: Joint torque sensors (6)
function: Give the monitoring channel a force estimate diverse from the flange sensor
failure_mode: Bias on one joint's torque
causes:
- Strain-gauge drift
- Amplifier offset
local_effect: Torque-based force estimate wrong
next_higher_effect: A later force-sensor fault would not be caught by comparison
end_effect: Excess contact force after a second fault
hazards:
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
detection_method: Force cross-monitoring (two-channel mode)
prevention_controls: []
detection_controls:
- {uid: SF-FORCE-CROSS, fingerprint: eNMOUwDqrnd3lWzsxJ_BIFaMOMj23NoBC5NA2bzupMo}
faults:
- torque_sensor_bias
ratings:
  severity: 8
  occurrence: 3
  detection: 3
actions: []
action_status: none
