schema_version: '1'
uid: HAZOP-026
revision: 1
status: proposed
active: true
title: 'reference_trajectory/timing: MORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: timing
guideword: more
deviation: Reference moves faster than planned
causes:
- Time scaling error
consequences:
- Tool overspeed
safeguards:
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
faults:
- reference_freeze
occurrence: 3
actions: []
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-014, fingerprint: CRIKRsYOsHCS_4Lm3at2vqZf3pY0sHOJqNKlTVQCxM8}
requirements:
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
comments: Catch-up after a freeze is the injectable form.
