# Link-hull spheres of the Franka Panda (issue 18), for the controller's link rows: each
# capsule of panda.capsules.yaml (the ground-truth fit, documented there) covered by spheres
# along its segment, ends included, n = ceil(L / 0.1) + 1 of them at spacing h = L / (n - 1)
# (h <= 0.1 m), each of radius R = sqrt(r^2 + (h/2)^2) + 0.005 (margin), rounded up to the mm,
# so the union covers the capsule (a point at distance r from the axis lies within h/2 of a
# centre along it); spheres of one link that fall on the same centre are merged (the larger R).
# 28 spheres on panda_link1 .. panda_link7 (the J7 housing, which J1..J6 swing: the tool
# hull starts at the flange below it). tests/unit/collision/link_spheres_test.cpp checks the cover.
spheres:
  - {link: panda_link1, centre: [0.0, 0.0, -0.193], radius: 0.079}
  - {link: panda_link1, centre: [0.0, 0.0, -0.1265], radius: 0.079}
  - {link: panda_link1, centre: [0.0, 0.0, -0.06], radius: 0.079}
  - {link: panda_link2, centre: [0.0, 0.0, -0.07], radius: 0.079}
  - {link: panda_link2, centre: [0.0, 0.0, 0.0], radius: 0.081}
  - {link: panda_link2, centre: [0.0, 0.0, 0.07], radius: 0.079}
  - {link: panda_link2, centre: [0.0, -0.075, 0.0], radius: 0.081}
  - {link: panda_link2, centre: [0.0, -0.15, 0.0], radius: 0.081}
  - {link: panda_link3, centre: [0.0, 0.0, -0.19], radius: 0.086}
  - {link: panda_link3, centre: [0.0, 0.0, -0.095], radius: 0.086}
  - {link: panda_link3, centre: [0.0, 0.0, 0.0], radius: 0.086}
  - {link: panda_link4, centre: [0.0, 0.0, -0.07], radius: 0.079}
  - {link: panda_link4, centre: [0.0, 0.0, 0.0], radius: 0.079}
  - {link: panda_link4, centre: [0.0, 0.0, 0.07], radius: 0.079}
  - {link: panda_link4, centre: [-0.0413, 0.05, 0.0], radius: 0.074}
  - {link: panda_link4, centre: [-0.0825, 0.1, 0.0], radius: 0.074}
  - {link: panda_link5, centre: [0.0, 0.0, -0.284], radius: 0.083}
  - {link: panda_link5, centre: [0.0, 0.0, -0.2], radius: 0.083}
  - {link: panda_link5, centre: [0.0, 0.06, -0.2], radius: 0.059}
  - {link: panda_link5, centre: [0.0, 0.0725, -0.13], radius: 0.059}
  - {link: panda_link5, centre: [0.0, 0.085, -0.06], radius: 0.059}
  - {link: panda_link6, centre: [0.0, 0.0, -0.08], radius: 0.078}
  - {link: panda_link6, centre: [0.0, 0.0, 0.015], radius: 0.078}
  - {link: panda_link6, centre: [0.0, 0.0, 0.0], radius: 0.076}
  - {link: panda_link6, centre: [0.088, 0.0, 0.0], radius: 0.076}
  - {link: panda_link7, centre: [0.0, 0.0, -0.05], radius: 0.065}
  - {link: panda_link7, centre: [0.0, 0.0, 0.015], radius: 0.065}
  - {link: panda_link7, centre: [0.0, 0.0, 0.08], radius: 0.065}
