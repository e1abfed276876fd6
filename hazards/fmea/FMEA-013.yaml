schema_version: '1'
uid: FMEA-013
revision: 1
status: proposed
active: true
title: 'Controller computer and timing: Cycle overrun (missed deadline)'
item: Controller computer and timing
function: Run the control law and the monitors every 1 ms
failure_mode: Cycle overrun (missed deadline)
causes:
- CPU overload
- Operating-system latency
local_effect: Torque not updated in this cycle
next_higher_effect: Drive keeps the last torque
end_effect: Loop effectively open for the duration
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
detection_method: Watchdog on consecutive missed cycles
prevention_controls:
- Real-time kernel, measured worst-case execution time
detection_controls:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- comm_delay
ratings:
  severity: 8
  occurrence: 4
  detection: 2
actions: []
action_status: none
