schema_version: '1'
uid: HAZOP-051
revision: 1
status: proposed
active: true
title: 'contact_surface/stiffness: MORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: contact_surface
characteristic: stiffness
guideword: more
deviation: Surface stiffer than assumed
causes:
- Different material
consequences:
- Force loop gain too high; chatter or bouncing at contact
safeguards:
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
faults:
- wall_shift
occurrence: 3
actions: []
hazards:
- {uid: HZ-002, fingerprint: SGGb-mxsSqpNUVUYgkCk9N2yBTfUjZWmKCM7y345JEU}
requirements:
- {uid: SR-002, fingerprint: b-lOOPjh2EYOm8w2_wvgCME-zFj34FkygO86c5Nxjlk}
comments: Tested through the impact it causes (early contact).
