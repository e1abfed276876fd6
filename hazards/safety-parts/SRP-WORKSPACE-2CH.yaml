schema_version: '1'
uid: SRP-WORKSPACE-2CH
revision: 2
status: draft
active: true
title: 'Workspace keep-in box: two channels (as simulated)'
function: {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
architecture: two_channel
implemented: true
description: 'The two-channel mode (GuardConfig.channels=2), implemented in simulation by the plant
  and the guard: the guard runs as the monitoring channel on its own readings (a second encoder set
  and, for force, the joint torque sensors) with its own model; it cross-monitors the control computer''s
  readings (a discrepancy is itself a stop), reads back drive power, the STO contacts and the brake
  outputs, and stops through both safe-torque-off inputs and both brake outputs, never through the
  controller''s command path; the drives remove power and apply the brakes when its heartbeat stops
  for 20 cycles. On an arm, channel B is a safety controller with these inputs and outputs; the component
  data are assumptions (unverified). In simulation the monitoring channel runs in the controller''s
  process: the common-cause measures below are design requirements of the hardware, not shown by the
  simulator.'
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
  - name: 'B: the monitoring channel''s own encoders'
    blocks:
    - component: {uid: CMP-SAFETY-ENCODER, fingerprint: R82E61QuX_9FqPlasjTFK0tFRWaKb2s9CiTZ-PVehr8}
      count: 6
      diagnostic: input_cross_monitoring
  diagnostics:
  - id: input_cross_monitoring
    description: The monitoring channel compares the controller's joint positions with its own encoders
      every cycle; a disagreement beyond tolerance is a stop (encoder_cross).
    estimated:
      value: 0.9
      annex_e_measure: cross monitoring of input signals without dynamic test (0-99 % depending on
        how often the signal changes; the arm moves through the whole task)
    measured:
      fault_kinds:
      - encoder_offset
      - encoder_stuck
      - encoder2_offset
      monitors:
      - workspace
      - encoder_cross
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
    description: The drives' watchdog removes power and applies the brakes when the monitoring channel's
      heartbeat stops for 20 cycles (a hung controller loop), and the guard's watchdog sees missed
      cycles.
    estimated:
      value: 0.9
      annex_e_measure: temporal and logical monitoring by a watchdog where the test equipment checks
        the plausibility of the logic's behaviour
    measured:
      fault_kinds:
      - comm_delay
      - packet_loss
      - controller_hang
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
    description: The monitoring channel reads back drive power, both STO contacts and both brake outputs
      every cycle (drive_feedback) and watches the joint motion; a stuck contact or output, or power
      lost while running, is a stop that the other channel carries out.
    estimated:
      value: 0.9
      annex_e_measure: redundant shut-off path with monitoring of one of the actuators by the logic
        or the test equipment
    measured:
      fault_kinds:
      - torque_loss
      - torque_saturation
      - torque_runaway
      - sto_stuck
      - brake_not_holding
      - power_loss
      monitors:
      - torque_limit
      - joint_speed
      - drive_feedback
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
