schema_version: '1'
uid: SR-015
revision: 1
status: proposed
active: true
title: Refuse a monitor set that differs from its records
text: The guard shall refuse to start, before the first control cycle, with a monitor set whose limits
  differ from the safety-function records it was built from (a monitor of an active function missing,
  or any limit or reaction changed), and the refusal shall name each difference.
rationale: The assessment credits the limits of the records; a set that differs from them enforces
  limits no one assessed (IEC TS 63074, integrity of the safety configuration).
hazards:
- {uid: HZ-032, fingerprint: PAZt2HTDNB2c6Z0PKyu6fB_rAAUMHvNjqVxXIhJfpQ4}
verification: test
acceptance: A set with a raised contact-force limit or a removed monitor is refused at construction;
  with the check switched off the same set lets the true contact force exceed the records' limit.
