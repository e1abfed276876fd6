schema_version: '1'
uid: SR-020
revision: 1
status: proposed
active: true
title: Stop on the protective-stop input; restart only after an explicit reset
text: The guarded controller shall stop the arm (category 1) while the cell's protective-stop input
  demands a stop, keep it stopped after the demand is withdrawn, refuse a reset while the demand is
  on, and move again only after an explicit reset.
rationale: 'ISO 13849-1:2023 §5.2.2 (manual reset) and §5.2.3 (start/restart): withdrawing a stop
  demand (closing the guard door) must not restart the machine by itself; a person may still be inside.'
hazards:
- {uid: HZ-024, fingerprint: gZfoHezWBiUdFAFj-_bQ7VufKFOWoKeYc6xA64hAjoI}
verification: test
acceptance: After the demand is withdrawn the guard stays stopped and the tool stays within the stop-monitoring
  bound (50 mm) of where it was until the reset; a reset while the demand is on is refused.
