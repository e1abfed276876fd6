schema_version: '1'
uid: HAZOP-002
revision: 1
status: proposed
active: true
title: 'force_signal/value: MORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: value
guideword: more
deviation: Force reads higher than the contact force
causes:
- Gain error > 1
- Positive bias
consequences:
- Controller presses less than intended; force too low for the task
- Impedance loop retracts
safeguards:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- force_gain
- force_bias
occurrence: 3
actions: []
hazards: []
requirements: []
comments: 'Quality issue only: the real force is below the set-point.'
