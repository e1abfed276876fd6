schema_version: '1'
uid: FMEA-004
revision: 2
status: proposed
active: true
title: '6-axis force/torque sensor at the tool tip: No samples delivered (dropout)'
item: 6-axis force/torque sensor at the tool tip
function: Measure the contact wrench on the tool in the base frame at 1 kHz
failure_mode: No samples delivered (dropout)
causes:
- Cable or connector failure
- Bus error
local_effect: No new samples
next_higher_effect: Force loop acts on a stale value
end_effect: Real contact force drifts
hazards:
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
detection_method: Stale-sample deadline on the sample stamp
prevention_controls: []
detection_controls:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- force_dropout
ratings:
  severity: 9
  occurrence: 4
  detection: 2
actions:
- Use a sensor interface with a hardware sample counter so that staleness is detected independently
  of the software stamp
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
