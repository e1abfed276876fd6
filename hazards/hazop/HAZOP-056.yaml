schema_version: '1'
uid: HAZOP-056
revision: 1
status: proposed
active: true
title: 'control_cycle/sequence: BEFORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: control_cycle
characteristic: sequence
guideword: before
deviation: Torque sent before the monitors have checked it
causes:
- Guard bypassed in a code path
consequences:
- Unchecked torque reaches the drives
safeguards:
- {uid: SF-FINITE, fingerprint: JMSv6_UGKnN3u7Fu-QsicEUIRsoEBOmhas5jvBNLbaQ}
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
faults:
- torque_runaway
occurrence: 2
actions: []
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
- {uid: SR-009, fingerprint: O7miRCXGRUepKQTvAYNOTycbAlBq_VTj9FtHE8qAJAc}
comments: The guard computes the output and checks it in the same call; tests assert it.
