schema_version: '1'
uid: HAZOP-039
revision: 1
status: proposed
active: true
title: 'torque_command/value: LESS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: torque_command
characteristic: value
guideword: less
deviation: Torque lower than commanded (saturation)
causes:
- Current limit
- Thermal derating
consequences:
- Arm lags and sags
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
faults:
- torque_saturation
occurrence: 3
actions: []
hazards:
- {uid: HZ-017, fingerprint: r2wjESNEelToeGImWOasCxcEPL8-gONqLhlS4EzuR4I}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-009, fingerprint: O7miRCXGRUepKQTvAYNOTycbAlBq_VTj9FtHE8qAJAc}
