# Use case D: a sphere blocks the goal region, off-axis by up to 3 cm, and leaves at a random time.
name: D_blocker_leaves
description: Gripper grasp; a sphere in front of the grasp point (off-axis up to 3 cm) leaves between 3 and 12 s.
base: ../scenarios/D_goal_blocked.yaml
runs: 200
seed: 4
duration: 22.0
expected: {outcome: goal_reached, min_clearance: 0.0, max_time: 21.5}
vary:
  obstacles:
    # time_shift, not time_scale: the blocker leaves between 3 and 12 s at the base's 0.13 m/s.
    # (time_scale [0.3, 1.2] also made the exit 0.33-1.33 m/s, outside what the margin covers.)
    - {name: goal_blocker, x: [-0.03, 0.03], y: [-0.03, 0.03], z: [-0.03, 0.03], time_shift: [-7.0, 2.0]}
pass: {expected_met: 0.95, contact_free: 1.0}
