schema_version: '1'
uid: FMEA-020
revision: 1
status: proposed
active: true
title: 'Tool: Unmodelled mass at the tool'
item: Tool (tip sphere and mount)
function: Transmit the contact force to the surface at one point
failure_mode: Unmodelled mass at the tool
causes:
- Wrong tool mounted
- Payload attached
local_effect: Gravity and inertia not compensated
next_higher_effect: Tracking error; poorer stability margin
end_effect: Divergence or sag
hazards:
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
detection_method: Cartesian/joint error bounds
prevention_controls:
- Tool identification at start-up
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
faults:
- payload
ratings:
  severity: 8
  occurrence: 4
  detection: 4
actions: []
action_status: none
