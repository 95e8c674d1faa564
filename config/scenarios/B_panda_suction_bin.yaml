# Use case B on the 7-joint Franka Panda (docs/panda.md): the suction cup picks a sphere from
# a cluttered bin seen as a point cloud, 0.50 m in front of the base (the Panda reaches
# 0.855 m). The scene of B_suction_bin.yaml moved with the object (-0.047, -0.098), the bin
# 0.22 m tall instead of 0.30: with the 0.12 m cup the Panda's wrist (the J6 housing, 0.23 m
# above the lip) reaches below a 0.30 m rim: in 24 of the campaign's 200 runs it touched the
# wall the object was shifted towards, and with the link hull 62 runs held short of the goal
# instead (docs/panda.md, "Measured"); no hand (the skin's own scenarios are the UR10e's). Deployment Suction7Dims. docs/scenario-format.md
name: B_panda_suction_bin
description: Panda (7 joints) suction-picks a sphere from a cluttered bin (point cloud).
task: ../tasks/suction_panda.yaml
bus: ../buses/panda_4bus.yaml
robot: ../robots/panda.urdf
deployment: suction7
duration: 12.0
initial:
  tool_position: [0.163, -0.307, 0.564]   # m: the learned path's start (carried with the object), cup down
  rpy: [pi, 0.0, 0.0]
  seed: [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785]   # rad: elbow up, the Panda's "ready" family
plant:
  drive_lag: 0.003
scene:
  bin: {centre: [0.50, 0.0], floor_z: 0.035, size: [0.40, 0.40], height: 0.22, wall: 0.01}   # 0.22 m, not the UR10e's 0.30: docs/panda.md
  boxes:
    - {name: clutter_box_1, size: [0.08, 0.06, 0.05], position: [0.613, 0.102, 0.060], rpy: [0.0, 0.0, 0.4]}
    - {name: clutter_box_2, size: [0.10, 0.05, 0.04], position: [0.393, -0.098, 0.055], rpy: [0.0, 0.0, -0.3]}
  spheres:
    - {name: clutter_ball_1, radius: 0.035, position: [0.403, 0.112, 0.070]}
    - {name: clutter_ball_2, radius: 0.03, position: [0.623, -0.098, 0.065]}
sensors:
  cloud: {rate: 30, points_per_m2: 4000, noise: 0.001, seed: 21}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 22}
  skin: {rate: 100, noise: 0.001, seed: 23}
expected:
  outcome: goal_reached
  min_clearance: 0.005
  min_arm_clearance: 0.0
  max_time: 11.5
