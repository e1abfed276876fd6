schema_version: '1'
uid: HZ-001
revision: 1
status: proposed
active: true
title: Plate pressed too hard
harm: 'TO COMPLETE: the harm'
hazardous_situation: A finger on the plate.
operating_modes:
- contact
causes:
- Plate closer than planned
faults:
- wall_moved
verification: simulation
risk_before:
  severity: S2
  frequency: F1
  avoidance: P2
  frequency_basis: exposure
  exposure: plate_reach
  lowered: false
  justification: Clamping.
