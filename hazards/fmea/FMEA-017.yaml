schema_version: '1'
uid: FMEA-017
revision: 1
status: proposed
active: true
title: 'IK / reference generation: Reference frozen, then released with a step'
item: IK / reference generation
function: Give a smooth reference for the circle task
failure_mode: Reference frozen, then released with a step
causes:
- Upstream planner stalled
local_effect: Step in the reference
next_higher_effect: Large error seen by the controller
end_effect: Jump of the tool; force spike
hazards:
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
detection_method: Cartesian error bound, speed limits, IK jump
prevention_controls: []
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
- {uid: SF-IK-JUMP, fingerprint: STj_LjJZZLHBR8c9u6SSf78m5oS1bkYxZd5CC_n5-kw}
faults:
- reference_freeze
ratings:
  severity: 8
  occurrence: 4
  detection: 3
actions: []
action_status: none
