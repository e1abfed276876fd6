schema_version: '1'
uid: FMEA-105
revision: 1
status: proposed
active: true
title: 'Control computer: controller loop hangs'
item: Control computer (controller and guard process)
function: Compute a fresh torque command every cycle
failure_mode: Loop stops (hang, deadlock, crash)
causes:
- Software deadlock
- Operating-system fault
- Process killed
local_effect: No fresh command; the drives hold the last torque
next_higher_effect: Open-loop motion on a stale torque
end_effect: Excess contact force or runaway
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
detection_method: Drives' watchdog on the monitoring channel's heartbeat (two-channel mode)
prevention_controls: []
detection_controls:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- controller_hang
ratings:
  severity: 9
  occurrence: 4
  detection: 3
actions:
- Run the arm in the two-channel mode, whose drives' watchdog stops a hung controller
action_owner: safety lead
action_due: '2027-03-31'
action_status: open
