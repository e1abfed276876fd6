schema_version: '1'
uid: FMEA-012
revision: 3
status: proposed
active: true
title: 'Holding brakes: Brake does not hold'
item: Holding brakes
function: Hold the joints when power is removed (stop 0 / stop 1)
failure_mode: Brake does not hold
causes:
- Worn brake lining
- Brake coil supply stuck on
local_effect: Joint slips with power off
next_higher_effect: Arm sinks after a stop
end_effect: Arm drops after a category 0/1 stop
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-026, fingerprint: GkpmfVz2CPeVxk40iRLt4KZTeM9RgFCpqGfpwWp6Ujw}
detection_method: None in operation (no encoder monitoring with power off in this design)
prevention_controls:
- Periodic brake test
detection_controls: []
faults: []
ratings:
  severity: 9
  occurrence: 2
  detection: 8
actions:
- Add standstill monitoring after stop 0/1 and a periodic brake test
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
