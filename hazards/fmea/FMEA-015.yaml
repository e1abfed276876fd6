schema_version: '1'
uid: FMEA-015
revision: 1
status: proposed
active: true
title: 'IK / reference generation: Branch flip of q4/q6 near q5 = 0'
item: IK / reference generation
function: Give the joint reference IK(X_ref) on the branch nearest the current joints
failure_mode: Branch flip of q4/q6 near q5 = 0
causes:
- Reference close to the wrist singularity
- No nearest-branch selection
local_effect: Joint reference jumps by ≈ π
next_higher_effect: Controller commands a fast wrist rotation
end_effect: Wrist strikes a person or the surface
hazards:
- {uid: HZ-012, fingerprint: M6oIlT4SUC5TQndGmhD1xu3lsvHyoDTFAm17GAzafiY}
detection_method: IK jump and singularity checks
prevention_controls:
- Nearest-branch IK
- Task placed with q5 far from 0
detection_controls:
- {uid: SF-IK-JUMP, fingerprint: STj_LjJZZLHBR8c9u6SSf78m5oS1bkYxZd5CC_n5-kw}
- {uid: SF-SINGULARITY, fingerprint: 11EWcKbJ7LGmwThe-de-jB0-FEBSdMMbikzZtvKiWm8}
faults: []
ratings:
  severity: 9
  occurrence: 3
  detection: 3
actions: []
action_status: none
