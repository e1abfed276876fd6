schema_version: '1'
uid: SF-TCP-SPEED
revision: 3
status: proposed
active: true
title: TCP speed limit
monitor_id: tcp_speed
description: Bounds the tool-point speed ‖(J q̇)_linear‖; a reduced-speed preset gives 250 mm/s. It
  treats a non-finite input as a violation (fail-safe comparison).
parameters:
- name: max_speed
  value: 1.0
  unit: m/s
  source: design; nominal maximum 0.51 m/s (the start transient)
- name: reduced_max_speed
  value: 0.25
  unit: m/s
  source: ISO 10218-1 reduced speed (selected with reduced_speed)
- name: tolerance
  value: 0.05
  unit: m/s
  source: UR e-Series safety-limit tolerances (PolyScope 5 manual), tool speed
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
implementation_note: Implemented by the monitor 'tcp_speed' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
