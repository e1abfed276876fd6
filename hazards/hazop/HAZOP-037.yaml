schema_version: '1'
uid: HAZOP-037
revision: 1
status: proposed
active: true
title: 'torque_command/value: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: torque_command
characteristic: value
guideword: no-not
deviation: No torque on a joint
causes:
- Amplifier trip
- Motor open circuit
consequences:
- Arm sags under gravity
safeguards:
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- torque_loss
occurrence: 3
actions: []
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
requirements:
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-013, fingerprint: lMLX01wBRwUy6MFpXtZGESdH73rsHXCIwcGPbMYBsMA}
