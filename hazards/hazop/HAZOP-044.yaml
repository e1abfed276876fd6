schema_version: '1'
uid: HAZOP-044
revision: 1
status: proposed
active: true
title: 'torque_command/timing: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: torque_command
characteristic: timing
guideword: late
deviation: Command delayed
causes:
- Network congestion
consequences:
- Phase lag; oscillation
safeguards:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- comm_delay
occurrence: 4
actions: []
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-011, fingerprint: 0lAPyuXYx_3wURmS-U6yELgQ1IuMRqYU0KtV4B8jXS4}
