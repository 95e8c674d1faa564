// Controller::step allocates nothing: a full approach through the bin scene (50 000-point
// cloud, 3 convex obstacles, both hulls) with the allocation guard around every step.
#include <gtest/gtest.h>

#include "../support/controller_scene.hpp"
#include "alloc_guard.hpp"
#if RAMO_ALLOC_WITH_CONFIG
#include "../support/robots.hpp"
#include "ramo/config/task_loader.hpp"
#endif

namespace ramo {
namespace {

TEST(AllocController, StepAllocatesNothing) {
  auto scene = test::makeBinScene();
  auto in = scene.start;
  test::SuctionController::Outputs out;
  long allocations = 0;
  int rows = 0;
  for (int k = 0; k < 1500; ++k) {
    in.t = k * scene.controller->config().dt;
    {
      test::AllocGuard g;
      scene.controller->step(in, out);
      allocations += g.allocations();
    }
    rows = std::max(rows, out.distance_rows);
    in.q = out.q_target;
    in.qd = out.qd_cmd;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(rows, 0) << "the scene must exercise the distance rows";
}

#if RAMO_ALLOC_WITH_CONFIG
TEST(AllocController, StepWithTheLinkHullAllocatesNothing) {
  // The UR10e's link hull and self-collision pairs as the shipped suction task loads them
  // (config/robots/ur10e.spheres.yaml; the fixture's tool hull has the same 4 spheres), and a
  // sphere beside the forearm so that link rows are built.
  const auto task = config::loadTask<SuctionDims>(test::sourcePath("config/tasks/suction_sphere.yaml"));
  auto cfg = test::suctionConfig();
  cfg.link_hull = task->config.link_hull;
  cfg.self_pairs = task->config.self_pairs;
  ASSERT_GT(cfg.link_hull.size(), 20u);
  ASSERT_GT(cfg.self_pairs.size(), 100u);
  auto scene = test::makeBinScene(50000, cfg);
  auto in = scene.start;
  ChainData<6> kin;
  forwardKinematics(scene.controller->chain(), kin, in.q);
  scene.obstacles[2] = collision::makeSphereObstacle(0.03, Pose{Mat3::Identity(), kin.body[3] * Vec3(-0.3, 0.12, 0.045)});
  test::SuctionController::Outputs out;
  long allocations = 0;
  int link_cycles = 0, self_cycles = 0;
  for (int k = 0; k < 1500; ++k) {
    in.t = k * scene.controller->config().dt;
    {
      test::AllocGuard g;
      scene.controller->step(in, out);
      allocations += g.allocations();
    }
    link_cycles += std::isfinite(out.min_link_distance) ? 1 : 0;
    self_cycles += std::isfinite(out.min_self_distance) ? 1 : 0;
    in.q = out.q_target;
    in.qd = out.qd_cmd;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(link_cycles, 0) << "the scene must exercise the link rows";
  EXPECT_GT(self_cycles, 0) << "and the self-collision rows";
}
#endif

}  // namespace
}  // namespace ramo
