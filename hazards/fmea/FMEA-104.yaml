schema_version: '1'
uid: FMEA-104
revision: 1
status: proposed
active: true
title: Brake output stuck released
item: Brake outputs (2 channels)
function: Apply the holding brakes on a stop or power loss
failure_mode: One joint's brake output of one channel stuck released
causes:
- Welded relay contact
- Driver transistor shorted
local_effect: That channel cannot apply the joint's brake
next_higher_effect: With one channel only, the joint is not braked after power is removed
end_effect: Arm falls after a stop or a power loss
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
detection_method: Brake read-back (two-channel mode); the other brake channel applies the brake
prevention_controls: []
detection_controls:
- {uid: SF-DRIVE-FEEDBACK, fingerprint: traCsRxBvXv25M81B0DQaYl-hvrE2zH-vnwSm15HPQc}
faults:
- brake_not_holding
ratings:
  severity: 9
  occurrence: 3
  detection: 3
actions: []
action_status: none
