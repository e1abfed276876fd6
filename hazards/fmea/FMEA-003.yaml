schema_version: '1'
uid: FMEA-003
revision: 2
status: proposed
active: true
title: '6-axis force/torque sensor at the tool tip: Gain error'
item: 6-axis force/torque sensor at the tool tip
function: Measure the contact wrench on the tool in the base frame at 1 kHz
failure_mode: Gain error
causes:
- Overload of the strain gauges
- Wrong calibration matrix loaded
local_effect: Reading scaled by a wrong factor
next_higher_effect: Force loop settles at set-point/gain
end_effect: Contact force too high (gain < 1) or too low
hazards:
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
detection_method: Penetration along the normal (Cartesian error)
prevention_controls:
- Calibration check at commissioning
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- force_gain
ratings:
  severity: 9
  occurrence: 3
  detection: 6
actions:
- Check the sensor against a reference load at each start-up
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
