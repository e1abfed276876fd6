schema_version: '1'
uid: HAZOP-062
revision: 1
status: proposed
active: true
title: 'brakes/holding: NO-NOT'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: brakes
characteristic: holding
guideword: no-not
deviation: A brake does not hold with power off
causes:
- Worn lining
- Contamination
- Coil supply stuck on
consequences:
- The arm sinks or falls
safeguards: []
faults: []
actions: []
hazards:
- {uid: HZ-026, fingerprint: GkpmfVz2CPeVxk40iRLt4KZTeM9RgFCpqGfpwWp6Ujw}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
requirements: []
