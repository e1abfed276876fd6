schema_version: '1'
uid: HAZOP-071
revision: 1
status: proposed
active: true
title: 'force_setpoint/value: MORE'
study: {uid: HS-001, fingerprint: -OhzSJYDRBdiAJSL_vLvMOQMR17xSpQ7SGPIiwGNgtY}
element: force_setpoint
characteristic: value
guideword: more
deviation: Set-point above the task's 15 N
causes:
- Wrong task file
- Set-point scaled wrongly
consequences:
- Higher contact force and pressure on a trapped hand
safeguards:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
faults: []
actions: []
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
- {uid: HZ-029, fingerprint: yPB9CzsRmCp5-cpQgdCY7gQWqqaESITuHz_fe7bwX0k}
requirements: []
comments: The force is bounded by the contact-force function; the pressure for the tool's contact
  area is the integrator's (HZ-029).
