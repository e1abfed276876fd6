schema_version: '1'
uid: SF-ELBOW-SPEED
revision: 3
status: proposed
active: true
title: Elbow speed limit
monitor_id: elbow_speed
description: Bounds the speed of the elbow point, which sweeps the largest volume near a bystander.
  An encoder jump reads as an elbow-speed spike, so it also detects encoder offsets. It treats a non-finite
  input as a violation (fail-safe comparison).
parameters:
- name: max_speed
  value: 1.0
  unit: m/s
  source: design; nominal maximum 0.46 m/s
- name: tolerance
  value: 0.05
  unit: m/s
  source: UR e-Series safety-limit tolerances (PolyScope 5 manual), elbow speed
reaction: stop0
max_response_time_s: 0.003
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
implementation_note: Implemented by the monitor 'elbow_speed' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
