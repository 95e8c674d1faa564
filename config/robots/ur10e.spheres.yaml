# Link hull of the UR10e (issue 18): the spheres the controller keeps off the point cloud, the
# obstacles and each other, on every moving link but the last (wrist_3_link carries the flange
# and the tool: the task's tool hull covers it). Shared by every UR10e task: `hulls.links:
# ../robots/ur10e.spheres.yaml` (docs/task-format.md, "Link hull").
#
# The fit: spheres along each capsule of ur10e.capsules.yaml (the ground truth the simulator
# measures, fitted there to Universal Robots' published kinematics and drawing), in the same
# link frames. n spheres at spacing h along a capsule of radius r, radius
#   R = sqrt(r^2 + (h/2)^2)  (rounded up to the mm),
# cover it: a point of the capsule lies within r of its axis and within h/2 along the axis of
# a sphere centre. h is chosen so that R - r <= 12 mm (20 mm on the shoulder, whose spheres only
# turn about the base axis), and where two capsules of a link meet, one sphere (the larger R)
# sits at the shared end. 33 spheres. tests/unit/collision/link_spheres_test.cpp checks the cover.
# The J1 column of the shoulder is left out: it stands on the mount and turns in place.
#
# Self-collision: every pair of spheres on bodies two or more joints apart is checked (270
# pairs with a 4-sphere tool hull), less the 11 pairs whose distance no joint changes (the
# loader finds them by sampling postures: e.g. the wrist-1 housing, on the wrist-1 axis, and
# the wrist-2 frame's origin, which only turns about it), and except
#   - wrist_1_link with the tool: the tool hull's flange sphere and the wrist-2 housing come
#     within -14 mm only by the spheres' inflation (sampled over 4000 postures); the wrist
#     cannot fold the flange onto its own housing.
# Sampled over 4000 random postures, no other pair overlaps in more than 4 % of them: none is
# kept apart by the geometry alone, so none is left out.
spheres:
  - {link: shoulder_link, centre: [0.0, 0.06, 0.0], radius: 0.098}   # J2 housing
  - {link: shoulder_link, centre: [0.0, -0.058, 0.0], radius: 0.098}   # J2 housing
  - {link: shoulder_link, centre: [0.0, -0.176, 0.0], radius: 0.098}   # J2 housing
  - {link: upper_arm_link, centre: [0.0, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.0766, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.1532, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.2298, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.3064, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.3829, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.4595, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.5361, 0.0, 0.176], radius: 0.070}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.6127, 0.0, 0.176], radius: 0.073}   # upper-arm tube
  - {link: upper_arm_link, centre: [-0.6127, 0.0, 0.103], radius: 0.073}   # elbow housing
  - {link: upper_arm_link, centre: [-0.6127, 0.0, 0.03], radius: 0.073}   # elbow housing
  - {link: forearm_link, centre: [0.0, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.0714, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.1429, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.2143, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.2858, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.3572, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.4287, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.5001, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.5716, 0.0, 0.045], radius: 0.060}   # forearm tube
  - {link: forearm_link, centre: [-0.5716, 0.0, 0.045], radius: 0.054}   # wrist-1 housing
  - {link: forearm_link, centre: [-0.5716, 0.0, 0.0967], radius: 0.054}   # wrist-1 housing
  - {link: forearm_link, centre: [-0.5716, 0.0, 0.1483], radius: 0.054}   # wrist-1 housing
  - {link: forearm_link, centre: [-0.5716, 0.0, 0.2], radius: 0.054}   # wrist-1 housing
  - {link: wrist_1_link, centre: [0.0, 0.0, 0.0], radius: 0.056}   # wrist-2 housing
  - {link: wrist_1_link, centre: [0.0, -0.0599, 0.0], radius: 0.056}   # wrist-2 housing
  - {link: wrist_1_link, centre: [0.0, -0.1198, 0.0], radius: 0.056}   # wrist-2 housing
  - {link: wrist_2_link, centre: [0.0, 0.0, 0.0], radius: 0.053}   # wrist-3 housing
  - {link: wrist_2_link, centre: [0.0, 0.045, 0.0], radius: 0.053}   # wrist-3 housing
  - {link: wrist_2_link, centre: [0.0, 0.09, 0.0], radius: 0.053}   # wrist-3 housing
# Seen by the camera, removed from the cloud by the self-filter, never avoided: the J1
# housing (the capsule from z -0.09 to 0 of shoulder_link, r 0.078) sits on the J1 axis, so no
# joint moves it and a distance row on it could only be infeasible. Two spheres of 8.5 cm at
# z -0.02 and -0.09 cover its side (sqrt(0.078^2 + 0.035^2) = 0.0855 between them) and its
# bottom cap; the top cap lies in the J2 housing's spheres.
filter_only:
  - {link: shoulder_link, centre: [0.0, 0.0, -0.02], radius: 0.086}
  - {link: shoulder_link, centre: [0.0, 0.0, -0.09], radius: 0.086}
self_collision:
  ignore:
    - [wrist_1_link, tool]
