schema_version: '1'
uid: HAZOP-023
revision: 1
status: proposed
active: true
title: 'reference_trajectory/position: PART OF'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: position
guideword: part-of
deviation: Orientation part of the reference wrong or missing
causes:
- Orientation not set in the task
consequences:
- Tool tilted against the surface; edge contact
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- payload
occurrence: 2
actions: []
hazards:
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
comments: The test uses the closest available cause (model mismatch raising the orientation error).
