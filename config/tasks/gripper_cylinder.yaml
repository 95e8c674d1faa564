# Use case A (paper sec. VI-A): a 2-finger gripper grasps a standing cylinder from the side.
# Object and tool sections of the task (docs/task-format.md); the controller's sections
# (hulls, weights, gains, profile) are added by their own loaders.
object:
  pose:
    position: [0.60, 0.10, 0.05]   # m, world: centre of the cylinder's base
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
