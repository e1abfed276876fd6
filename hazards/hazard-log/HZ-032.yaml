schema_version: '1'
uid: HZ-032
revision: 1
status: proposed
active: true
title: 'The guard runs a monitor set that differs from its records: a monitor removed or a limit raised'
harm: Any of the hazards the removed or weakened monitor mitigates (for the contact force, clamping
  or impact above the ISO/TS 15066 limit).
hazardous_situation: The monitor set deployed to the controller is not the one the safety-function
  records define (a configuration edited by hand, a stale build, a monitor left out while debugging),
  and the guard runs with it, so a limit the assessment relies on is not enforced.
operating_modes:
- approach
- contact
- retract
- standstill
causes:
- A limit raised in the monitor configuration after it was built from the records
- A monitor left out of the set
- A configuration built from other records than the assessed ones
faults:
- config_tamper
verification: simulation
risk_before:
  severity: S2
  frequency: F1
  avoidance: P2
  frequency_basis: exposure
  exposure: working_area_presence
  lowered: false
  justification: The hazards the monitor covers become unmitigated (S2); F1 from exposure task working_area_presence
    (2/h x 60 s = 3.3 % of the operating time (assumed)); the change is invisible to the operator
    (P2). Without safety functions.
