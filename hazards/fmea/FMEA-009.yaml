schema_version: '1'
uid: FMEA-009
revision: 1
status: proposed
active: true
title: 'Drives and amplifiers: Loss of torque on a joint'
item: Drives and amplifiers (6)
function: Produce the commanded joint torques
failure_mode: Loss of torque on a joint
causes:
- Amplifier trip
- Motor open circuit
- Axis power supply loss
local_effect: Joint produces no torque
next_higher_effect: Arm sags under gravity
end_effect: Arm drops onto the surface or a person
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
detection_method: Joint/Cartesian error bounds; brakes on stop 0
prevention_controls:
- Amplifier status monitoring
detection_controls:
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- torque_loss
ratings:
  severity: 9
  occurrence: 3
  detection: 3
actions: []
action_status: none
