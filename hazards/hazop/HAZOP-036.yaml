schema_version: '1'
uid: HAZOP-036
revision: 1
status: proposed
active: true
title: 'ik_output/timing: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: ik_output
characteristic: timing
guideword: late
deviation: IK computation overruns the control period
causes:
- Slow solver
consequences:
- Missed cycle
safeguards:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- comm_delay
occurrence: 2
actions: []
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
requirements:
- {uid: SR-011, fingerprint: 0lAPyuXYx_3wURmS-U6yELgQ1IuMRqYU0KtV4B8jXS4}
