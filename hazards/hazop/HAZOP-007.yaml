schema_version: '1'
uid: HAZOP-007
revision: 1
status: proposed
active: true
title: 'force_signal/value: OTHER THAN'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_signal
characteristic: value
guideword: other-than
deviation: Force value is NaN or garbage
causes:
- ADC fault
- Corrupted frame
consequences:
- NaN propagates into the torque
safeguards:
- {uid: SF-FINITE, fingerprint: JMSv6_UGKnN3u7Fu-QsicEUIRsoEBOmhas5jvBNLbaQ}
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- force_nan
occurrence: 2
actions: []
hazards:
- {uid: HZ-005, fingerprint: E1_Lp86acV3kvCJ_RMXAeuSzVC_0OEc9jt-Rj5DkZbk}
requirements:
- {uid: SR-004, fingerprint: 8URNHSIyeC1N6R6YhhO-OH0s-VffTh6_DW_lZ2WZ7J4}
