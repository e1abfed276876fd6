schema_version: '1'
uid: FMEA-021
revision: 3
status: proposed
active: true
title: 'Fixture / surface: Surface closer than planned'
notes: 'Expected after the probe action: occurrence 2 (not credited while the action is open).'
item: Fixture / surface
function: Present a rigid plane at the planned position
failure_mode: Surface closer than planned
causes:
- Fixture mounted wrongly
- Thicker workpiece
local_effect: Penetration larger than planned
next_higher_effect: Force rises by K_E times the offset
end_effect: Excessive contact force
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
detection_method: Contact force limit; force rate
prevention_controls:
- Fixture position check before the task
detection_controls:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
faults:
- wall_shift
ratings:
  severity: 9
  occurrence: 4
  detection: 2
actions:
- Probe the surface position at low speed before each task and compare it with the task's wall position
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
