# Polishing a panel: a zig-zag on a plane tilted 30° back from the vertical, pressed at 15 N,
# the tool normal to the panel.
schema_version: 1
name: polish-raster
description: A polishing raster (4 passes, 30 mm apart) on a plane tilted 30°, 15 N.
placement: site
surface:
  kind: plane
  point: [0.0, 0.0, 0.0]
  normal: [-0.8660254037844386, 0.0, 0.5]
  size: [0.2, 0.2]
  stiffness: 10000.0
path:
  kind: raster
  origin: [-0.075, -0.045]
  width: 0.15
  stepover: 0.03
  passes: 4
speed:
  speed: 0.1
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
retract:
  distance: 0.03
  duration: 0.5
families:
  impedance:
    force: {kind: constant, force: 0.0}
    depth: 0.005
