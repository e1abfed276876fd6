schema_version: '1'
uid: HAZOP-018
revision: 1
status: proposed
active: true
title: 'encoder_signals/timing: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: encoder_signals
characteristic: timing
guideword: late
deviation: Joint state delayed by several cycles
causes:
- Bus latency
consequences:
- Phase lag in the joint PD; oscillation
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults:
- comm_delay
occurrence: 3
actions: []
hazards:
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-011, fingerprint: 0lAPyuXYx_3wURmS-U6yELgQ1IuMRqYU0KtV4B8jXS4}
