schema_version: '1'
uid: FMEA-040
revision: 1
status: proposed
active: true
title: 'Cell protective-stop input: the arm runs on, or restarts when the demand is withdrawn'
item: Cell interface (protective-stop input)
function: Stop the arm while the cell demands it, and keep it stopped until an explicit reset
failure_mode: Stop demand not answered, or answered by a stop that is released when the demand is
  withdrawn
causes:
- Protective-stop input not wired to the guard (only to the cell's PLC)
- The cell's start logic resumes the task when the guard door closes
local_effect: No stop, or the stop released with the door closing
next_higher_effect: Arm moves while a person is in the working area
end_effect: Unexpected start-up or restart near a person
hazards:
- {uid: HZ-024, fingerprint: gZfoHezWBiUdFAFj-_bQ7VufKFOWoKeYc6xA64hAjoI}
detection_method: The guard's stop-input monitor and latch, verified by the hazard-trace check of
  SR-020 (fault kind stop_demand, with the monitor removed the arm runs on)
prevention_controls:
- The guard latches every stop until its reset(), refused while the demand is on
detection_controls:
- {uid: SF-STOP-INPUT, fingerprint: tejhIowEqhRQOoa8eVGnNjPfgySGYqpDT05anLXSGXw}
faults:
- stop_demand
ratings:
  severity: 9
  occurrence: 2
  detection: 3
actions: []
action_status: none
systematic:
  measures:
  - 'ISO 13849-1:2023 §4.6: the input''s function is specified by SF-STOP-INPUT and SR-020 and traced
    to its check (forceguard trace)'
  - The guard latches the safe state until an explicit reset() (ISO 13849-1:2023 §5.2.2)
  shown_by:
  - tests/test_trace/test_trace_cell.py::test_withdrawn_stop_demand_does_not_restart_the_arm
  - tests/test_monitors/test_monitors_guard.py::test_stop_demand_latches_and_reset_waits_for_its_withdrawal
