# A line along a vertical cylinder, slanted around it: the surface normal turns by 69° along
# the path, and the tool turns with it.
schema_version: 1
name: cylinder-line
description: A slanted line on a cylinder of radius 0.1 m (the normal turns 69°), 15 N.
placement: site
surface:
  kind: cylinder
  point: [0.1, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]
  radius: 0.1
  length: 0.2
  facing: [-1.0, 0.0, 0.0]
  stiffness: 10000.0
path:
  kind: line
  start: [-0.06, -0.05]
  end: [0.06, 0.05]
speed:
  speed: 0.05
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
