schema_version: '1'
uid: HAZOP-034
revision: 1
status: proposed
active: true
title: 'ik_output/value: PART OF'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: ik_output
characteristic: value
guideword: part-of
deviation: q4/q6 undetermined at the wrist singularity
causes:
- q5 = 0
consequences:
- q4 + q6 only defined; arbitrary split
safeguards:
- {uid: SF-SINGULARITY, fingerprint: 11EWcKbJ7LGmwThe-de-jB0-FEBSdMMbikzZtvKiWm8}
faults: []
occurrence: 3
actions: []
hazards:
- {uid: HZ-012, fingerprint: M6oIlT4SUC5TQndGmhD1xu3lsvHyoDTFAm17GAzafiY}
requirements:
- {uid: SR-010, fingerprint: MZoEA4_vLLS7qGKHunhvgV7RCD3iOO44DX23FspnNTI}
