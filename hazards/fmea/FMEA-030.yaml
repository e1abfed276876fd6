schema_version: '1'
uid: FMEA-030
revision: 2
status: proposed
active: true
title: 'Guard reaction: Braked stop in contact while the environment keeps moving'
item: Software monitors (guard)
function: Bring the arm to a safe state without creating a new hazard
failure_mode: Braked stop in contact while the environment keeps moving
causes:
- Category-0 stop at an impact (a marginal model-residual trip)
- Surface or body part still moving into the tool after the stop
local_effect: Brakes hold the arm against the moving surface
next_higher_effect: Contact force rises without bound while stopped
end_effect: Clamping created by the safety reaction itself
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
- {uid: HZ-003, fingerprint: JRRTXCSyznudceyXEFOrb-x82CNnHog7lRP6q3Po37E}
detection_method: Contact force and sensor sanity monitors while stopping; stop monitoring of the
  release path
prevention_controls:
- A residual trip in contact (> 25 N, signal otherwise healthy) is a category-1 stop
- A stop in contact backs the tool off along the task's force direction (0.25 m/s, at most 5 cm) before
  torque is removed (GuardConfig.contact_release)
detection_controls:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
faults:
- wall_shift
ratings:
  severity: 9
  occurrence: 3
  detection: 4
actions:
- Keep tests/test_faults/test_faults_clamp_release.py (fails with the release switched off); torque-loss
  and payload causes still end in category 0 below 25 N
action_owner: safety lead
action_status: done
action_evidence:
- tests/test_faults/test_faults_clamp_release.py (fails with the release switched off)
revised:
  severity: 9
  occurrence: 2
  detection: 3
