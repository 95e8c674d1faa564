# Use case A without an obstacle (paper sec. VI-A): the 2-finger gripper grasps a standing
# cylinder from the side. docs/scenario-format.md
name: A0_gripper_cylinder
description: Gripper grasps a standing cylinder from the side; no obstacle.
task: ../tasks/gripper_cylinder.yaml
bus: ../buses/ur10e_3bus.yaml
deployment: gripper
duration: 12.0
initial:
  tool_position: [0.324, -0.232, 0.438]   # m: where the demonstrations start
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
plant:
  drive_lag: 0.003
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.02
  max_time: 11.0
