schema_version: '1'
uid: SF-ENCODER-CROSS
revision: 2
status: proposed
active: true
title: Encoder cross-monitoring
monitor_id: encoder_cross
description: Compares the controller's joint positions with the monitoring channel's own (second)
  encoders every cycle; a discrepancy is a category 0 stop.
parameters:
- name: max_discrepancy
  value: 0.01
  unit: rad
  source: SR-101
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
requirements:
- {uid: SR-101, fingerprint: m_CGEjafBaMEXZ8MGabFuwltwoJqTCvON4FwocElJEk}
implementation_note: Implemented by the monitor 'encoder_cross' of the monitors package, run by the
  guard in its two-channel mode (channels=2) only; sim.monitor_set builds its config from the parameters
  above (each named as the config field it sets) and the reaction.
