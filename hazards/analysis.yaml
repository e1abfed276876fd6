schema_version: '1'
title: 'forceguard: safety assessment of the guarded Puma 560 force-control task'
version: 0.1.0
system: A Puma 560 arm (classic parameter set) under one of six position/force control schemes (customary/modified
  impedance, admittance, hybrid), wrapped in runtime safety monitors (monitors.guard), pressing a
  tool tip on a rigid wall normal to base X with 15 N while drawing a circle in the Y-Z plane (0.2
  m or 0.3 m diameter), and moving to and from the wall. Control period 1 ms; torque actuators with
  the robot's limits; a 6-axis force sensor at the tip.
scope: 'In scope: the control and monitoring software, the sensors (force sensor, encoders), drives
  and brakes, the communication link, the tool and the surface, in the operating modes below. Out
  of scope: the power supply and emergency-stop circuit hardware, friction and edge contacts (the
  model assumes a frictionless point contact on a plane), electrical and thermal hazards of the drives.
  Persons at risk: an operator who may reach into the working area. Hazards the integrator of the
  cell mitigates (teach and maintenance modes, the emergency-stop circuit, power loss and restart,
  crushing by the links, brakes, a hung computer, configuration and cyber security, tool pressure
  and retention, friction and edges) are kept in the hazard log with their risk estimate and the integrator''s
  measure (out_of_scope).'
operating_modes:
  approach: Free motion from the start pose, tool orientation off the desired one, until contact is
    established.
  contact: Pressing on the wall with the set-point force while drawing the circle.
  retract: Leaving the wall and moving back to the park pose.
  standstill: Powered and holding position (before start, after a category 2 stop).
  teach: 'Manual mode: a person inside the cell jogs or hand-guides the arm at reduced speed (ISO
    10218-1). forceguard has no manual mode of its own; the integrator''s robot controller provides
    it.'
  maintenance: Service work on the arm, drives, brakes, force sensor or tool, with the energy isolated
    or the drives powered for diagnosis.
mission_time_h: 8760.0
occurrence_rates:
- rating: 1
  failure_rate: 1.0e-09
  meaning: 'Remote: failure practically never seen in comparable designs'
- rating: 2
  failure_rate: 1.0e-08
  meaning: 'Very low: isolated failures in comparable designs'
- rating: 3
  failure_rate: 1.0e-07
  meaning: 'Low: few failures with proven prevention controls'
- rating: 4
  failure_rate: 1.0e-06
  meaning: 'Moderately low: occasional failures of comparable components'
- rating: 5
  failure_rate: 1.0e-05
  meaning: 'Moderate: occasional failures, prevention partly proven'
- rating: 6
  failure_rate: 0.0001
  meaning: 'Moderately high: repeated failures in comparable designs'
- rating: 7
  failure_rate: 0.0005
  meaning: 'High: failures likely within months of operation'
- rating: 8
  failure_rate: 0.001
  meaning: 'High: failures likely within weeks'
- rating: 9
  failure_rate: 0.005
  meaning: 'Very high: failures likely within days'
- rating: 10
  failure_rate: 0.01
  meaning: 'Extremely high: failure almost certain in every shift'
monitors:
- finite_values
- contact_force
- force_rate
- cartesian_error
- joint_error
- joint_speed
- tcp_speed
- elbow_speed
- joint_limits
- torque_limit
- sensor_sanity
- singularity
- ik_jump
- watchdog
- workspace
- stop_input
- reduced_speed
- encoder_cross
- force_cross
- drive_feedback
- parameter_integrity
fault_kinds:
- force_dropout
- force_freeze
- force_bias
- force_gain
- force_spike
- force_noise
- force_nan
- encoder_offset
- encoder_stuck
- torque_loss
- torque_saturation
- torque_runaway
- comm_delay
- packet_loss
- reference_freeze
- wall_shift
- wall_removed
- obstacle
- payload
- stop_demand
- presence
- encoder2_offset
- torque_sensor_bias
- sto_stuck
- brake_not_holding
- controller_hang
- power_loss
- config_tamper
sources:
- IEC 61882:2016 (HAZOP guidewords, Tables 1-2)
- IEC 60812:2018 (FMEA worksheet)
- AIAG-VDA FMEA Handbook 1st ed. 2019 (S/O/D scales, Action Priority table)
- ISO 13849-1:2023 (risk graph Annex A, PL/PFHd Table 2)
- IEC 61508-1:2010 (PFH bands)
- IEC 60204-1 §9.2.2 (stop categories)
- ISO/TS 15066:2016 Annex A (force limits)
- ISO 10218-1 (reduced speed 250 mm/s)
- IEC 61025:2006 (fault-tree symbols)
- 'Fotoohi & Gräser, Functional Safety Assessment for the Assistive Robot FRIEND (method: HAZOP +
  FMEA bottom-up, FTA top-down)'
exposure:
- id: contact_zone_reach
  task: Reach with a hand to the tool or the workpiece near the contact point (adjust, inspect, remove
    a part)
  persons: Operator
  operating_modes:
  - approach
  - contact
  accesses_per_hour: 1.0
  duration_s: 30.0
  source: Assumed for a cell in which one operator changes or inspects the workpiece between tasks
    and otherwise stays outside the arm's reach; not measured. The integrator replaces these figures
    with the cell's own access and task analysis (ISO 12100 risk estimation).
  assumption: true
- id: working_area_presence
  task: Stand or pass inside the arm's reach while it moves (watching the task, collecting parts)
  persons: Operator; other persons in the cell
  operating_modes:
  - approach
  - contact
  - retract
  accesses_per_hour: 2.0
  duration_s: 60.0
  source: Assumed for a cell in which one operator changes or inspects the workpiece between tasks
    and otherwise stays outside the arm's reach; not measured. The integrator replaces these figures
    with the cell's own access and task analysis (ISO 12100 risk estimation).
  assumption: true
- id: standstill_near_arm
  task: Work next to or under the powered arm while it holds position (workpiece change)
  persons: Operator
  operating_modes:
  - standstill
  accesses_per_hour: 1.0
  duration_s: 120.0
  source: Assumed for a cell in which one operator changes or inspects the workpiece between tasks
    and otherwise stays outside the arm's reach; not measured. The integrator replaces these figures
    with the cell's own access and task analysis (ISO 12100 risk estimation).
  assumption: true
- id: teach_in_cell
  task: Teach or jog the arm from inside the cell, within its reach
  persons: Operator (trained)
  operating_modes:
  - teach
  accesses_per_hour: 2.0
  duration_s: 600.0
  source: Assumed for a cell in which one operator teaches or services the arm; not measured. The
    integrator replaces these figures with the cell's own access and task analysis (ISO 12100 risk
    estimation).
  assumption: true
- id: maintenance_work
  task: Service the arm, brakes, drives, sensor or tool inside its reach
  persons: Maintenance technician
  operating_modes:
  - maintenance
  accesses_per_hour: 0.01
  duration_s: 3600.0
  source: Assumed for a cell in which one operator teaches or services the arm; not measured. The
    integrator replaces these figures with the cell's own access and task analysis (ISO 12100 risk
    estimation).
  assumption: true
detection_convention: 'for failure modes that a runtime monitor detects, D follows the AIAG-VDA (2019)
  FMEA-MSR (monitoring and system response) convention: it rates how reliably the monitor detects
  the failure in operation and the guard reaches the safe state in time (AIAG-VDA calls this rating
  M); the column keeps the name D. Failure modes without a runtime monitor use the DFMEA meaning:
  how likely design verification finds the cause before release.'
