schema_version: '1'
uid: HAZOP-011
revision: 1
status: proposed
active: true
title: 'force_signal/timing: AFTER'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: timing
guideword: after
deviation: An older sample used after a newer one (out of order)
causes:
- Multi-threaded interface without ordering
consequences:
- Force appears to jump back and forth
safeguards:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
faults:
- force_spike
occurrence: 2
actions: []
hazards:
- {uid: HZ-006, fingerprint: zZOo9yLyVmMlonw4N0S-wuMzSJSbwV7YoonYw7bV-6k}
requirements:
- {uid: SR-003, fingerprint: e5qZbKmnjsE6XjM1G8xwYJ6ioWl-n7dPcZtV6AsME64}
