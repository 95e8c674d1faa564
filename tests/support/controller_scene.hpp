#pragma once
// The benchmark / allocation scene of issue 7: the SuctionDims controller approaching a
// sphere in a tall bin seen as a 50 000-point cloud, with 3 convex obstacles near the path.
#include <memory>
#include <random>
#include <vector>

#include "controller_fixture.hpp"

namespace ramo::test {

struct BinScene {
  using Cloud = collision::CloudIndex<SuctionDims::kCloudCapacity>;
  std::unique_ptr<SuctionController> controller;
  std::unique_ptr<Cloud> cloud;
  std::array<collision::ConvexObstacle, 3> obstacles;
  SuctionController::Inputs start;
};

/// Bin walls (0.5 x 0.5 x 0.6 m, open at the top) around the object plus clutter at the
/// bottom, sampled with `points` points (seeded), and three obstacles beside the path.
inline BinScene makeBinScene(int points = 50000, SuctionController::Config cfg = suctionConfig()) {
  BinScene sc;
  sc.controller = makeSuctionController(cfg);
  const Chain<6>::VecJ q = nominalQ();
  const Pose object = objectBelowTool(sc.controller->chain(), q, Vec3::Zero(), 0.0);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0), h(0.0, 1.0);
  std::vector<Vec3> pts;
  pts.reserve(static_cast<std::size_t>(points));
  const double half = 0.25, height = 0.6, floor_z = object.p.z() - 0.1;
  for (int i = 0; i < points; ++i) {
    const int face = i % 5;
    Vec3 p;
    if (face < 4) {  // walls
      const double along = half * u(rng), z = floor_z + height * h(rng);
      p = face == 0 ? Vec3(half, along, z) : face == 1 ? Vec3(-half, along, z) : face == 2 ? Vec3(along, half, z)
                                                                                        : Vec3(along, -half, z);
    } else {  // clutter: a bumpy floor kept 8 cm away from the object
      Vec3 f(half * u(rng), half * u(rng), floor_z + 0.03 * h(rng));
      if (f.head<2>().norm() < 0.08) f.head<2>() *= 0.08 / std::max(f.head<2>().norm(), 1e-6) * 1.5;
      p = f;
    }
    pts.push_back(Vec3(p.x() + object.p.x(), p.y() + object.p.y(), p.z()));
  }
  sc.cloud = std::make_unique<BinScene::Cloud>();
  if (sc.cloud->build(pts.data(), static_cast<int>(pts.size())) != collision::CloudBuildStatus::kOk) std::abort();
  SuctionController::Inputs in;
  in.q = q;
  in.object = object;
  sc.controller->start(in) == ControllerStatus::kOk ? void() : std::abort();
  Pose a, b, c;
  sc.controller->trajectoryAt(0.3, a);
  sc.controller->trajectoryAt(0.6, b);
  sc.controller->trajectoryAt(0.8, c);
  sc.obstacles[0] = collision::makeSphereObstacle(0.03, Pose{Mat3::Identity(), a.p + Vec3(0.09, 0.0, 0.0)});
  sc.obstacles[1] = collision::makeBoxObstacle(Vec3(0.02, 0.05, 0.03), Pose{so3::rotZ(0.4), b.p + Vec3(-0.1, 0.02, 0)});
  sc.obstacles[2] = collision::makeCapsuleObstacle(0.015, 0.05, Pose{so3::rotX(1.2), c.p + Vec3(0.0, 0.11, 0.0)});
  in.cloud = sc.cloud.get();
  in.obstacles = sc.obstacles.data();
  in.obstacle_count = 3;
  sc.start = in;
  return sc;
}

}  // namespace ramo::test
