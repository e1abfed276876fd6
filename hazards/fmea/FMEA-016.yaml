schema_version: '1'
uid: FMEA-016
revision: 1
status: proposed
active: true
title: 'IK / reference generation: Reference outside the joint ranges'
item: IK / reference generation
function: Give the joint reference IK(X_ref) on the branch nearest the current joints
failure_mode: Reference outside the joint ranges
causes:
- Task placed at the edge of the workspace
- Large initial error
local_effect: IK solution beyond a joint limit
next_higher_effect: Controller drives a joint to its end stop
end_effect: End-stop impact
hazards:
- {uid: HZ-016, fingerprint: POYvCpswXi-wUDULKOptP3PuYKEe0DbCrPVudHK9qP4}
detection_method: Joint-limit check
prevention_controls: []
detection_controls:
- {uid: SF-JOINT-LIMITS, fingerprint: -7pMTP0sDkgJ79h1KWZEqJXwMiXYtsFEUiQbDX0aRUY}
faults: []
ratings:
  severity: 6
  occurrence: 3
  detection: 3
actions: []
action_status: none
