schema_version: '1'
uid: HAZOP-035
revision: 1
status: proposed
active: true
title: 'ik_output/value: OTHER THAN'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: ik_output
characteristic: value
guideword: other-than
deviation: Solution on another branch (flip of q4/q6 by ≈ π)
causes:
- Near q5 = 0 without nearest-branch selection
consequences:
- Fast wrist rotation
safeguards:
- {uid: SF-IK-JUMP, fingerprint: STj_LjJZZLHBR8c9u6SSf78m5oS1bkYxZd5CC_n5-kw}
- {uid: SF-SINGULARITY, fingerprint: 11EWcKbJ7LGmwThe-de-jB0-FEBSdMMbikzZtvKiWm8}
faults: []
occurrence: 3
actions: []
hazards:
- {uid: HZ-012, fingerprint: M6oIlT4SUC5TQndGmhD1xu3lsvHyoDTFAm17GAzafiY}
requirements:
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
