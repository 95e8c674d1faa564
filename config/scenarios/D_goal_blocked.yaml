# Scenario D: use case A's grasp while an obstacle sits in the goal region for a while,
# then leaves; the approach waits beside it and reaches the goal after it has gone. docs/scenario-format.md
name: D_goal_blocked
description: Gripper grasp; a sphere blocks the goal region until 10 s, then leaves.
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
  - name: goal_blocker
    shape: sphere
    radius: 0.035
    path:
      - {t: 0.0, position: [0.52, 0.0, 0.25]}   # in front of the grasp point on the cylinder
      - {t: 10.0, position: [0.52, 0.0, 0.25]}
      - {t: 13.0, position: [0.52, 0.35, 0.45]}  # then it leaves, at 0.13 m/s (0.40 m in 3 s)
      # The exit speed is within the obstacle speeds the controller is specified for (A:
      # 5-15 cm/s). A blocker that leaves at 0.4 m/s or faster towards a tool waiting d_th = 3 cm
      # beside it crosses the margin in < 75 ms, about two frames of the 30 Hz cloud, before its
      # motion is seen: no controller avoids that (docs/controller.md, "Why D's fast exits touch").
sensors:
  cloud: {rate: 30, points_per_m2: 6000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.005
  max_time: 14.5
