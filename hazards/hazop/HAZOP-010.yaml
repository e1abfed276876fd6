schema_version: '1'
uid: HAZOP-010
revision: 1
status: proposed
active: true
title: 'force_signal/timing: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: timing
guideword: late
deviation: Samples delayed by several periods
causes:
- Buffering in the sensor interface
consequences:
- Phase lag; force oscillation or overshoot at contact
safeguards:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
faults:
- comm_delay
occurrence: 3
actions: []
hazards:
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
requirements:
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
- {uid: SR-003, fingerprint: e5qZbKmnjsE6XjM1G8xwYJ6ioWl-n7dPcZtV6AsME64}
