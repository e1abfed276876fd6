schema_version: '1'
uid: SF-FORCE-RATE
revision: 3
status: proposed
active: true
title: Force rate limit
monitor_id: force_rate
description: Bounds the rate of change of the sensed force (moving difference); an impact or a spike
  exceeds it before the force peak. It treats a non-finite input as a violation (fail-safe comparison).
parameters:
- name: max_rate
  value: 20000.0
  unit: N/s
  source: Franka-style collision reflex; 4x the steepest nominal contact onset (4.7 kN/s)
- name: tolerance
  value: 5000.0
  unit: N/s
  source: design (a quarter of the limit)
- name: window
  value: 10
  unit: '1'
  source: 'samples: 10 ms at the 1 kHz control rate'
reaction: stop1
max_response_time_s: 0.02
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-006, fingerprint: zZOo9yLyVmMlonw4N0S-wuMzSJSbwV7YoonYw7bV-6k}
requirements:
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
implementation_note: Implemented by the monitor 'force_rate' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
