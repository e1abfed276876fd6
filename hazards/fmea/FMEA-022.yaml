schema_version: '1'
uid: FMEA-022
revision: 1
status: proposed
active: true
title: 'Fixture / surface: Surface absent or gives way'
item: Fixture / surface
function: Present a rigid plane at the planned position
failure_mode: Surface absent or gives way
causes:
- Fixture failure
- Workpiece removed
local_effect: No reaction force
next_higher_effect: Force loop accelerates the tool along the normal
end_effect: Tool leaves the task area
hazards:
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
detection_method: Workspace box; Cartesian error; TCP speed
prevention_controls: []
detection_controls:
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
faults:
- wall_removed
ratings:
  severity: 9
  occurrence: 3
  detection: 3
actions: []
action_status: none
