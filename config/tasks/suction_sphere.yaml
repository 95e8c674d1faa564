# Use case B (paper sec. VI-B): a suction cup picks a sphere from a bin, from above.
# Object and tool sections of the task (docs/task-format.md).
object:
  pose:
    position: [0.50, -0.20, 0.10]  # m, world: centre of the sphere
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
