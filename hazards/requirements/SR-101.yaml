schema_version: '1'
uid: SR-101
revision: 1
status: proposed
active: true
title: Two-channel cross-monitoring of the inputs
text: 'In the two-channel mode the monitoring channel shall compare the controller''s joint positions
  with its own encoders and the flange force sensor with the joint torque sensors every cycle, and
  stop the arm on a discrepancy beyond tolerance (0.01 rad: category 0; 5 N·m + 5 % for 3 cycles:
  category 1).'
rationale: 'ISO 13849-1 category 3: a single fault of an input channel must not lead to the loss of
  the safety function and is detected at or before the next demand; cross-monitoring of input signals
  (Annex E) detects it while the arm moves, before a second fault can hide it. The tolerances lie
  above the two channels'' noise on the nominal tasks.'
hazards:
- {uid: HZ-007, fingerprint: bBhA6gpf93dKri2pgFiZFmk-rQm-CgBCMUcge_cMw8k}
- {uid: HZ-008, fingerprint: iTh0MEWVK8RSx6l9W-BT8JTlLWDuhzYIM-JoohXSKj8}
- {uid: HZ-019, fingerprint: aqQgmB8QiBoDRmX5Ukum9sh2F8g03EQ1X5S4nlwsoFk}
verification: test
acceptance: In the two-channel mode, a second-encoder or torque-sensor fault followed by a first-channel
  fault is brought to the safe state within its budget, with no hazard (tests/test_faults/test_faults_two_channel.py).
