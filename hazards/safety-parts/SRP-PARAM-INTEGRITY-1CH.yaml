schema_version: '1'
uid: SRP-PARAM-INTEGRITY-1CH
revision: 1
status: draft
active: true
title: 'Parameter integrity: single channel (as implemented)'
function: {uid: SF-PARAM-INTEGRITY, fingerprint: Ide4Z09n3fZ7I82GfvH0Xn8BUVHRmhvlP-C1llvaG6c}
architecture: single_channel
implemented: true
description: 'The architecture forceguard implements: the integrity audit runs in the controller''s
  own process when the guard is built, and a refusal means no control cycle and no torque. There is
  no second channel, so each subsystem is category B (ISO 13849-1:2015, 6.2.3), which reaches PL b
  at most.'
subsystems:
- name: Control computer
  role: logic
  category: B
  channels:
  - name: Controller process (guard construction)
    blocks:
    - component: {uid: CMP-CONTROL-PC, fingerprint: xdEBTJzraXOgYNTzGFDUl_IiMASiW2UYzToPaa5YOcA}
      count: 1
  diagnostics: []
  ccf: []
  well_tried: false
- name: Drives
  role: output
  category: B
  channels:
  - name: No torque enabled (the guard is never built)
    blocks:
    - component: {uid: CMP-SERVO-DRIVE, fingerprint: ESBJ4-Hzt-TYbAbnIpUnF7hdqpLgRVDItVKEsdfx3Eo}
      count: 6
  diagnostics: []
  ccf: []
  well_tried: false
what_would_meet: 'Category B reaches PL b at most (ISO 13849-1:2015, Figure 5), below PLr d: a second,
  independent check of the configuration (for example in a safety controller, before the drives are
  enabled) is needed.'
