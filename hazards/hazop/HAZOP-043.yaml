schema_version: '1'
uid: HAZOP-043
revision: 1
status: proposed
active: true
title: 'torque_command/timing: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: torque_command
characteristic: timing
guideword: no-not
deviation: Command packet lost (last torque held)
causes:
- Network fault
consequences:
- Open loop for the duration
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
