schema_version: '1'
uid: HAZOP-003
revision: 2
status: proposed
active: true
title: 'force_signal/value: LESS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: value
guideword: less
deviation: Force reads lower than the contact force
causes:
- Bias drift
- Gain error < 1
- Wrong calibration
consequences:
- Real contact force above the set-point
- Penetration into the surface grows
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- force_bias
- force_gain
occurrence: 4
actions:
- Add a torque-based redundant force estimate (FMEA-002)
action_owner: safety lead
action_due: '2027-03-31'
hazards:
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
requirements:
- {uid: SR-014, fingerprint: w_5MYV0e-sxiECjabsvfsmQ2jK-xQtEgUwLpw18qgPA}
