schema_version: '1'
uid: SF-CONTACT-FORCE
revision: 4
status: proposed
active: true
title: Contact force limit
monitor_id: contact_force
description: Compares the sensed contact force magnitude and components with the ISO/TS 15066 quasi-static
  limit of a body-region preset and stops when exceeded. A stop in contact backs the tool off (0.25
  m/s, at most 5 cm) before torque is removed, so that a surface or body still moving into the tool
  is not clamped by the braked arm (ISO/TS 15066 clamping). It treats a non-finite input as a violation
  (fail-safe comparison).
parameters:
- name: max_force
  value: 110.0
  unit: N
  source: ISO/TS 15066 Annex A Table A.2 quasi-static, abdomen (the lowest permissible region)
- name: tolerance
  value: 25.0
  unit: N
  source: UR e-Series safety-limit tolerances (PolyScope 5 manual), tool force
- name: release_speed
  value: 0.25
  unit: m/s
  source: ISO 10218-1 reduced speed (the guard's release motion)
- name: max_release
  value: 0.05
  unit: m
  source: design (the guard's hold-pose release bound)
reaction: stop1
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
requirements:
- {uid: SR-001, fingerprint: oyocq__Hnmhnvnh8_UT8jAPKXXXMwxXnulTfiXB8UIg}
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
implementation_note: Implemented by the monitor 'contact_force' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
