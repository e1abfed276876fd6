schema_version: '1'
uid: SF-DRIVE-FEEDBACK
revision: 2
status: proposed
active: true
title: Safety outputs read back
monitor_id: drive_feedback
description: 'Reads back drive power, the STO contacts and the brake outputs against what the monitoring
  channel sent the cycle before: power lost while running, or an output that did not switch, is a
  category 0 stop.'
parameters: []
reaction: stop0
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
requirements:
- {uid: SR-102, fingerprint: firpgGmY9sDUBPl9lKbbob5YaYWHiC_-RZrdk9QvqmU}
implementation_note: Implemented by the monitor 'drive_feedback' of the monitors package, run by the
  guard in its two-channel mode (channels=2) only; sim.monitor_set builds its config from the parameters
  above (each named as the config field it sets) and the reaction.
