# The seed paper's task (§5): a circle on a wall normal to base X, pressed at 15 N.
# Diameter 0.3 m for the hybrid, 0.2 m for admittance and impedance; impedance has no force
# set-point and its reference lies 5 mm into the wall.
schema_version: 1
name: paper-circle
description: The paper's circle on a wall normal to base X (D = 0.3 m hybrid, 0.2 m others; 15 N).
placement: site
surface:
  kind: plane
  point: [0.0, 0.0, 0.0]
  normal: [-1.0, 0.0, 0.0]
  size: [0.5, 0.5]
  stiffness: 10000.0
path:
  kind: circle
  center: [0.0, 0.0]
  diameter: 0.3
  period: 4.0
speed:
  ramp: 0.5
orientation:
  kind: normal
force:
  kind: constant
  force: 15.0
approach:
  distance: 0.02
  duration: 0.0
  settle: 1.0
  tilt_deg: 10.0
  tilt_axis: [0.0, 1.0, 1.0]
families:
  admittance:
    path: {diameter: 0.2}
  impedance:
    path: {diameter: 0.2}
    force: {kind: constant, force: 0.0}
    depth: 0.005
