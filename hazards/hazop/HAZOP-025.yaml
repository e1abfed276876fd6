schema_version: '1'
uid: HAZOP-025
revision: 1
status: proposed
active: true
title: 'reference_trajectory/position: OTHER THAN'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: position
guideword: other-than
deviation: Reference near a singularity or unreachable
causes:
- Task placed badly
- Large orientation offset
consequences:
- IK ill-conditioned; joint jumps
safeguards:
- {uid: SF-SINGULARITY, fingerprint: 11EWcKbJ7LGmwThe-de-jB0-FEBSdMMbikzZtvKiWm8}
- {uid: SF-IK-JUMP, fingerprint: STj_LjJZZLHBR8c9u6SSf78m5oS1bkYxZd5CC_n5-kw}
faults: []
occurrence: 3
actions: []
hazards:
- {uid: HZ-012, fingerprint: M6oIlT4SUC5TQndGmhD1xu3lsvHyoDTFAm17GAzafiY}
requirements:
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
