schema_version: '1'
uid: HAZOP-050
revision: 1
status: proposed
active: true
title: 'contact_surface/position: OTHER THAN'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: contact_surface
characteristic: position
guideword: other-than
deviation: Contact with a person instead of the surface
causes:
- Person between tool and surface
consequences:
- The set-point force and more applied to the body
safeguards:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
faults:
- obstacle
occurrence: 3
actions: []
hazards:
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
requirements:
- {uid: SR-001, fingerprint: oyocq__Hnmhnvnh8_UT8jAPKXXXMwxXnulTfiXB8UIg}
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
