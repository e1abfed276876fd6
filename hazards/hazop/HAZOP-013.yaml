schema_version: '1'
uid: HAZOP-013
revision: 1
status: proposed
active: true
title: 'encoder_signals/value: MORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: encoder_signals
characteristic: value
guideword: more
deviation: Reading offset by a constant (either sign)
causes:
- Encoder slip
- Wrong homing
consequences:
- Real tool displaced from the reference
safeguards:
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
- {uid: SF-JOINT-LIMITS, fingerprint: -7pMTP0sDkgJ79h1KWZEqJXwMiXYtsFEUiQbDX0aRUY}
faults:
- encoder_offset
occurrence: 3
actions: []
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-016, fingerprint: POYvCpswXi-wUDULKOptP3PuYKEe0DbCrPVudHK9qP4}
requirements:
- {uid: SR-006, fingerprint: dzLoJolZe9ydW5IEsk6PqOSd5zU_oWYT6EGov3sfUdk}
- {uid: SR-008, fingerprint: IXjGnen8azffiLm2KMwIvD1JLcyN4jZFB2IkLm1yMq8}
- {uid: SR-012, fingerprint: PkLVdUmBqqllVt6DhlARR-elcXBkauA6bQEID0xc7cE}
