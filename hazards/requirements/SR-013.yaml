schema_version: '1'
uid: SR-013
revision: 2
status: proposed
active: true
title: Stop on a drive torque loss
text: 'The guarded controller shall stop the arm (category 1, brakes applied when power is removed)
  when the arm sags away from the reference, detected by the joint and Cartesian error bounds. Defence
  in depth: the model residual of the force-sensor sanity function (the sensed wrench must agree,
  through the rigid-body model, with the torque applied) shall also stop the arm (category 0) on a
  drive delivering no torque, before the arm sags; the requirement is verified with both switched
  off together.'
rationale: Without torque on a joint only the brakes can hold the arm against gravity.
hazards:
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-017, fingerprint: r2wjESNEelToeGImWOasCxcEPL8-gONqLhlS4EzuR4I}
verification: test
acceptance: Drop ≤ the Cartesian error bound plus the braking distance.
