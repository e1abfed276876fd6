schema_version: '1'
uid: HAZOP-061
revision: 1
status: proposed
active: true
title: 'stop_path/reaction: AFTER'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: stop_path
characteristic: reaction
guideword: after
deviation: Motion resumes after a stop without an explicit reset
causes:
- Stop not latched
- Restart command from another source
consequences:
- The arm starts near a person
safeguards: []
faults: []
actions: []
hazards:
- {uid: HZ-024, fingerprint: gZfoHezWBiUdFAFj-_bQ7VufKFOWoKeYc6xA64hAjoI}
requirements: []
comments: The guard latches until reset() (FMEA-025); the manual reset device and start interlock
  are the integrator's (HZ-024).
