schema_version: '1'
uid: HAZOP-014
revision: 1
status: proposed
active: true
title: 'encoder_signals/value: AS WELL AS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: encoder_signals
characteristic: value
guideword: as-well-as
deviation: Noise or a glitch on a reading
causes:
- Electrical disturbance
consequences:
- Derivative term amplifies the glitch into a torque pulse
safeguards:
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
faults:
- encoder_offset
occurrence: 3
actions: []
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
requirements:
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
- {uid: SR-009, fingerprint: O7miRCXGRUepKQTvAYNOTycbAlBq_VTj9FtHE8qAJAc}
comments: A short offset window of the fault layer reproduces a glitch.
