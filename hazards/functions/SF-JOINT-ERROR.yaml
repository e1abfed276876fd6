schema_version: '1'
uid: SF-JOINT-ERROR
revision: 3
status: proposed
active: true
title: Joint error bound
monitor_id: joint_error
description: Bounds every joint's wrapped error against IK(reference); an unreachable reference holds
  the arm. It treats a non-finite input as a violation (fail-safe comparison).
parameters:
- name: max_error
  value: 0.35
  unit: rad
  source: SR-006; 2x the nominal maximum (0.16 rad)
- name: tolerance
  value: 0.0872665
  unit: rad
  source: 5°, UR e-Series safety-limit tolerances (PolyScope 5 manual), joint position
- name: unreachable
  value: stop2
  unit: '1'
  source: 'design: an unreachable reference stops in category 2'
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-013, fingerprint: lMLX01wBRwUy6MFpXtZGESdH73rsHXCIwcGPbMYBsMA}
implementation_note: Implemented by the monitor 'joint_error' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
