schema_version: '1'
uid: HAZOP-009
revision: 1
status: proposed
active: true
title: 'force_signal/timing: LESS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: timing
guideword: less
deviation: Samples arrive at a lower rate than the control period
causes:
- Bus overload
consequences:
- Each used sample is older; phase lag in the force loop; oscillation in stiff contact
safeguards:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
faults:
- force_dropout
occurrence: 3
actions: []
hazards:
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
requirements:
- {uid: SR-003, fingerprint: e5qZbKmnjsE6XjM1G8xwYJ6ioWl-n7dPcZtV6AsME64}
