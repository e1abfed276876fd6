schema_version: '1'
uid: HAZOP-048
revision: 1
status: proposed
active: true
title: 'contact_surface/position: AS WELL AS'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: contact_surface
characteristic: position
guideword: as-well-as
deviation: An obstacle or body part as well as the surface
causes:
- Person reaches in
- Object left on the surface
consequences:
- Clamping or impact
safeguards:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
faults:
- obstacle
occurrence: 4
actions: []
hazards:
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
requirements:
- {uid: SR-001, fingerprint: oyocq__Hnmhnvnh8_UT8jAPKXXXMwxXnulTfiXB8UIg}
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
- {uid: SR-005, fingerprint: WaHpP7xIZkmWSL56U03-QmV-Q0BDrR2h-p4ID3DnKJU}
