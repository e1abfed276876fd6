schema_version: '1'
uid: HAZOP-041
revision: 1
status: proposed
active: true
title: 'torque_command/value: REVERSE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: torque_command
characteristic: value
guideword: reverse
deviation: Torque sign inverted on a joint
causes:
- Sign error in the drive configuration
consequences:
- Positive feedback; runaway
safeguards:
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
faults:
- torque_runaway
occurrence: 2
actions: []
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
requirements:
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
- {uid: SR-009, fingerprint: O7miRCXGRUepKQTvAYNOTycbAlBq_VTj9FtHE8qAJAc}
comments: A runaway torque is the injectable equivalent.
