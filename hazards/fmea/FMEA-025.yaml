schema_version: '1'
uid: FMEA-025
revision: 2
status: proposed
active: true
title: 'Software monitors: Safe state not latched (motion resumes without reset)'
item: Software monitors (guard)
function: Apply the reaction and latch the safe state
failure_mode: Safe state not latched (motion resumes without reset)
causes:
- Logic error in the guard
- Reset accepted while the cause persists
local_effect: Reaction released
next_higher_effect: Arm moves again
end_effect: Unexpected restart
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
detection_method: Stateful property tests of the guard
prevention_controls:
- Reset refused while the cause persists
detection_controls:
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
faults: []
ratings:
  severity: 9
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
  - The guard latches the safe state until an explicit reset()
  shown_by:
  - 'tests/test_monitors/test_monitors_stateful.py (rule-based state machine: the stop stays latched)'
  - tests/test_monitors/test_monitors_guard.py::test_stop_latches_and_reset_is_refused_while_the_cause_persists
