schema_version: '1'
uid: SR-102
revision: 1
status: proposed
active: true
title: Two-channel shut-off with read-back and the drives' watchdog
text: In the two-channel mode a stop that removes torque shall open both safe-torque-off inputs and
  apply both brake outputs directly, never through the controller's command path; the monitoring channel
  shall read back drive power, STO and brakes and stop (category 0) when they disagree with its outputs
  or power is lost while running; the drives shall remove power and apply the brakes after 20 cycles
  without the monitoring channel's heartbeat.
rationale: 'ISO 13849-1 category 3 output: one stuck STO contact or brake output leaves the other
  channel to cut power or brake; a hung controller (no heartbeat) is stopped by the robot side, as
  Franka''s robot stops after 20 lost packets; IEC 60204-1 stop category 0 by removal of power.'
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-010, fingerprint: 3BtXKRy6wUYoc5nNijuXa-7cAQxDu5GYNwFzpzq4K9w}
- {uid: HZ-013, fingerprint: WF50pKitv0txjwveAC8xfiAHa5VEZ9GRt8FQwvBbSO4}
verification: test
acceptance: In the two-channel mode, a stuck STO contact or brake output, a power loss and a controller
  hang reach the safe state (drives unpowered, brakes applied) within their budgets on the six nominal
  tasks (tests/test_faults/test_faults_two_channel.py).
