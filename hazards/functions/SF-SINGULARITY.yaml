schema_version: '1'
uid: SF-SINGULARITY
revision: 2
status: proposed
active: true
title: Singularity proximity
monitor_id: singularity
description: Holds the arm near the wrist (q5), elbow and shoulder singularities or when |det J| is
  small.
parameters:
- name: min_wrist
  value: 0.0871557
  unit: '1'
  source: '|sin q5| ≥ sin 5°'
- name: min_elbow
  value: 0.0871557
  unit: '1'
  source: sin 5° (Puma-type arms)
- name: min_shoulder
  value: 0.05
  unit: m
  source: wrist centre to axis 1 (Puma-type arms)
- name: min_manipulability
  value: 0.0001
  unit: m³
  source: '|det J|, Corke''s Puma DH'
reaction: stop2
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
- {uid: HZ-012, fingerprint: M6oIlT4SUC5TQndGmhD1xu3lsvHyoDTFAm17GAzafiY}
requirements:
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
implementation_note: Implemented by the monitor 'singularity' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
