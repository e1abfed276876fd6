schema_version: '1'
uid: HAZOP-008
revision: 1
status: proposed
active: true
title: 'force_signal/timing: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: timing
guideword: no-not
deviation: No new samples (stale or frozen)
causes:
- Sensor freeze
- Driver thread blocked
consequences:
- Force loop acts on a stale value
safeguards:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- force_freeze
- force_dropout
occurrence: 4
actions: []
hazards:
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
requirements:
- {uid: SR-003, fingerprint: e5qZbKmnjsE6XjM1G8xwYJ6ioWl-n7dPcZtV6AsME64}
