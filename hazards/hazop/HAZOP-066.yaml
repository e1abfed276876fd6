schema_version: '1'
uid: HAZOP-066
revision: 1
status: proposed
active: true
title: 'operator/presence: EARLY'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: operator
characteristic: presence
guideword: early
deviation: A person enters before the arm has stopped
causes:
- No interlock between access and stop
consequences:
- The person meets a moving arm
safeguards:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
faults: []
actions: []
hazards:
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
- {uid: HZ-024, fingerprint: gZfoHezWBiUdFAFj-_bQ7VufKFOWoKeYc6xA64hAjoI}
requirements: []
