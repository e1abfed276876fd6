schema_version: '1'
uid: FMEA-002
revision: 2
status: proposed
active: true
title: '6-axis force/torque sensor at the tool tip: Zero offset (bias) under-reporting the force'
item: 6-axis force/torque sensor at the tool tip
function: Measure the contact wrench on the tool in the base frame at 1 kHz
failure_mode: Zero offset (bias) under-reporting the force
causes:
- Temperature drift of the strain gauges
- Zero not re-tared before contact
local_effect: Reading lower than the real force
next_higher_effect: Force loop raises the real force by the bias
end_effect: Excessive force on the surface or a trapped hand
hazards:
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
detection_method: Penetration along the normal (Cartesian error)
prevention_controls:
- Tare in free space before each approach
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- force_bias
ratings:
  severity: 9
  occurrence: 4
  detection: 6
actions:
- Add a redundant contact-force estimate from joint torques (J^-T(τ − N)) and compare it with the
  sensor
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
