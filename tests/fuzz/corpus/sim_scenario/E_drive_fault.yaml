# Scenario E: use case B's approach; the elbow drive faults (EMCY 0x2310, over-current)
# during the motion -> the supervisor's synchronised safe stop, quick stop and disable. docs/scenario-format.md
name: E_drive_fault
description: Suction approach; the elbow drive faults at 3 s -> safe stop.
task: ../tasks/suction_sphere.yaml
bus: ../buses/ur10e_3bus.yaml
deployment: suction
duration: 5.0
initial:
  tool_position: [0.21, -0.21, 0.56]      # m: above the learned path's start, cup pointing down
  rpy: [pi, 0.0, 0.0]
plant:
  drive_lag: 0.003
scene:
  bin: {centre: [0.547, 0.098], floor_z: 0.035, size: [0.40, 0.40], height: 0.30, wall: 0.01}
  boxes:
    - {name: clutter_box_1, size: [0.08, 0.06, 0.05], position: [0.66, 0.20, 0.060], rpy: [0.0, 0.0, 0.4]}
    - {name: clutter_box_2, size: [0.10, 0.05, 0.04], position: [0.44, 0.00, 0.055], rpy: [0.0, 0.0, -0.3]}
  spheres:
    - {name: clutter_ball_1, radius: 0.035, position: [0.45, 0.21, 0.070]}
    - {name: clutter_ball_2, radius: 0.03, position: [0.67, 0.00, 0.065]}
sensors:
  cloud: {rate: 30, points_per_m2: 4000, noise: 0.001, seed: 21}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 22}
  skin: {rate: 100, noise: 0.001, seed: 23}
faults:
  - {t: 3.0, type: drive_fault, joint: elbow_joint, emcy: 0x2310}
expected:
  outcome: safe_stop
  max_time: 3.1                           # the stop starts within 0.1 s of the fault
  faults: [drive fault, EMCY]
  min_clearance: 0.005
