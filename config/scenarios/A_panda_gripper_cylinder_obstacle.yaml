# Use case A on the 7-joint Franka Panda (docs/panda.md): the 2-finger gripper grasps a
# standing cylinder from the side while a spherical obstacle crosses the approach path; the
# Panda's counterpart of A_gripper_cylinder_obstacle.yaml, in the scene of
# A0_panda_gripper_cylinder.yaml. Deployment Gripper7Dims. docs/scenario-format.md
name: A_panda_gripper_cylinder_obstacle
description: Panda (7 joints) grasps a standing cylinder from the side; a sphere crosses the approach path.
task: ../tasks/gripper_panda.yaml
bus: ../buses/panda_4bus.yaml
robot: ../robots/panda.urdf
deployment: gripper7
duration: 15.0
initial:
  tool_position: [0.318, 0.217, 0.45]     # m: the learned path's start, carried with the object
  rpy: [pi/2, 0.0, 0.0]                   # z_tf = -y_world, x_tf = +x_world
  seed: [0.72, 0.705, 0.687, -1.24, -1.134, 0.294, 0.894]   # rad: the family of the grasp's IK solutions
plant:
  drive_lag: 0.003
scene:
  boxes:
    - {name: table, size: [0.6, 0.8, 0.05], position: [0.55, -0.10, 0.125]}
obstacles:
  - name: crossing_sphere
    shape: sphere
    radius: 0.04
    path:                                  # crosses the nominal path near (0.49, 0.14, 0.30) at t = 3.5 s, along +x
      - {t: 2.0, position: [0.265, 0.14, 0.31]}
      - {t: 5.0, position: [0.715, 0.14, 0.31]}
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.005
  min_arm_clearance: 0.0
  max_time: 14.5
