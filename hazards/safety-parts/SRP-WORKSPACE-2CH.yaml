schema_version: '1'
uid: SRP-WORKSPACE-2CH
revision: 1
status: draft
active: true
title: 'Workspace keep-in box: two channels (design, not implemented)'
function: {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
architecture: two_channel
implemented: false
description: 'The architecture the two-channel mode provides: a safety controller with its own encoders
  (and, for force, a diverse force estimate from the drive currents), cross-monitoring the control
  computer, and a second shut-off path by safe torque off and the holding brakes. The plant and guard
  do not implement it: these numbers verify the design, they are not a claim about forceguard as built.'
subsystems:
- name: Sensors
  role: input
  category: '3'
  channels:
  - name: 'A: controller''s sensors'
    blocks:
    - component: {uid: CMP-JOINT-ENCODER, fingerprint: JrccskHdTwRyqyuS2yBMLZO3kcaaFQ_DxQZjz6aBkbw}
      count: 6
      diagnostic: input_cross_monitoring
  - name: 'B: safety controller''s own sensors'
    blocks:
    - component: {uid: CMP-SAFETY-ENCODER, fingerprint: R82E61QuX_9FqPlasjTFK0tFRWaKb2s9CiTZ-PVehr8}
      count: 6
      diagnostic: input_cross_monitoring
  diagnostics:
  - id: input_cross_monitoring
    description: The safety controller compares channel A's readings (sent by the control computer)
      with its own, every cycle; a disagreement beyond tolerance is a stop.
    estimated:
      value: 0.9
      annex_e_measure: cross monitoring of input signals without dynamic test (0-99 % depending on
        how often the signal changes; the arm moves through the whole task)
    measured:
      fault_kinds:
      - encoder_offset
      - encoder_stuck
      monitors:
      - workspace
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
