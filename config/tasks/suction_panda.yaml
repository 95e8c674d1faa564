# Use case B (paper sec. VI-B) on the 7-joint Franka Panda (docs/panda.md): the suction cup of
# suction_sphere.yaml picks a sphere from a bin, from above. Same tool, hulls, model and gains as
# the UR10e task; the object 0.50 m in front of the Panda's base (its reach is 0.855 m), the
# learned path carried there in the object frame. Selects Suction7Dims (7 joints, 1 tool DOF).
object:
  pose:
    position: [0.50, 0.0, 0.081]    # m, world: centre of the sphere, 0.50 m in front of the base
    rpy: [0.0, 0.0, 0.0]
  surface:
    type: sphere                   # tilt angles: (u, v) = (0, 0) is the top; poles at +-x_obj
    radius: 0.04
  bounds:
    u: [-pi/4, pi/4]               # rad: tilt about x_obj
    v: [-pi/4, pi/4]               # rad: tilt towards +x_obj
  preferred:
    u: 0.0
    v: 0.0
tool:
  dofs: suction                    # [theta_z] (fig. 5)
  initial_orientation:             # suction cup pointing down, x_tf = +x_world
    rpy: [pi, 0.0, 0.0]
  bounds:
    theta_z: [-pi, pi]             # rad: the cup is symmetric about its axis
robot:
  urdf: ../robots/panda.urdf
  base: panda_link0
  tip: panda_link8                 # the flange
  tool_offset:                     # task frame at the lip of the suction cup
    position: [0.0, 0.0, 0.12]
    rpy: [0.0, 0.0, 0.0]
  joint_acceleration: 4.0          # rad/s^2
  rest_posture: [-0.075, -0.773, -0.558, -1.949, -0.396, 1.280, -0.615]   # rad: B_panda's start (its IK solution); the self-motion goes here (issue 18)
model:
  file: ../models/bin.yaml         # learned by: ramo learn config/demos/bin/*.csv (vertical entry, fig. 2)
  frame: object
  demonstrated_object_pose:        # where the sphere lay in the (UR10e) demonstrations
    position: [0.547, 0.098, 0.081]
    rpy: [0.0, 0.0, 0.0]
hulls:
  links: ../robots/panda.spheres.yaml   # the arm's links (issue 18): fit in that file
  tool:                            # cup and shaft, up the tool from the lip
    - {centre: [0.0, 0.0, -0.02], radius: 0.025}
    - {centre: [0.0, 0.0, -0.06], radius: 0.03}
    - {centre: [0.0, 0.0, -0.10], radius: 0.035}
    - {centre: [0.0, 0.0, -0.15], radius: 0.045}
  trajectory:
    - {centre: [0.0, 0.0, -0.02], radius: 0.025}
    - {centre: [0.0, 0.0, -0.08], radius: 0.035}
    - {centre: [0.0, 0.0, -0.15], radius: 0.045}
distances:
  threshold: 0.015                 # m
  influence: 0.10                  # m
profile:
  v_max: 0.15                      # 1/s
  a_max: 0.3                       # 1/s^2
cycle:
  period: 0.001                    # s
monitors:
  goal_position_tolerance: 0.001
  goal_orientation_tolerance: 0.01
  stall_timeout: 3.0
skin:                              # proximity cells on the forearm (panda_link5) and the wrist (panda_link7)
  - {link: panda_link5, position: [0.0, 0.09, -0.15], rpy: [-1.5707963, 0.0, 0.0], influence: 0.15, stop_distance: 0.05}
  - {link: panda_link7, position: [0.0, 0.05, 0.0], rpy: [-1.5707963, 0.0, 0.0], influence: 0.15, stop_distance: 0.05}
perception:
  self_filter:
    # The robot's own points are those near its surface (the capsules the fit in that file
    # documents), not the link hull, whose room to spare would hide an obstacle pressed into
    # it (docs/task-format.md, "Self-filter").
    robot_model: ../robots/panda.capsules.yaml
