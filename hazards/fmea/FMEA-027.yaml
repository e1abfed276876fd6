schema_version: '1'
uid: FMEA-027
revision: 3
status: proposed
active: true
title: 'Controller: Customary J^-1 error law diverges at large errors'
item: Controller (control law)
function: Converge to the reference with the modified error law
failure_mode: Customary J^-1 error law diverges at large errors
causes:
- Large initial error (position up to 0.3 m, orientation up to 90°)
- Reference near a singularity
local_effect: Joint error from J^-1 linearisation wrong
next_higher_effect: Loop diverges
end_effect: Loss of position control
hazards:
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
detection_method: Cartesian/joint error bounds; singularity proximity
prevention_controls:
- Use the modified IK-based error law (the paper's eq. 13)
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-JOINT-ERROR, fingerprint: OBH4Xo0yejF0Ncwh3RhXL6JG11IHUXCGB9bNiNwakFg}
- {uid: SF-SINGULARITY, fingerprint: 11EWcKbJ7LGmwThe-de-jB0-FEBSdMMbikzZtvKiWm8}
faults:
- payload
ratings:
  severity: 9
  occurrence: 4
  detection: 3
actions:
- Run only the modified schemes outside comparison studies (forceguard sweep quantifies the customary
  schemes' divergence)
action_owner: safety lead
action_status: done
action_evidence:
- 'README, ''The stability study and the paper''s claim'': `forceguard sweep` measures the customary
  schemes'' divergence'
revised:
  severity: 9
  occurrence: 2
  detection: 3
