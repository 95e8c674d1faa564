# Use case A (paper sec. VI-A, fig. 6-7): the 2-finger gripper grasps a standing cylinder
# from the side while a spherical obstacle crosses the approach path. docs/scenario-format.md
name: A_gripper_cylinder_obstacle
description: Gripper grasps a standing cylinder from the side; a sphere crosses the approach path (fig. 6-7).
task: ../tasks/gripper_cylinder.yaml
bus: ../buses/ur10e_3bus.yaml
deployment: gripper
duration: 15.0
initial:
  tool_position: [0.324, -0.232, 0.438]   # m: where the demonstrations start
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
plant:
  drive_lag: 0.003
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
obstacles:
  - name: crossing_sphere
    shape: sphere
    radius: 0.04
    path:                                  # crosses the nominal path near (0.44, -0.04, 0.25) at t = 6.2 s
      - {t: 4.0, position: [0.45, -0.35, 0.26]}
      - {t: 8.0, position: [0.45, 0.30, 0.26]}
sensors:
  cloud: {rate: 30, points_per_m2: 6000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.005
  max_time: 14.5
