schema_version: '1'
uid: FMEA-026
revision: 2
status: proposed
active: true
title: 'Software monitors: Exception escapes from a monitor'
item: Software monitors (guard)
function: Never let an exception or a non-finite torque out
failure_mode: Exception escapes from a monitor
causes:
- Unexpected input shape
- Defect in a monitor
local_effect: Guard step aborted
next_higher_effect: No torque computed in this cycle
end_effect: Loop stalls; last torque held
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
detection_method: Guard catches exceptions and stops; watchdog
prevention_controls:
- Hypothesis tests with bad inputs
detection_controls:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults: []
ratings:
  severity: 8
  occurrence: 2
  detection: 3
actions: []
action_status: none
systematic:
  measures:
  - 'ISO 13849-1:2023 §4.6: the safety-related software is specified by the safety-function and requirement
    records (hazards/), each requirement traced to its checks (forceguard trace)'
  - Modular code with one implementation of each monitor law; static checks on every change (ruff,
    mypy --strict, import-linter)
  - Black-box and property-based tests of the monitor laws and the guard (hypothesis), and hazard-trace
    checks that must fail with the monitor removed (forceguard trace --mutate)
  - The guard turns a failing controller or monitor into a category 0 stop, never an exception
  shown_by:
  - tests/test_monitors/test_monitors_guard.py::test_controller_failure_is_category_0_never_an_exception
