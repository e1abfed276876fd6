schema_version: '1'
uid: FMEA-106
revision: 1
status: proposed
active: true
title: Drive supply lost
item: Drive power supply
function: Power the joint drives
failure_mode: Supply lost while running
causes:
- Mains failure
- DC-bus fuse
- Supply contactor opens
local_effect: No motor torque
next_higher_effect: Arm unsupported unless the brakes are applied
end_effect: Arm falls
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
detection_method: 'Drive power read-back (two-channel mode): stop 0 applies both brake channels'
prevention_controls: []
detection_controls:
- {uid: SF-DRIVE-FEEDBACK, fingerprint: traCsRxBvXv25M81B0DQaYl-hvrE2zH-vnwSm15HPQc}
faults:
- power_loss
ratings:
  severity: 9
  occurrence: 5
  detection: 3
actions:
- Run the arm in the two-channel mode, whose power read-back applies both brake channels
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
