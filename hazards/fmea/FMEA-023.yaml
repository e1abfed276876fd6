schema_version: '1'
uid: FMEA-023
revision: 3
status: proposed
active: true
title: 'Fixture / surface: Obstacle or body part in the working area'
notes: 'Expected after the light curtain: occurrence 2 (not credited while the action is open).'
item: Fixture / surface
function: Keep the working area clear
failure_mode: Obstacle or body part in the working area
causes:
- Person reaches in
- Object left on the surface
local_effect: Unexpected contact
next_higher_effect: Controller presses on the obstacle
end_effect: Clamping or impact
hazards:
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
detection_method: Contact force, force rate, Cartesian error
prevention_controls:
- Guarding and instruction of operators
detection_controls:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- obstacle
ratings:
  severity: 10
  occurrence: 4
  detection: 3
actions:
- Add a presence sensor (light curtain) at the access side
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
