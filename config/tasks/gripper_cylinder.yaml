# Use case A (paper sec. VI-A): a 2-finger gripper grasps a standing cylinder from the side.
# The whole task (docs/task-format.md): object, tool, robot, model, hulls, profile, gains.
object:
  pose:
    position: [0.625, 0.0, 0.15]   # m, world: centre of the cylinder's base (where it stood in the demos)
    rpy: [0.0, 0.0, 0.0]           # rad, Rz(yaw) Ry(pitch) Rx(roll)
  surface:
    type: cylinder_side            # g = (R cos u, R sin u, v): u angle from x_obj, v height
    radius: 0.035
    height: 0.18
  bounds:
    u: [2*pi/3, 4*pi/3]            # rad: the third of the side that faces the robot (u = pi is -x_obj)
    v: [0.06, 0.14]                # m: keep the fingers off the top and the table
  preferred:
    u: pi
    v: 0.10
tool:
  dofs: gripper                    # [phi_x, phi_z, theta_x] (fig. 5)
  translate_along: goal            # phi along the axes of the goal frame R_G
  initial_orientation:             # task frame at t = 0: z_tf = +x_world (towards the object), x_tf = +y_world
    quaternion: {w: 0.5, x: 0.5, y: 0.5, z: 0.5}
  bounds:
    phi_x: [-0.01, 0.01]           # m: aperture 0.09 m minus the 0.07 m diameter, halved
    phi_z: [0.0, 0.03]             # m: fingertips up to 3 cm past the surface
    theta_x: [-0.35, 0.35]         # rad: tilt about the closing axis
  preferred:
    phi_x: 0.0
    phi_z: 0.02
    theta_x: 0.0
robot:
  urdf: ../robots/ur10e.urdf
  base: base_link
  tip: flange
  tool_offset:                     # task frame between the fingertips, 0.16 m out of the flange
    position: [0.0, 0.0, 0.16]
    rpy: [0.0, 0.0, 0.0]
  joint_acceleration: 4.0          # rad/s^2, every joint (stops and the QP's acceleration bounds)
model:
  file: ../models/gripper.yaml     # learned by: ramo learn config/demos/gripper/*.csv
  frame: object                    # the learned path moves with the object...
  demonstrated_object_pose:        # ...relative to where the object stood in the demonstrations
    position: [0.625, 0.0, 0.15]
    rpy: [0.0, 0.0, 0.0]
deformation:                       # H = 5 bumps of eq. (3), evenly spaced, neighbours meet at centres
  overlap: 1.0
hulls:
  links: ../robots/ur10e.spheres.yaml   # the arm's links (issue 18): fit and self-collision pairs in that file
  tool:                            # on the task frame; z_tf points towards the object
    - {centre: [0.0, 0.0, -0.03], radius: 0.035}
    - {centre: [0.0, 0.0, -0.09], radius: 0.045}
    - {centre: [0.0, 0.0, -0.15], radius: 0.05}
    - {centre: [0.0, 0.0, -0.21], radius: 0.05}
  trajectory:                      # on the frames of the H instances of f(s, chi_traj)
    - {centre: [0.0, 0.0, -0.03], radius: 0.035}
    - {centre: [0.0, 0.0, -0.12], radius: 0.05}
    - {centre: [0.0, 0.0, -0.21], radius: 0.05}
distances:
  threshold: 0.03                  # d_th of eq. (21)-(22), m. 3 cm, not 2: the cloud (3000-6000 points/m^2,
                                   # 13-18 mm apart) has no sample on a box's edge, so the nearest sample lies up
                                   # to ~1 cm behind the surface; with 2 cm the safety layer's d_safe = d_th/2 = 1 cm
                                   # was that error and boxes touched the tool (A: 3, D: 2 of 200; docs/controller.md)
  influence: 0.10                  # farther distances give no row, m
profile:
  v_max: 0.15                      # 1/s: about 7 s for the whole approach
  a_max: 0.3                       # 1/s^2
gains: {}                          # Table I of the paper; override any of k1..k6, w1..w6, k_tool, ...
cycle:
  period: 0.001                    # s
monitors:
  goal_position_tolerance: 0.001   # m
  goal_orientation_tolerance: 0.01 # rad
  stall_timeout: 3.0               # s
perception:
  self_filter:
    # The robot's own points are those near its surface (the capsules the fit in that file
    # documents), not the link hull, whose room to spare would hide an obstacle pressed into
    # it (docs/task-format.md, "Self-filter").
    robot_model: ../robots/ur10e.capsules.yaml
