schema_version: '1'
uid: HAZOP-015
revision: 1
status: proposed
active: true
title: 'encoder_signals/value: PART OF'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: encoder_signals
characteristic: value
guideword: part-of
deviation: One joint of six delivers a wrong value
causes:
- Single encoder fault
consequences:
- 'As a stuck or offset joint: displaced tool'
safeguards:
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- encoder_stuck
- encoder_offset
occurrence: 3
actions: []
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
