schema_version: '1'
uid: SF-CART-ERROR
revision: 3
status: proposed
active: true
title: Cartesian error bound
monitor_id: cartesian_error
description: Bounds the tool position and orientation error against the reference. It treats a non-finite
  input as a violation (fail-safe comparison).
parameters:
- name: max_position
  value: 0.06
  unit: m
  source: SR-005; 3x the nominal maximum (0.02 m, the task's start standoff)
- name: position_tolerance
  value: 0.02
  unit: m
  source: design (a third of the limit)
- name: max_orientation
  value: 0.4363323
  unit: rad
  source: 25°, SR-005; nominal maximum 10° (the task's start tilt)
- name: orientation_tolerance
  value: 0.0523599
  unit: rad
  source: 3°, UR e-Series safety-limit tolerances (PolyScope 5 manual), tool orientation
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
- {uid: HZ-017, fingerprint: r2wjESNEelToeGImWOasCxcEPL8-gONqLhlS4EzuR4I}
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-013, fingerprint: lMLX01wBRwUy6MFpXtZGESdH73rsHXCIwcGPbMYBsMA}
- {uid: SR-014, fingerprint: w_5MYV0e-sxiECjabsvfsmQ2jK-xQtEgUwLpw18qgPA}
implementation_note: Implemented by the monitor 'cartesian_error' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
