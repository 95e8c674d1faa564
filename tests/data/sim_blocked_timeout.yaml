# Scenario D with a blocker that never leaves and a firmware blocked_timeout: the stall
# monitor holds the approach as blocked (at ~12 s: the approach crawls beside the blocker
# first), and 2 s later the firmware stops it with "approach blocked" (at 14.03 s;
# FirmwareOptions::blocked_timeout_s, tests/unit/sim.cmake).
name: sim_blocked_timeout
task: ../../config/tasks/gripper_cylinder.yaml
bus: ../../config/buses/ur10e_3bus.yaml
deployment: gripper
duration: 20.0
blocked_timeout: 2.0
initial:
  tool_position: [0.324, -0.232, 0.438]
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
obstacles:
  - name: goal_blocker
    shape: sphere
    radius: 0.035
    path:
      - {t: 0.0, position: [0.52, 0.0, 0.25]}
      - {t: 20.0, position: [0.52, 0.0, 0.25]}
sensors:
  cloud: {rate: 30, points_per_m2: 6000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: safe_stop
  min_clearance: 0.005
  faults: [approach blocked]
