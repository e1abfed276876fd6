schema_version: '1'
uid: HAZOP-060
revision: 1
status: proposed
active: true
title: 'stop_path/reaction: LATE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: stop_path
characteristic: reaction
guideword: late
deviation: The stop reaches the drives late
causes:
- Missed control cycles
- Communication delay to the drives
consequences:
- Extra motion before torque is removed
safeguards:
- {uid: SF-WATCHDOG, fingerprint: MbEwmCp5tctbD3KvTsm04P54XLj2cTYRoXwBMw-mmZQ}
faults: []
actions: []
hazards:
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
requirements: []
