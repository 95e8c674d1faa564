# Ground-truth geometry of the Franka Panda's links for the simulator's clearance (issue 18):
# what the plant's arm occupies, never seen by the controller (its tool hull is the task's).
# Read because it sits beside panda.urdf (docs/scenario-format.md, "Ground truth"; docs/panda.md).
#
# The fit, in the link frames of panda.urdf (Franka's modified DH: every frame on its joint
# axis; d1 0.333, d3 0.316, a4 0.0825, a5 -0.0825, d5 0.384, a7 0.088, flange d 0.107 m):
#   - segment ends from those kinematics: the upper arm runs along -y of panda_link2 to joint 3
#     and along -z of panda_link3 (d3); the elbow housing (J4) sits a4 = 0.0825 off the upper
#     arm; the forearm's foot (the J5 drive) lies on the J5 axis, -z of panda_link5, and its
#     slim upper strut runs off that axis (+y of panda_link5) up to the J6 housing; the wrist
#     head spans a7 = 0.088 from J6 to J7; the J7 housing ends at the flange (z 0.107);
#   - radii from the housing diameters of Franka's datasheet drawing (joints 1-4 and the J5
#     drive about 120 mm, the forearm strut about 50-60 mm, J6 about 100 mm, J7 about 90 mm),
#     as in Franka's own coarse collision model (cylinders of 0.06, 0.05, 0.04 m, 0.025 m on the
#     strut), each rounded up by 5 mm (the strut by 15 mm): the model errs towards reporting a
#     contact early.
# The base (panda_link0) is left out (it is mounted, up to z 0.14 m); the flange and the tool
# are the task's tool hull. panda.spheres.yaml covers these capsules with spheres.
capsules:
  - {link: panda_link1, from: [0.0, 0.0, -0.193], to: [0.0, 0.0, -0.06], radius: 0.065}   # J1 column, from the top of the base casting (z 0.14 m) to the J2 housing
  - {link: panda_link2, from: [0.0, 0.0, -0.07], to: [0.0, 0.0, 0.07], radius: 0.065}   # J2 housing along its axis
  - {link: panda_link2, from: [0.0, 0.0, 0.0], to: [0.0, -0.15, 0.0], radius: 0.065}   # upper arm, lower half (towards joint 3 at y -0.316)
  - {link: panda_link3, from: [0.0, 0.0, -0.19], to: [0.0, 0.0, 0.0], radius: 0.065}   # upper arm, upper half, up to the elbow plane
  - {link: panda_link4, from: [0.0, 0.0, -0.07], to: [0.0, 0.0, 0.07], radius: 0.065}   # J4 (elbow) housing along its axis, 0.0825 off the upper arm
  - {link: panda_link4, from: [0.0, 0.0, 0.0], to: [-0.0825, 0.1, 0.0], radius: 0.06}   # elbow knuckle back onto the J5 axis
  - {link: panda_link5, from: [0.0, 0.0, -0.284], to: [0.0, 0.0, -0.2], radius: 0.065}   # J5 drive at the forearm's foot (on the J5 axis)
  - {link: panda_link5, from: [0.0, 0.06, -0.2], to: [0.0, 0.085, -0.06], radius: 0.04}   # forearm strut, off the J5 axis towards J6
  - {link: panda_link6, from: [0.0, 0.0, -0.08], to: [0.0, 0.0, 0.015], radius: 0.055}   # J6 housing along its axis
  - {link: panda_link6, from: [0.0, 0.0, 0.0], to: [0.088, 0.0, 0.0], radius: 0.055}   # wrist head, J6 to J7 (a7 0.088)
  - {link: panda_link7, from: [0.0, 0.0, -0.05], to: [0.0, 0.0, 0.08], radius: 0.05}   # J7 housing down to the flange (z 0.107)
