schema_version: '1'
uid: SF-WATCHDOG
revision: 2
status: proposed
active: true
title: Control-cycle watchdog
monitor_id: watchdog
description: Counts consecutive missed control cycles and stops after the tolerated number.
parameters:
- name: max_missed
  value: 20
  unit: '1'
  source: 'Franka FCI: 20 lost packets at the 1 kHz control rate'
reaction: stop0
max_response_time_s: 0.022
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
requirements:
- {uid: SR-011, fingerprint: 0lAPyuXYx_3wURmS-U6yELgQ1IuMRqYU0KtV4B8jXS4}
implementation_note: Implemented by the monitor 'watchdog' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
