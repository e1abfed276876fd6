schema_version: '1'
uid: HAZOP-006
revision: 1
status: proposed
active: true
title: 'force_signal/value: REVERSE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: value
guideword: reverse
deviation: Force sign inverted
causes:
- Wrong frame transformation
- Sign convention error in the integration
consequences:
- Force loop acts with positive feedback; force grows until saturation
safeguards:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- force_gain
occurrence: 2
actions: []
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
requirements:
- {uid: SR-001, fingerprint: oyocq__Hnmhnvnh8_UT8jAPKXXXMwxXnulTfiXB8UIg}
- {uid: SR-014, fingerprint: w_5MYV0e-sxiECjabsvfsmQ2jK-xQtEgUwLpw18qgPA}
comments: A gain of -1 in the fault layer reproduces it.
