schema_version: '1'
uid: HAZOP-005
revision: 1
status: proposed
active: true
title: 'force_signal/value: PART OF'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: value
guideword: part-of
deviation: Only some force components are valid
causes:
- One strain-gauge bridge failed
consequences:
- Force along one axis unobserved; force loop pushes along it
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- force_gain
occurrence: 3
actions: []
hazards:
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
requirements:
- {uid: SR-014, fingerprint: w_5MYV0e-sxiECjabsvfsmQ2jK-xQtEgUwLpw18qgPA}
