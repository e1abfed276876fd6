schema_version: '1'
uid: FMEA-005
revision: 1
status: proposed
active: true
title: '6-axis force/torque sensor at the tool tip: Spikes or excessive noise'
item: 6-axis force/torque sensor at the tool tip
function: Measure the contact wrench on the tool in the base frame at 1 kHz
failure_mode: Spikes or excessive noise
causes:
- Electromagnetic interference
- Loose connector
local_effect: Large short-lived readings
next_higher_effect: Torque pulses through the force gains
end_effect: Jerky motion on the surface
hazards:
- {uid: HZ-006, fingerprint: zZOo9yLyVmMlonw4N0S-wuMzSJSbwV7YoonYw7bV-6k}
detection_method: Spike (jump) check and force-rate bound
prevention_controls:
- Shielded cable, filtered amplifier
detection_controls:
- {uid: SF-SENSOR-SANITY, fingerprint: 47_sawXscFyEdNAaCyTnjs7AjrEEZlbwKSoCgvhe8pI}
- {uid: SF-FORCE-RATE, fingerprint: rYv7gV4-B8q-vRv6cf0Gk2RUZs22859cKyjg1tECmYY}
faults:
- force_spike
- force_noise
ratings:
  severity: 7
  occurrence: 5
  detection: 3
actions: []
action_status: none
