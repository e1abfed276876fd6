schema_version: '1'
uid: HAZOP-001
revision: 1
status: proposed
active: true
title: 'force_signal/value: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: value
guideword: no-not
deviation: Force reads zero although the tool is in contact
causes:
- Sensor dropout with zero substitution
- Cable break
consequences:
- Force loop pushes harder to reach the set-point
- Contact force rises without bound
safeguards:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- force_dropout
occurrence: 4
actions: []
hazards:
- {uid: HZ-004, fingerprint: iDkbartaiAV5SR_AvqjivtTY5LhXNo3Bb5OkbyTd4ds}
requirements:
- {uid: SR-003, fingerprint: e5qZbKmnjsE6XjM1G8xwYJ6ioWl-n7dPcZtV6AsME64}
