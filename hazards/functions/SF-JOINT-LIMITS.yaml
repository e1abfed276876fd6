schema_version: '1'
uid: SF-JOINT-LIMITS
revision: 3
status: proposed
active: true
title: Joint position limits with margin
monitor_id: joint_limits
description: Stops before a joint comes within the margin of its position limit.
parameters:
- name: margin
  value: 0.0872665
  unit: rad
  source: 5°, SR-008, inside the robot's joint limits
- name: tolerance
  value: 0.0872665
  unit: rad
  source: 5°, UR e-Series safety-limit tolerances (PolyScope 5 manual), joint position
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-016, fingerprint: POYvCpswXi-wUDULKOptP3PuYKEe0DbCrPVudHK9qP4}
requirements:
- {uid: SR-008, fingerprint: IXjGnen8azffiLm2KMwIvD1JLcyN4jZFB2IkLm1yMq8}
implementation_note: Implemented by the monitor 'joint_limits' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
