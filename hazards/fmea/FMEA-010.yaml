schema_version: '1'
uid: FMEA-010
revision: 1
status: proposed
active: true
title: 'Drives and amplifiers: Runaway (uncommanded) torque'
item: Drives and amplifiers (6)
function: Produce the commanded joint torques
failure_mode: Runaway (uncommanded) torque
causes:
- Shorted output stage
- Corrupted command
local_effect: Joint torque not as commanded
next_higher_effect: Arm accelerates
end_effect: Overspeed; impact
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
detection_method: Speed limits (joint, TCP, elbow); torque limit
prevention_controls: []
detection_controls:
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
- {uid: SF-TCP-SPEED, fingerprint: _4pzBlbwI6sQ36ccABdzjoTeGI5vgXf2n-PehdJYXYY}
- {uid: SF-ELBOW-SPEED, fingerprint: pg2eHkoqLyp960Cy8dEzl_SQ_AfeCuILn6jcZmfSh2s}
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
faults:
- torque_runaway
ratings:
  severity: 10
  occurrence: 2
  detection: 3
actions: []
action_status: none
