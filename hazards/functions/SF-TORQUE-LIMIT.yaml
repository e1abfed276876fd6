schema_version: '1'
uid: SF-TORQUE-LIMIT
revision: 2
status: proposed
active: true
title: Torque command limits
monitor_id: torque_limit
description: Clips torque commands to the drive limits and stops on persistent saturation.
parameters:
- name: fraction_of_rated
  value: 1.0
  unit: '1'
  source: the robot's rated torque limits (its description)
- name: max_saturated_cycles
  value: 200
  unit: '1'
  source: SR-009; the start transient saturates for fewer
reaction: stop1
max_response_time_s: 0.103
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-006, fingerprint: zZOo9yLyVmMlonw4N0S-wuMzSJSbwV7YoonYw7bV-6k}
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-017, fingerprint: r2wjESNEelToeGImWOasCxcEPL8-gONqLhlS4EzuR4I}
requirements:
- {uid: SR-009, fingerprint: O7miRCXGRUepKQTvAYNOTycbAlBq_VTj9FtHE8qAJAc}
implementation_note: Implemented by the monitor 'torque_limit' of the monitors package; sim.monitor_set
  builds its config from the parameters above (each named as the config field it sets) and the reaction,
  and the parameter-integrity function (SF-PARAM-INTEGRITY) refuses a monitor set that differs from
  them.
