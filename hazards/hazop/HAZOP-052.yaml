schema_version: '1'
uid: HAZOP-052
revision: 1
status: proposed
active: true
title: 'contact_surface/stiffness: LESS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: contact_surface
characteristic: stiffness
guideword: less
deviation: Surface softer than assumed
causes:
- Compliant workpiece
consequences:
- Deeper penetration at the same force; slower force response
safeguards:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults: []
occurrence: 3
actions: []
hazards: []
requirements: []
comments: 'No hazard: the force stays at the set-point; tracking quality drops.'
