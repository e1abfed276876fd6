schema_version: '1'
uid: HAZOP-032
revision: 1
status: proposed
active: true
title: 'ik_output/value: NO'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: ik_output
characteristic: value
guideword: no-not
deviation: No IK solution (pose unreachable)
causes:
- Reference outside the workspace
consequences:
- Controller without a joint reference
safeguards:
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- wall_removed
occurrence: 2
actions: []
hazards:
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
requirements:
- {uid: SR-012, fingerprint: PkLVdUmBqqllVt6DhlARR-elcXBkauA6bQEID0xc7cE}
comments: Reached in simulation when the lost surface lets the force loop drive the tool to the workspace
  edge.
