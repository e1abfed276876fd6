schema_version: '1'
uid: CMP-JOINT-TORQUE-SENSOR
revision: 1
status: draft
active: true
title: Joint torque sensor
description: Strain-gauge torque sensor in one joint with its electronics; the monitoring channel
  estimates the contact force from the six joint torques and its own model (a force channel diverse
  from the flange sensor).
mttfd_years: 50.0
source: 'Assumption: MTTF 25 years for a strain-gauge sensor with electronics, as for the flange force/torque
  sensor; ISO 13849-1:2015 C.5 (MTTFd = 2 · MTTF where half of the failures are taken as dangerous)'
verified: false
