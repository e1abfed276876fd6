schema_version: '1'
uid: SF-IK-JUMP
revision: 2
status: proposed
active: true
title: IK reference jump
monitor_id: ik_jump
description: 'Detects a branch flip: the joint reference jumps between consecutive cycles.'
parameters:
- name: max_jump
  value: 0.05
  unit: rad
  source: per cycle, SR-010 (a branch flip jumps about π)
reaction: stop2
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-012, fingerprint: M6oIlT4SUC5TQndGmhD1xu3lsvHyoDTFAm17GAzafiY}
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
requirements:
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
implementation_note: Implemented by the monitor 'ik_jump' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
