schema_version: '1'
uid: SRP-WATCHDOG-1CH
revision: 1
status: draft
active: true
title: 'Control-cycle watchdog: single channel (as implemented)'
function: {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
architecture: single_channel
implemented: true
description: 'The architecture forceguard implements: the monitor runs in the controller''s own process,
  on the same sensor readings the controller uses, and a stop is a zero-torque command over the same
  drive path. There is no independent test equipment and no second channel, so the monitors are not
  credited as category 2 test equipment: each subsystem is category B (ISO 13849-1:2015, 6.2.3), which
  reaches PL b at most.'
subsystems:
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
  independent channel is needed, as in the two-channel design SRP-WATCHDOG-2CH.'
