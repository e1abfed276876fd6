schema_version: '1'
uid: SF-JOINT-SPEED
revision: 2
status: proposed
active: true
title: Joint speed limit
monitor_id: joint_speed
description: Bounds every joint speed by its rated limit.
parameters:
- name: fraction_of_rated
  value: 1.0
  unit: '1'
  source: the robot's rated joint speed limits (its description)
- name: tolerance
  value: 0.0200713
  unit: rad/s
  source: 1.15°/s, UR e-Series safety-limit tolerances (PolyScope 5 manual), joint speed
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
requirements:
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
implementation_note: Implemented by the monitor 'joint_speed' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
