schema_version: '1'
uid: SRP-PARAM-INTEGRITY-2CH
revision: 1
status: draft
active: true
title: 'Parameter integrity of the monitor set: two channels (as simulated)'
function: {uid: SF-PARAM-INTEGRITY, fingerprint: Ide4Z09n3fZ7I82GfvH0Xn8BUVHRmhvlP-C1llvaG6c}
architecture: two_channel
implemented: true
description: 'The two-channel mode (GuardConfig.channels=2), implemented in simulation by the plant
  and the guard: the monitor set is built from the records and audited against their fingerprint when
  the guard is built; the guard then runs as the monitoring channel on its own readings with its own
  model and stops through both safe-torque-off inputs and both brake outputs, never through the controller''s
  command path. On an arm, channel B is a safety controller that audits its own copy of the limits;
  the component data are assumptions (unverified). In simulation the monitoring channel runs in the
  controller''s process: the common-cause measures below are design requirements of the hardware,
  not shown by the simulator.'
subsystems:
- name: Logic
  role: logic
  category: '3'
  channels:
  - name: 'A: control computer (guard)'
    blocks:
    - component: {uid: CMP-CONTROL-PC, fingerprint: xdEBTJzraXOgYNTzGFDUl_IiMASiW2UYzToPaa5YOcA}
      count: 1
      diagnostic: logic_cross_monitoring
  - name: 'B: safety controller'
    blocks:
    - component: {uid: CMP-SAFETY-CONTROLLER, fingerprint: vzkShDum9M_Q460v5Dhv_7of0UeCZqHljujVWdmJMmY}
      count: 1
      diagnostic: logic_cross_monitoring
  diagnostics:
  - id: logic_cross_monitoring
    description: The safety controller watches the control computer's cycle (robot-side watchdog)
      and both compare their verdicts.
    estimated:
      value: 0.9
      annex_e_measure: temporal and logical monitoring by a watchdog where the test equipment checks
        the plausibility of the logic's behaviour
    measured:
      fault_kinds:
      - comm_delay
      - packet_loss
      monitors:
      - watchdog
  ccf:
  - measure: separation
    justification: 'Design requirement of the two-channel mode: the safety controller''s encoder,
      current and STO wiring is routed apart from the control computer''s.'
  - measure: overvoltage_protection
    justification: 'Design requirement: both channels'' supplies protected against over-voltage and
      over-current.'
  - measure: fmea
    justification: The FMEA records (FMEA-…) are considered for common causes of both channels.
  - measure: emc_contamination
    justification: 'Design requirement: EMC per IEC 61800-3 / IEC 61326-3-1 for both channels.'
  - measure: environment
    justification: 'Design requirement: both channels rated for the cell''s temperature, shock and
      vibration.'
  well_tried: false
- name: Shut-off
  role: output
  category: '3'
  channels:
  - name: 'A: zero-torque command through the drives'
    blocks:
    - component: {uid: CMP-SERVO-DRIVE, fingerprint: ESBJ4-Hzt-TYbAbnIpUnF7hdqpLgRVDItVKEsdfx3Eo}
      count: 6
      diagnostic: shutoff_monitoring
  - name: 'B: STO and holding brakes'
    blocks:
    - component: {uid: CMP-STO, fingerprint: aapuNRtnRRX59afB-XylL4o4TPrIyzqapWl0VVgeZK8}
      count: 6
      diagnostic: shutoff_monitoring
    - component: {uid: CMP-BRAKE, fingerprint: JffcR9InU2uyjJ28rUsLq1CKpmn27i5e8RUDQw-yhr4}
      count: 6
      diagnostic: shutoff_monitoring
  diagnostics:
  - id: shutoff_monitoring
    description: The safety controller reads back the STO state and the joint motion after a stop;
      the brakes are tested at start-up.
    estimated:
      value: 0.9
      annex_e_measure: redundant shut-off path with monitoring of one of the actuators by the logic
        or the test equipment
    measured:
      fault_kinds:
      - torque_loss
      - torque_saturation
      - torque_runaway
      monitors:
      - torque_limit
      - joint_speed
  ccf:
  - measure: separation
    justification: 'Design requirement of the two-channel mode: the safety controller''s encoder,
      current and STO wiring is routed apart from the control computer''s.'
  - measure: overvoltage_protection
    justification: 'Design requirement: both channels'' supplies protected against over-voltage and
      over-current.'
  - measure: fmea
    justification: The FMEA records (FMEA-…) are considered for common causes of both channels.
  - measure: emc_contamination
    justification: 'Design requirement: EMC per IEC 61800-3 / IEC 61326-3-1 for both channels.'
  - measure: environment
    justification: 'Design requirement: both channels rated for the cell''s temperature, shock and
      vibration.'
  well_tried: false
