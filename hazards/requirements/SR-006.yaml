schema_version: '1'
uid: SR-006
revision: 2
status: proposed
active: true
title: Bound the joint-space error
text: 'The guarded controller shall stop the arm (category 1) when any joint error against IK(reference)
  exceeds 0.5 rad (tolerance 5°), and hold it (category 2) when the reference is unreachable. Defence
  in depth: the model residual of the force-sensor sanity function (the sensed wrench must agree,
  through the rigid-body model, with the torque applied) shall also stop the arm (category 0) on a
  sensor/model disagreement caused by a faulty encoder; an encoder jump also trips the Cartesian error
  bound and the elbow-speed limit in the same cycle; the requirement is verified with all four switched
  off together.'
rationale: Catches faults the Cartesian error hides (wrist-joint encoder offsets) and the divergence
  the paper's customary law exhibits.
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
verification: test
acceptance: Stop within the stated latency of the bound being exceeded.
