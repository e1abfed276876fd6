schema_version: '1'
uid: SF-WORKSPACE
revision: 3
status: proposed
active: true
title: Workspace keep-in box
monitor_id: workspace
description: Keeps the tool point inside a keep-in box (default the robot's working volume; task-specific
  boxes are configured). It treats a non-finite input as a violation (fail-safe comparison).
parameters:
- name: tolerance
  value: 0.04
  unit: m
  source: UR e-Series safety-limit tolerances (PolyScope 5 manual), safety planes
reaction: stop1
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-012, fingerprint: PkLVdUmBqqllVt6DhlARR-elcXBkauA6bQEID0xc7cE}
implementation_note: Implemented by the monitor 'workspace' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
