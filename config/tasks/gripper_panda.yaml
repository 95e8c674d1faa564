# Use case A (paper sec. VI-A) on the 7-joint Franka Panda (docs/panda.md): the gripper of
# gripper_cylinder.yaml grasps a standing cylinder from the side. Same tool, hulls, model and
# gains as the UR10e task; the cylinder at (0.55, -0.10) m in front of the base and turned by
# -pi/2, so the gripper comes across from the +y side (a side grasp pointing away from the base puts the
# Panda's joints 2, 5 or 6 at their limits: docs/panda.md); the learned path, in the object
# frame, turns with it. Selects Gripper7Dims (7 joints, 3 tool DOF).
object:
  pose:
    position: [0.55, -0.10, 0.15]  # m, world: centre of the cylinder's base, on the table
    rpy: [0.0, 0.0, -pi/2]         # rad, Rz(yaw) Ry(pitch) Rx(roll): -x_obj (the grasped side) faces +y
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
  initial_orientation:             # task frame at t = 0: z_tf = -y_world (towards the object), x_tf = +x_world
    rpy: [pi/2, 0.0, 0.0]
  bounds:
    phi_x: [-0.01, 0.01]           # m: aperture 0.09 m minus the 0.07 m diameter, halved
    phi_z: [0.0, 0.03]             # m: fingertips up to 3 cm past the surface
    theta_x: [-0.35, 0.35]         # rad: tilt about the closing axis
  preferred:
    phi_x: 0.0
    phi_z: 0.02
    theta_x: 0.0
robot:
  urdf: ../robots/panda.urdf
  base: panda_link0
  tip: panda_link8                 # the flange
  tool_offset:                     # task frame between the fingertips, 0.16 m out of the flange
    position: [0.0, 0.0, 0.16]
    rpy: [0.0, 0.0, 0.0]
  joint_acceleration: 4.0          # rad/s^2, every joint (stops and the QP's acceleration bounds)
  rest_posture: [0.374, 0.406, 0.825, -1.716, -0.951, 0.492, 1.0]   # rad: A0_panda's start (its IK solution); the self-motion goes here (issue 18)
model:
  file: ../models/gripper.yaml     # learned by: ramo learn config/demos/gripper/*.csv
  frame: object                    # the learned path moves with the object...
  demonstrated_object_pose:        # ...relative to where the object stood in the (UR10e) demonstrations
    position: [0.625, 0.0, 0.15]
    rpy: [0.0, 0.0, 0.0]
deformation:                       # H = 5 bumps of eq. (3), evenly spaced, neighbours meet at centres
  overlap: 1.0
hulls:
  links: ../robots/panda.spheres.yaml   # the arm's links (issue 18): fit in that file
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
    robot_model: ../robots/panda.capsules.yaml
