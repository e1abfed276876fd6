schema_version: '1'
uid: FMEA-028
revision: 3
status: proposed
active: true
title: 'Software monitors: Model terms shared with the controller are wrong (share_model=True)'
item: Software monitors (guard)
function: Evaluate the tool pose, twist and force residual the monitors judge
failure_mode: Model terms shared with the controller are wrong
causes:
- Defect in the controller's model evaluation (wrong frame, wrong parameter set), with the guard's
  explicit opt-in share_model=True
- Corrupted model data or working buffer, with share_model=True
local_effect: Controller and model-based monitors see the same wrong pose, twist and residual
next_higher_effect: Common-cause failure of the control and of cartesian_error, workspace, tcp_speed
  and the sensor_sanity residual
end_effect: The hazard these monitors mitigate occurs without a trip
hazards:
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
detection_method: Model-free monitors stay independent (contact_force on the raw sensed force, joint_speed,
  joint_limits, torque_limit, finite_values, watchdog); the identity check rejects terms of another
  state
prevention_controls:
- 'Independent channel by default: the guard evaluates its own copy of the robot model (its own Pinocchio
  data and caches) from the measured state: FK, Jacobian, RNEA (not the controller''s CRBA and non-linear
  effects) and the IK of the reference; sharing the controller''s terms is the explicit opt-in GuardConfig
  share_model=True'
- Tests that the default guard never calls the model it was given and evaluates its own copy, and
  that shared and independent evaluation give the same verdicts (tests/test_monitors/test_monitors_fastpath.py)
detection_controls:
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
faults: []
ratings:
  severity: 9
  occurrence: 1
  detection: 5
actions:
- Make the independent evaluation the guard's default and sharing an explicit opt-in (share_model=True)
  that is not used where the safety function must not share the controller's model (ISO 13849 common-cause
  measures)
action_owner: safety lead
action_status: done
action_evidence:
- tests/test_monitors/test_monitors_fastpath.py::test_the_guard_evaluates_its_own_model_unless_sharing_is_opted_in
- tests/test_monitors/test_monitors_fastpath.py::test_sharing_needs_a_controller_that_publishes_its_terms
