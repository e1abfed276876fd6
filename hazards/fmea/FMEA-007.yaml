schema_version: '1'
uid: FMEA-007
revision: 1
status: proposed
active: true
title: 'Joint encoders: Constant offset on one joint'
item: Joint encoders (6)
function: Measure joint positions for the controller and the monitors
failure_mode: Constant offset on one joint
causes:
- Encoder slipped on its shaft
- Wrong homing
local_effect: Joint position wrong by a constant
next_higher_effect: Controller drives the real joint off by the offset
end_effect: Tool off the path; possible end-stop hit
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-016, fingerprint: POYvCpswXi-wUDULKOptP3PuYKEe0DbCrPVudHK9qP4}
detection_method: Joint/Cartesian error bounds, workspace, joint limits
prevention_controls:
- Homing check against an index pulse at start-up
detection_controls:
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-WORKSPACE, fingerprint: Hn88JVgjWS2R9sPHy_gbjbR003kJaUA5P7h313dZmbc}
- {uid: SF-JOINT-LIMITS, fingerprint: -7pMTP0sDkgJ79h1KWZEqJXwMiXYtsFEUiQbDX0aRUY}
faults:
- encoder_offset
ratings:
  severity: 9
  occurrence: 3
  detection: 4
actions: []
action_status: none
