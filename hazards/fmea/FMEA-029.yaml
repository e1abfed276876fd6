schema_version: '1'
uid: FMEA-029
revision: 2
status: proposed
active: true
title: 'Controller: Force prediction with a wrong environment model'
item: Controller (force path)
function: Compensate the age of a late force sample with the environment model (K_E, wall)
failure_mode: Force prediction with a wrong environment model
causes:
- Environment stiffness K_E mis-estimated
- Wall position or normal off
local_effect: Predicted force biased while the sample is late
next_higher_effect: Force loop regulates to a wrong force until the late measurement corrects it
end_effect: Excessive or lost contact force
hazards:
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
- {uid: HZ-015, fingerprint: yR5WKpk3hhd-8YotAIl7e6UxwrPxCSTN30C4DohUDFw}
detection_method: The monitors judge the raw sensed force, never the prediction; stale-signal check
  on the sample age
prevention_controls:
- The late measurement corrects the model's bias (Smith-predictor form); prediction off for fresh
  or unstamped samples and beyond its maximum age
detection_controls:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
faults:
- comm_delay
ratings:
  severity: 8
  occurrence: 3
  detection: 4
actions:
- Measure the sweep with K_E at 0.5x and 2x and the wall off by 5 mm (README, stability study)
action_owner: safety lead
action_status: done
action_evidence:
- README, 'The stability study and the paper's claim', 'Robustness to a wrong contact model' (fp_stiffness
  and fp_wall_offset sweeps)
