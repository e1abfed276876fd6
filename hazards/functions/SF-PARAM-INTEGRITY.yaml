schema_version: '1'
uid: SF-PARAM-INTEGRITY
revision: 1
status: proposed
active: true
title: Parameter integrity of the monitor set
monitor_id: parameter_integrity
description: The monitor set built from the safety-function records carries every limit it set and
  their fingerprint (SHA-256 of the canonical limits); when the guard is built it compares each monitor's
  config with them and refuses the set (an error naming each monitor removed and each field changed)
  before the first control cycle.
parameters: []
reaction: stop0
max_response_time_s: 0.001
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-032, fingerprint: PAZt2HTDNB2c6Z0PKyu6fB_rAAUMHvNjqVxXIhJfpQ4}
requirements:
- {uid: SR-015, fingerprint: hQBxK3kVkyDWbzZJywLk5wtQgFqUaWPtlJ_pGtZOXTM}
implementation_note: Implemented by the monitor 'parameter_integrity' of the monitors package (monitors.integrity);
  sim.monitor_set adds it to every set built from records whose SF-PARAM-INTEGRITY is active. It acts
  at construction (the guard starts no control cycle), so its reaction is a refusal to start, recorded
  as category 0.
