schema_version: '1'
uid: HAZOP-029
revision: 1
status: proposed
active: true
title: 'reference_trajectory/timing: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: timing
guideword: late
deviation: Reference released late after a freeze
causes:
- Network outage upstream
consequences:
- Step in the reference when released
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-IK-JUMP, fingerprint: STj_LjJZZLHBR8c9u6SSf78m5oS1bkYxZd5CC_n5-kw}
faults:
- reference_freeze
occurrence: 4
actions: []
hazards:
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
