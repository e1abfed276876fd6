schema_version: '1'
uid: HAZOP-019
revision: 1
status: proposed
active: true
title: 'reference_trajectory/position: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: position
guideword: no-not
deviation: No reference (frozen at the last value)
causes:
- Planner stall
- Network outage
consequences:
- Tool stops on the surface while time runs on
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- reference_freeze
occurrence: 4
actions: []
hazards:
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
