# The task of this session, copied at recording from /work/main/config/tasks/gripper_cylinder.yaml
object:
  pose:
    position: [0.625, 0.0, 0.15]
    rpy: [0.0, 0.0, 0.0]
  surface:
    type: cylinder_side
    radius: 0.035
    height: 0.18
  bounds:
    u: [2*pi/3, 4*pi/3]
    v: [0.06, 0.14]
  preferred:
    u: pi
    v: 0.10
tool:
  dofs: gripper
  translate_along: goal
  initial_orientation:
    quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  bounds:
    phi_x: [-0.01, 0.01]
    phi_z: [0.0, 0.03]
    theta_x: [-0.35, 0.35]
  preferred:
    phi_x: 0.0
    phi_z: 0.02
    theta_x: 0.0
robot:
  urdf: session-robot.urdf
  base: base_link
  tip: flange
  tool_offset:
    position: [0.0, 0.0, 0.16]
    rpy: [0.0, 0.0, 0.0]
  joint_acceleration: 4.0
model:
  file: session-model.yaml
  frame: object
  demonstrated_object_pose:
    position: [0.625, 0.0, 0.15]
    rpy: [0.0, 0.0, 0.0]
deformation:
  overlap: 1.0
hulls:
  tool:
    - {centre: [0.0, 0.0, -0.03], radius: 0.035}
    - {centre: [0.0, 0.0, -0.09], radius: 0.045}
    - {centre: [0.0, 0.0, -0.15], radius: 0.05}
    - {centre: [0.0, 0.0, -0.21], radius: 0.05}
  trajectory:
    - {centre: [0.0, 0.0, -0.03], radius: 0.035}
    - {centre: [0.0, 0.0, -0.12], radius: 0.05}
    - {centre: [0.0, 0.0, -0.21], radius: 0.05}
distances:
  threshold: 0.03
  influence: 0.10
profile:
  v_max: 0.15
  a_max: 0.3
gains: {}
cycle:
  period: 0.001
monitors:
  goal_position_tolerance: 0.001
  goal_orientation_tolerance: 0.01
  stall_timeout: 3.0
