schema_version: '1'
uid: HAZOP-054
revision: 1
status: proposed
active: true
title: 'control_cycle/timing: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: control_cycle
characteristic: timing
guideword: late
deviation: Cycle overruns its deadline
causes:
- Operating-system latency
consequences:
- Command late; phase lag
safeguards:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- comm_delay
occurrence: 4
actions: []
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
requirements:
- {uid: SR-011, fingerprint: 0lAPyuXYx_3wURmS-U6yELgQ1IuMRqYU0KtV4B8jXS4}
