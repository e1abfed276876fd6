schema_version: '1'
uid: FMEA-008
revision: 1
status: proposed
active: true
title: 'Joint encoders: Reading stuck'
item: Joint encoders (6)
function: Measure joint positions for the controller and the monitors
failure_mode: Reading stuck
causes:
- Encoder electronics failure
- Broken cable with latched value
local_effect: Joint appears not to move
next_higher_effect: Controller winds up torque
end_effect: Runaway joint motion
hazards:
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
detection_method: Joint error against IK(reference), Cartesian error, workspace
prevention_controls: []
detection_controls:
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
faults:
- encoder_stuck
ratings:
  severity: 9
  occurrence: 3
  detection: 4
actions: []
action_status: none
