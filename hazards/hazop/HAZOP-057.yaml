schema_version: '1'
uid: HAZOP-057
revision: 1
status: proposed
active: true
title: 'control_cycle/sequence: AFTER'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: control_cycle
characteristic: sequence
guideword: after
deviation: Monitors react only in the next cycle
causes:
- Verdicts applied one cycle late
consequences:
- One extra cycle of motion (1 ms)
safeguards:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
faults:
- wall_shift
occurrence: 3
actions: []
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
requirements:
- {uid: SR-001, fingerprint: oyocq__Hnmhnvnh8_UT8jAPKXXXMwxXnulTfiXB8UIg}
comments: Accounted in the response times (≤ 20 ms).
