schema_version: '1'
uid: SF-REDUCED-SPEED
revision: 1
status: proposed
active: true
title: Reduced TCP speed while a person may be present
monitor_id: reduced_speed
description: While the cell's presence input is on (a person may be in the working area), removes
  torque (category 0) when the TCP speed exceeds the ISO 10218-1 reduced speed, 250 mm/s. No tolerance
  band, so no reduction is held while the person stays; the full-speed limit stays with SF-TCP-SPEED.
parameters:
- name: max_speed
  value: 0.25
  unit: m/s
  source: ISO 10218-1 (2011 §5.6; 2025 §5.5.3) reduced speed
- name: tolerance
  value: 0.0
  unit: m/s
  source: no reduction band (monitors.reduced_speed)
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
requirements:
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
implementation_note: Implemented by the monitor 'reduced_speed' of the monitors package, reading the
  presence input of the cell's input register (monitors.CellInputs; forceguard simulate --presence,
  the fault kind presence).
