schema_version: '1'
uid: HAZOP-053
revision: 1
status: proposed
active: true
title: 'control_cycle/timing: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: control_cycle
characteristic: timing
guideword: no-not
deviation: A cycle is skipped
causes:
- CPU overload
- Lost packet
consequences:
- Last torque held for a period
safeguards:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- packet_loss
occurrence: 4
actions: []
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
requirements:
- {uid: SR-011, fingerprint: 0lAPyuXYx_3wURmS-U6yELgQ1IuMRqYU0KtV4B8jXS4}
