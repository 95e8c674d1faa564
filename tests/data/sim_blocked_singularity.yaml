# Use case A's grasp with the cylinder pushed 32 cm towards the robot (to x = 0.30 m, off the
# table's edge: the simulator has no gravity) and turned by -0.385 rad early in the approach
# (2.6 s). The grasp then needs the wrist centre near the UR10e's base axis, inside its
# shoulder-singular cylinder: the approach creeps (goal error 8 -> 3 mm over 4 s, sigma_min
# 0.02), the stall monitor holds it, the supervisor names the cause, and blocked_timeout turns
# it into a safe stop (tests/unit/sim.cmake). Until session 10 this file moved the cylinder
# only 5.8 cm (C_object_moves run 88); the selective damping and the demand off the lost
# direction (docs/controller.md) now reach that goal, so it no longer showed a block. Since
# the link hull (session 11) the fold towards the base axis brings the wrist's spheres onto
# the forearm's first: the self-collision rows hold the arm 4.8 mm apart (their threshold
# 5 mm) before the singularity, and the supervisor names that.
name: sim_blocked_singularity
task: ../../config/tasks/gripper_cylinder.yaml
bus: ../../config/buses/ur10e_3bus.yaml
deployment: gripper
duration: 25.0
blocked_timeout: 1.0
initial:
  tool_position: [0.324, -0.232, 0.438]
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
plant:
  drive_lag: 0.003
object:
  moves:
    - {t: 2.613, duration: 0.684, pose: {position: [0.30, 0.0338, 0.15], rpy: [0.0, 0.0, -0.385]}}
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: safe_stop
  faults: [approach blocked]
  hold_reason: "blocked: the arm against itself (self-collision)"
  min_clearance: 0.02
