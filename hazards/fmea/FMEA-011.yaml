schema_version: '1'
uid: FMEA-011
revision: 1
status: proposed
active: true
title: 'Drives and amplifiers: Saturation below the commanded torque'
item: Drives and amplifiers (6)
function: Produce the commanded joint torques
failure_mode: Saturation below the commanded torque
causes:
- Current limit set too low
- Thermal derating
local_effect: Torque clipped
next_higher_effect: Arm cannot follow the reference
end_effect: Sag or lag; impact off the path
hazards:
- {uid: HZ-017, fingerprint: r2wjESNEelToeGImWOasCxcEPL8-gONqLhlS4EzuR4I}
detection_method: Cartesian error bound; torque-limit saturation detection
prevention_controls: []
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
faults:
- torque_saturation
ratings:
  severity: 8
  occurrence: 3
  detection: 4
actions: []
action_status: none
