schema_version: '1'
uid: HZ-010
revision: 3
status: proposed
active: true
title: 'Loss of torque on a joint: arm drops'
harm: The arm sags or falls under gravity onto a person or the surface (crushing).
hazardous_situation: A drive stops producing torque (amplifier off, motor open circuit) while the
  arm is powered and away from the surface or pressing on it.
operating_modes:
- approach
- contact
- retract
- standstill
causes:
- Amplifier failure or trip
- Motor winding open circuit
- Power supply loss on one axis
faults:
- torque_loss
verification: simulation
risk_before:
  severity: S2
  frequency: F1
  avoidance: P2
  frequency_basis: exposure
  exposure: standstill_near_arm
  lowered: false
  justification: The upper arm of a Puma falling under gravity can crush (S2); F1 from exposure task
    standstill_near_arm (1/h x 120 s = 3.3 % of the operating time, at most once per 15 min (assumed));
    a fall is sudden (P2). Without the safety functions.
detection_budgets:
- fault: torque_loss
  process_safety_time_s: 0.210938
  stopping_time_s: 0.001
  stopping_distance_m: 0.0
  measured_detection_s: 0.008943
  source: 'benchmarks/detection_budgets.py, seed 0: shortest unguarded window of the torque_loss scenario
    showing its hazard; STOP0 stopping time and TCP distance on the nominal task (stop_demand); guarded
    first detection'
