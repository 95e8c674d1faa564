# The task of this session, copied at recording from /work/main/config/tasks/suction_sphere.yaml
object:
  pose:
    position: [0.547, 0.098, 0.081]
    rpy: [0.0, 0.0, 0.0]
  surface:
    type: sphere
    radius: 0.04
  bounds:
    u: [-pi/4, pi/4]
    v: [-pi/4, pi/4]
  preferred:
    u: 0.0
    v: 0.0
tool:
  dofs: suction
  initial_orientation:
    rpy: [pi, 0.0, 0.0]
  bounds:
    theta_z: [-pi, pi]
robot:
  urdf: session-robot.urdf
  base: base_link
  tip: flange
  tool_offset:
    position: [0.0, 0.0, 0.12]
    rpy: [0.0, 0.0, 0.0]
  joint_acceleration: 4.0
model:
  file: session-model.yaml
  frame: object
  demonstrated_object_pose:
    position: [0.547, 0.098, 0.081]
    rpy: [0.0, 0.0, 0.0]
hulls:
  tool:
    - {centre: [0.0, 0.0, -0.02], radius: 0.025}
    - {centre: [0.0, 0.0, -0.06], radius: 0.03}
    - {centre: [0.0, 0.0, -0.10], radius: 0.035}
    - {centre: [0.0, 0.0, -0.15], radius: 0.045}
  trajectory:
    - {centre: [0.0, 0.0, -0.02], radius: 0.025}
    - {centre: [0.0, 0.0, -0.08], radius: 0.035}
    - {centre: [0.0, 0.0, -0.15], radius: 0.045}
distances:
  threshold: 0.015
  influence: 0.10
profile:
  v_max: 0.15
  a_max: 0.3
cycle:
  period: 0.001
monitors:
  goal_position_tolerance: 0.001
  goal_orientation_tolerance: 0.01
  stall_timeout: 3.0
skin:
  - {link: forearm_link, position: [-0.30, 0.0, 0.06], rpy: [0.0, 0.0, 0.0], influence: 0.15, stop_distance: 0.05}
  - {link: wrist_1_link, position: [0.0, 0.0, 0.06], rpy: [0.0, 0.0, 0.0], influence: 0.15, stop_distance: 0.05}
  - {link: wrist_3_link, position: [0.0, 0.06, 0.0], rpy: [-1.5707963, 0.0, 0.0], influence: 0.15, stop_distance: 0.05}
