schema_version: '1'
uid: FMEA-019
revision: 1
status: proposed
active: true
title: 'Communication link: Delivery delayed'
item: Communication link (controller ↔ drives)
function: Deliver each cycle's torque command
failure_mode: Delivery delayed
causes:
- Network congestion
- Buffering in a switch
local_effect: Command late by several cycles
next_higher_effect: Phase lag in the loop
end_effect: Oscillation; loss of control
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
detection_method: Watchdog; error bounds
prevention_controls: []
detection_controls:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- comm_delay
ratings:
  severity: 8
  occurrence: 4
  detection: 4
actions: []
action_status: none
