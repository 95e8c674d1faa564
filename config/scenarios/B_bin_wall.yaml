# Use case B in a cell set up by someone else: the bin stands 7 cm further along +y than in
# B, so the object is 13 cm from the bin's -y wall; no hand. On the vertical approach the
# forearm's wrist end passes over that wall's rim: without the link hull (the controller
# before session 11 checked only the tool) the forearm's capsule went 1.9 cm into the rim
# (goal at 7.2 s); with it the arm tilts the approach (0.25 rad) and keeps 2.45 cm off, the
# goal at 12.1 s (issue 18). docs/scenario-format.md
name: B_bin_wall
description: Use case B with the bin set 7 cm off the object, towards +y; the forearm passes over the near wall.
task: ../tasks/suction_sphere.yaml
bus: ../buses/ur10e_3bus.yaml
deployment: suction
duration: 16.0
initial:
  tool_position: [0.21, -0.21, 0.56]      # m: above the learned path's start, cup pointing down
  rpy: [pi, 0.0, 0.0]
plant:
  drive_lag: 0.003
scene:
  bin: {centre: [0.547, 0.168], floor_z: 0.035, size: [0.40, 0.40], height: 0.30, wall: 0.01}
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
expected:
  outcome: goal_reached
  min_clearance: 0.005
  max_time: 15.0
