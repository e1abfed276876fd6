schema_version: '1'
uid: HAZOP-045
revision: 1
status: proposed
active: true
title: 'contact_surface/position: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: contact_surface
characteristic: position
guideword: no-not
deviation: No surface (removed or gives way)
causes:
- Fixture failure
- Workpiece removed
consequences:
- Force loop accelerates the tool through the plane
safeguards:
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
faults:
- wall_removed
occurrence: 3
actions: []
hazards:
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
requirements:
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
- {uid: SR-007, fingerprint: wa2hwJokWW_0Z0pbcwNBCb-BHHTlGefw_8NM8q522kk}
- {uid: SR-012, fingerprint: PkLVdUmBqqllVt6DhlARR-elcXBkauA6bQEID0xc7cE}
