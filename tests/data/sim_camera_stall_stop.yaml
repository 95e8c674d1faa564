# Use case A0 where the camera stalls for good at 3 s: the firmware holds ('point cloud stale') and after hold_timeout (2 s) stops safely.
# The cloud has its own age since session 9 (perception_max_age covered the object pose only):
# docs/firmware.md "Perception".
name: sim_camera_stall_stop
task: ../../config/tasks/gripper_cylinder.yaml
bus: ../../config/buses/ur10e_3bus.yaml
deployment: gripper
duration: 12.0
initial:
  tool_position: [0.324, -0.232, 0.438]
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
plant:
  drive_lag: 0.003
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
faults:
  - {t: 3.0, type: camera_stall}
expected:
  outcome: safe_stop
  hold_reason: point cloud stale
  faults: [stale perception]
  max_time: 5.4                           # stale 0.25 s after the last frame, then hold_timeout 2 s
  min_clearance: 0.02
