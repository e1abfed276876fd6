schema_version: '1'
uid: SRP-JOINT-LIMITS-1CH
revision: 2
status: draft
active: true
title: 'Joint position limits with margin: single channel (as implemented)'
function: {uid: SF-JOINT-LIMITS, fingerprint: -7pMTP0sDkgJ79h1KWZEqJXwMiXYtsFEUiQbDX0aRUY}
architecture: single_channel
implemented: true
description: 'The architecture forceguard implements: the monitor runs in the controller''s own process,
  on the same sensor readings the controller uses, and a stop is a zero-torque command over the same
  drive path. There is no independent test equipment and no second channel, so the monitors are not
  credited as category 2 test equipment: each subsystem is category B (ISO 13849-1:2015, 6.2.3), which
  reaches PL b at most.'
subsystems:
- name: Sensors
  role: input
  category: B
  channels:
  - name: Controller's sensor readings
    blocks:
    - component: {uid: CMP-JOINT-ENCODER, fingerprint: JrccskHdTwRyqyuS2yBMLZO3kcaaFQ_DxQZjz6aBkbw}
      count: 6
      diagnostic: plausibility
  diagnostics:
  - id: plausibility
    description: In-process finite-value, range and staleness checks of the readings the controller
      itself uses (monitors finite_values, sensor_sanity and the function's own monitor).
    estimated:
      value: 0.6
      annex_e_measure: monitoring some characteristics of the sensor (response time, range of analogue
        signals)
    measured:
      fault_kinds:
      - encoder_offset
      - encoder_stuck
      monitors:
      - joint_limits
      - finite_values
      - sensor_sanity
  ccf: []
  well_tried: false
- name: Control computer
  role: logic
  category: B
  channels:
  - name: Controller process (controller and guard)
    blocks:
    - component: {uid: CMP-CONTROL-PC, fingerprint: xdEBTJzraXOgYNTzGFDUl_IiMASiW2UYzToPaa5YOcA}
      count: 1
      diagnostic: cycle_watchdog
  diagnostics:
  - id: cycle_watchdog
    description: The guard's control-cycle watchdog, running in the same process as the controller.
    estimated:
      value: 0.6
      annex_e_measure: simple temporal time monitoring of the logic (timer as watchdog)
    measured:
      fault_kinds:
      - comm_delay
      - packet_loss
      monitors:
      - watchdog
  ccf: []
  well_tried: false
- name: Drives
  role: output
  category: B
  channels:
  - name: Zero-torque command through the drives
    blocks:
    - component: {uid: CMP-SERVO-DRIVE, fingerprint: ESBJ4-Hzt-TYbAbnIpUnF7hdqpLgRVDItVKEsdfx3Eo}
      count: 6
  diagnostics: []
  ccf: []
  well_tried: false
what_would_meet: 'Category B reaches PL b at most (ISO 13849-1:2015, Figure 5), below PLr d: a second,
  independent channel is needed, as in the two-channel design SRP-JOINT-LIMITS-2CH.'
