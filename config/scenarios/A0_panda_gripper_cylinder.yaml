# Use case A without an obstacle on the 7-joint Franka Panda (docs/panda.md): the 2-finger
# gripper grasps a standing cylinder from the side. The cylinder stands on a table at
# (0.55, -0.10) m, turned so that the gripper comes across from the +y side; the learned path of
# A0_gripper_cylinder.yaml (object frame) turns with it. Of the places tried (docs/panda.md) this
# one gave the crossing campaign the most runs to the goal. Deployment Gripper7Dims.
# docs/scenario-format.md
name: A0_panda_gripper_cylinder
description: Panda (7 joints) grasps a standing cylinder from the side; no obstacle.
task: ../tasks/gripper_panda.yaml
bus: ../buses/panda_4bus.yaml
robot: ../robots/panda.urdf
deployment: gripper7
duration: 12.0
initial:
  tool_position: [0.318, 0.217, 0.45]     # m: the learned path's start, carried with the object
  rpy: [pi/2, 0.0, 0.0]                   # z_tf = -y_world, x_tf = +x_world
  seed: [0.72, 0.705, 0.687, -1.24, -1.134, 0.294, 0.894]   # rad: the family of the grasp's IK solutions
plant:
  drive_lag: 0.003
scene:
  boxes:
    - {name: table, size: [0.6, 0.8, 0.05], position: [0.55, -0.10, 0.125]}
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.02
  min_arm_clearance: 0.0
  max_time: 11.0
