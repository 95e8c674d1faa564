# C_object_moves run 44: the cylinder pushed 7.7 cm towards the robot (and turned) at 4.7 s.
# Before session 8 the path then needed the wrist centre inside the UR10e's shoulder-singular
# cylinder *with the path's orientation*, and the arm was held on the singular set ("blocked:
# arm at a singularity"). With the orientation yielding to the position inside the damping
# zone (gains.orientation_floor, docs/controller.md) the tool tilts, the wrist centre stays
# outside the cylinder, and the grasp is reached.
name: sim_singularity_yields
task: ../../config/tasks/gripper_cylinder.yaml
bus: ../../config/buses/ur10e_3bus.yaml
deployment: gripper
duration: 14.0
initial:
  tool_position: [0.324, -0.232, 0.438]
  quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  seed: [0.0, -1.6, 1.6, -1.571, -1.571, 0.0]
plant:
  drive_lag: 0.003
object:
  moves:
    - {t: 4.70, duration: 0.51, pose: {position: [0.5511, -0.0212, 0.15], rpy: [0.0, 0.0, -0.333]}}
scene:
  boxes:
    - {name: table, size: [0.3, 0.3, 0.05], position: [0.70, 0.0, 0.125]}   # a stand: a wider table puts its corner where the upper arm must pass
sensors:
  cloud: {rate: 30, points_per_m2: 3000, noise: 0.001, seed: 11}
  object_pose: {rate: 30, position_noise: 0.0001, seed: 12}
expected:
  outcome: goal_reached
  max_time: 11.0
  min_clearance: 0.02
