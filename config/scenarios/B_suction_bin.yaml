# Use case B (paper sec. VI-B, fig. 1 and 8): a suction cup picks a sphere from a tall,
# cluttered bin seen as a point cloud; a human hand approaches the skin of the forearm
# during the approach. docs/scenario-format.md
name: B_suction_bin
description: Suction cup picks a sphere from a tall cluttered bin (point cloud); a hand approaches the forearm skin.
task: ../tasks/suction_sphere.yaml
bus: ../buses/ur10e_3bus.yaml
deployment: suction
duration: 12.0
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
hand:                                     # a person reaches towards the forearm's skin cell
  radius: 0.04
  path:
    - {t: 4.0, position: [0.20, 0.39, 0.74]}
    - {t: 4.8, position: [0.168, 0.125, 0.70]}
    - {t: 5.6, position: [0.178, 0.125, 0.655]}
    - {t: 6.4, position: [0.21, 0.40, 0.62]}
  visible: [4.0, 6.4]
  in_cloud: true                          # the depth camera sees the hand as well as the skin does
sensors:
  cloud: {rate: 30, points_per_m2: 4000, noise: 0.001, seed: 21}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 22}
  skin: {rate: 100, noise: 0.001, seed: 23}
expected:
  outcome: goal_reached
  min_clearance: 0.005
  max_time: 11.5
