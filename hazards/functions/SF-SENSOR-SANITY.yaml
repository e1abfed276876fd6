schema_version: '1'
uid: SF-SENSOR-SANITY
revision: 4
status: proposed
active: true
title: Force sensor sanity
monitor_id: sensor_sanity
description: Detects an out-of-range, frozen, stale, spiking or noisy force signal. Its model residual
  (sensed wrench vs. the torque applied through the rigid-body model) also stops the arm within a
  few milliseconds of a drive, encoder or model fault and of an impact. A residual trip with the signal
  otherwise healthy and more than 25 N sensed is a category-1 stop with clamp release (the tool backs
  off along the task's force direction before torque is removed); otherwise category 0. While stopping,
  the tool must stay within 2 cm of its release path when a sensor check asked for the stop (5 cm
  otherwise), else category 0; this bounds an actuator or payload cause. It treats a non-finite input
  as a violation (fail-safe comparison).
parameters:
- name: force_range
  value: 500.0
  unit: N
  source: sensor range
- name: moment_range
  value: 50.0
  unit: N·m
  source: sensor range
- name: stale_deadline
  value: 0.005
  unit: s
  source: 5 control periods
- name: frozen_cycles
  value: 10
  unit: '1'
  source: SR-003
- name: spike_jump
  value: 60.0
  unit: N
  source: per sample, SR-003
- name: max_noise
  value: 4.0
  unit: N
  source: SR-003; EWMA of the sample-to-sample noise
- name: max_residual
  value: 5.0
  unit: N·m
  source: model residual; nominal maximum 1.6 N·m
- name: residual_relative
  value: 0.05
  unit: '1'
  source: model residual, per unit of the sensed joint torque
- name: residual_contact_force
  value: 25.0
  unit: N
  source: UR e-Series tool-force (clamping) tolerance; below it a braked stop clamps nothing
reaction: stop1
max_response_time_s: 0.05
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
- {uid: HZ-006, fingerprint: zZOo9yLyVmMlonw4N0S-wuMzSJSbwV7YoonYw7bV-6k}
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
- {uid: HZ-017, fingerprint: r2wjESNEelToeGImWOasCxcEPL8-gONqLhlS4EzuR4I}
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
requirements:
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
- {uid: SR-003, fingerprint: e5qZbKmnjsE6XjM1G8xwYJ6ioWl-n7dPcZtV6AsME64}
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
- {uid: SR-013, fingerprint: lMLX01wBRwUy6MFpXtZGESdH73rsHXCIwcGPbMYBsMA}
- {uid: SR-014, fingerprint: w_5MYV0e-sxiECjabsvfsmQ2jK-xQtEgUwLpw18qgPA}
implementation_note: Implemented by the monitor 'sensor_sanity' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
