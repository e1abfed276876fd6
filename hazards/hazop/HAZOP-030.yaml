schema_version: '1'
uid: HAZOP-030
revision: 1
status: proposed
active: true
title: 'reference_trajectory/timing: BEFORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: reference_trajectory
characteristic: timing
guideword: before
deviation: Force set-point applied before contact is established
causes:
- Contact detection wrong
- Surface farther than planned
consequences:
- Force loop accelerates the tool into free space
safeguards:
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
faults:
- wall_shift
occurrence: 3
actions: []
hazards:
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
requirements:
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
- {uid: SR-012, fingerprint: PkLVdUmBqqllVt6DhlARR-elcXBkauA6bQEID0xc7cE}
