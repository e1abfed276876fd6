schema_version: '1'
uid: HAZOP-022
revision: 1
status: proposed
active: true
title: 'reference_trajectory/position: AS WELL AS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: position
guideword: as-well-as
deviation: Step or jump added to the reference
causes:
- Reference released after a freeze
- Planner discontinuity
consequences:
- Large error; fast motion towards the reference
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
- {uid: SF-IK-JUMP, fingerprint: STj_LjJZZLHBR8c9u6SSf78m5oS1bkYxZd5CC_n5-kw}
faults:
- reference_freeze
occurrence: 4
actions: []
hazards:
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
