schema_version: '1'
uid: SF-STOP-INPUT
revision: 2
status: proposed
active: true
title: Protective-stop input, latched until an explicit reset
monitor_id: stop_input
description: 'Stops the arm while the cell''s protective-stop input demands it (guard door open, light
  curtain broken). The guard latches the stop: its state never falls back to RUN by itself, and its
  reset() is refused while the demand is still on, so the arm restarts only after the demand is gone
  and an explicit reset.'
parameters: []
reaction: stop1
max_response_time_s: 0.002
plr: d
target_pfhd: 5.0e-07
hazards:
- {uid: HZ-024, fingerprint: gZfoHezWBiUdFAFj-_bQ7VufKFOWoKeYc6xA64hAjoI}
requirements:
- {uid: SR-020, fingerprint: K9dyWeU37RVidwEdR2QffWP5C8X8z_3ZQFwaKWSsNDw}
implementation_note: Implemented by the monitor 'stop_input' of the monitors package, reading the
  cell's input register (monitors.CellInputs); the latch is the guard's safe-state machine (a stop
  never lowers by itself) and GuardedController.reset.
