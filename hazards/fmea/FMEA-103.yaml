schema_version: '1'
uid: FMEA-103
revision: 1
status: proposed
active: true
title: 'Safe torque off: contact stuck closed'
item: STO inputs of the drives (2 channels)
function: Remove motor power on a stop
failure_mode: One STO contact stuck closed
causes:
- Welded relay contact
- Shorted STO input
local_effect: That channel cannot remove power
next_higher_effect: With one channel only, a stop leaves the drives powered
end_effect: Runaway continues after a stop
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
detection_method: STO read-back (two-channel mode); the other STO channel removes power
prevention_controls: []
detection_controls:
- {uid: SF-DRIVE-FEEDBACK, fingerprint: traCsRxBvXv25M81B0DQaYl-hvrE2zH-vnwSm15HPQc}
faults:
- sto_stuck
ratings:
  severity: 10
  occurrence: 2
  detection: 3
actions: []
action_status: none
