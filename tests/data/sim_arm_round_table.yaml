# Use case A0 on the wide table it used to stand on (issue 18): its top (z 0.15 m) lies below
# the UR10e's shoulder (z 0.18 m), and the upper arm's way to the cylinder runs through the
# table's corner. Before the link hull (session 9) the upper arm's capsule went 8.8 cm into the
# table at t = 6.4 s while the tool kept 5 cm; nothing in the controller saw the links. With
# the link hull (config/robots/ur10e.spheres.yaml) the arm goes round the corner: the goal at
# 13.3 s, the whole arm >= 3.8 cm from the table (ground truth over the capsules). The shipped
# A0 scene now stands the cylinder on a 0.3 m stand instead.
name: sim_arm_round_table
description: Gripper grasps a standing cylinder from the side; no obstacle.
task: ../../config/tasks/gripper_cylinder.yaml
bus: ../../config/buses/ur10e_3bus.yaml
deployment: gripper
duration: 16.0
initial:
  tool_position: [0.324, -0.232, 0.438]   # m: where the demonstrations start
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
plant:
  drive_lag: 0.003
scene:
  boxes:
    - {name: table, size: [0.6, 0.8, 0.05], position: [0.75, 0.0, 0.125]}
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.02
  max_time: 15.0
  min_arm_clearance: 0.0                # the arm's link capsules (config/robots/ur10e.capsules.yaml) never in contact
