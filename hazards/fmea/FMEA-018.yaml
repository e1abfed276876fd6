schema_version: '1'
uid: FMEA-018
revision: 1
status: proposed
active: true
title: 'Communication link: Packets lost'
item: Communication link (controller ↔ drives)
function: Deliver each cycle's torque command
failure_mode: Packets lost
causes:
- Cable fault
- Network congestion
local_effect: Command not delivered
next_higher_effect: Drive holds the last torque
end_effect: Open-loop motion
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
detection_method: Watchdog on consecutive lost packets
prevention_controls:
- Dedicated real-time network
detection_controls:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- packet_loss
ratings:
  severity: 8
  occurrence: 4
  detection: 2
actions: []
action_status: none
