schema_version: '1'
uid: SF-FORCE-CROSS
revision: 2
status: proposed
active: true
title: Force cross-monitoring
monitor_id: force_cross
description: Compares the flange sensor's J^T F with the external joint torque from the joint torque
  sensors and the monitoring channel's own model (M q'' + C q' + g - tau); a discrepancy for 3 cycles
  is a category 1 stop with the force sensor suspect.
parameters:
- name: max_discrepancy
  value: 5.0
  unit: N·m
  source: SR-101
- name: relative
  value: 0.05
  unit: '1'
  source: SR-101
- name: cycles
  value: 3
  unit: '1'
  source: SR-101
reaction: stop1
max_response_time_s: 0.004
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
requirements:
- {uid: SR-101, fingerprint: m_CGEjafBaMEXZ8MGabFuwltwoJqTCvON4FwocElJEk}
implementation_note: Implemented by the monitor 'force_cross' of the monitors package, run by the
  guard in its two-channel mode (channels=2) only; sim.monitor_set builds its config from the parameters
  above (each named as the config field it sets) and the reaction.
