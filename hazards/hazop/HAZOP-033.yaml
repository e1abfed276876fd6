schema_version: '1'
uid: HAZOP-033
revision: 1
status: proposed
active: true
title: 'ik_output/value: MORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: ik_output
characteristic: value
guideword: more
deviation: Solution outside the joint ranges
causes:
- Reference at the edge of the workspace
consequences:
- Joint driven to the end stop
safeguards:
- {uid: SF-JOINT-LIMITS, fingerprint: -7pMTP0sDkgJ79h1KWZEqJXwMiXYtsFEUiQbDX0aRUY}
faults:
- encoder_offset
occurrence: 3
actions: []
hazards:
- {uid: HZ-016, fingerprint: POYvCpswXi-wUDULKOptP3PuYKEe0DbCrPVudHK9qP4}
requirements:
- {uid: SR-008, fingerprint: IXjGnen8azffiLm2KMwIvD1JLcyN4jZFB2IkLm1yMq8}
