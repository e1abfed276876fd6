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
- {uid: SF-JOINT-ERROR, fingerprint: Bcd1lQsGFeoDJRoFlkX7oHGABC9v_6YMR2mZQDZ0Ftc}
- {uid: SF-CART-ERROR, fingerprint: 7Bq3hPk3J0DgSj6IJ3B1Z_XDSbr5-q5DsN6OVwUnB8o}
faults:
- torque_loss
occurrence: 3
actions: []
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
requirements:
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-013, fingerprint: lMLX01wBRwUy6MFpXtZGESdH73rsHXCIwcGPbMYBsMA}
