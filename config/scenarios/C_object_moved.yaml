# Scenario C: use case A's grasp while the cylinder is moved (pushed 6 cm sideways and
# turned) during the approach; the perceived pose follows it at 30 Hz. docs/scenario-format.md
name: C_object_moved
description: Gripper grasp; the cylinder is moved 6 cm sideways during the approach.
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
object:
  moves:
    - {t: 3.0, duration: 1.0, pose: {position: [0.625, 0.06, 0.15], rpy: [0.0, 0.0, 0.2]}}
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  min_clearance: 0.02
  max_time: 11.5
