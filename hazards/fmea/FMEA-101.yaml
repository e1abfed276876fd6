schema_version: '1'
uid: FMEA-101
revision: 1
status: proposed
active: true
title: 'Second encoder set: wrong reading'
item: Second (monitoring-channel) joint encoders (6)
function: Give the monitoring channel its own joint positions
failure_mode: Offset or wrong reading
causes:
- Encoder disc or read head fault
- Interface fault
local_effect: Monitoring channel sees a displaced arm
next_higher_effect: A later first-channel encoder fault would not be caught by comparison
end_effect: Overspeed or displaced path after a second fault
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
detection_method: Encoder cross-monitoring (two-channel mode)
prevention_controls: []
detection_controls:
- {uid: SF-ENCODER-CROSS, fingerprint: wN7bkPDzHXt7Enpcl8RiadeSNOs9V9dieRBvC2DNmOE}
faults:
- encoder2_offset
ratings:
  severity: 8
  occurrence: 2
  detection: 3
actions: []
action_status: none
