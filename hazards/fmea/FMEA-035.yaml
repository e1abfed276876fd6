schema_version: '1'
uid: FMEA-035
revision: 1
status: proposed
active: true
title: 'Monitor configuration: a limit raised or a monitor left out after it was built'
item: Monitor configuration (the monitor set handed to the guard)
function: Carry the limits of the safety-function records into the guard
failure_mode: A limit raised or a monitor left out after the set was built from the records
causes:
- Configuration edited by hand
- A stale build deployed
local_effect: A monitor enforces a limit no one assessed, or no monitor runs
next_higher_effect: The guard lets a hazardous force or motion through
end_effect: Any harm the weakened or removed monitor mitigates
hazards:
- {uid: HZ-032, fingerprint: PAZt2HTDNB2c6Z0PKyu6fB_rAAUMHvNjqVxXIhJfpQ4}
detection_method: Parameter integrity at the guard's construction (a refusal to start)
prevention_controls:
- Monitor sets built from the records by sim.monitor_set only
detection_controls:
- {uid: SF-PARAM-INTEGRITY, fingerprint: Ide4Z09n3fZ7I82GfvH0Xn8BUVHRmhvlP-C1llvaG6c}
faults:
- config_tamper
ratings:
  severity: 8
  occurrence: 3
  detection: 2
actions: []
action_status: none
