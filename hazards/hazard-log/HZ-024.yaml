schema_version: '1'
uid: HZ-024
revision: 2
status: proposed
active: true
title: Unexpected start-up or restart after a stop
harm: Impact or crushing by an arm that moves without a command.
hazardous_situation: After a stop, the task resumes (or a new one starts) while a person is in the
  working area, without an explicit reset by the operator.
operating_modes:
- standstill
- approach
causes:
- Restart without explicit reset
- Start command from another source (network, script)
faults:
- stop_demand
verification: simulation
verification_note: 'forceguard''s share is the latch: a stop demanded by the cell''s protective-stop
  input holds after the demand is withdrawn, until an explicit reset (simulated with the fault kind
  stop_demand). Who may call the reset, and from where, is the integrator''s: a manual reset device
  outside the working area and a start-up interlock (ISO 13849-1:2023 §5.2.2 and §5.2.3; ISO 14118).'
risk_before:
  severity: S2
  frequency: F1
  avoidance: P2
  frequency_basis: exposure
  exposure: standstill_near_arm
  lowered: false
  justification: The full arm starts moving near a person (S2); F1 from exposure task standstill_near_arm
    (1/h x 120 s = 3.3 % of the operating time (assumed)); a start without warning is scarcely avoidable
    (P2). Without safety functions.
