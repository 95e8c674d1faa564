// start() restarts a task exactly: a controller that made a step and was started again
// from the same inputs gives bit-identical outputs to one started once. The firmware relies
// on this for its warm-up step at Ready -> Approach (firmware/src/application.cpp).
#include <gtest/gtest.h>

#include "../support/controller_scene.hpp"

namespace ramo {
namespace {

TEST(ControllerRestart, StartAfterAWarmUpStepGivesBitIdenticalCycles) {
  auto once = test::makeBinScene(5000);
  auto warmed = test::makeBinScene(5000);
  test::SuctionController::Outputs discarded;
  warmed.controller->step(warmed.start, discarded);
  ASSERT_GT(discarded.chi[0], 0.0) << "the warm-up step must really move the task on";
  ASSERT_EQ(warmed.controller->start(warmed.start), ControllerStatus::kOk);

  auto in_a = once.start;
  auto in_b = warmed.start;
  test::SuctionController::Outputs a, b;
  const double dt = once.controller->config().dt;
  for (int k = 0; k < 200; ++k) {
    in_a.t = in_b.t = k * dt;
    once.controller->step(in_a, a);
    warmed.controller->step(in_b, b);
    ASSERT_EQ(a.qd_cmd, b.qd_cmd) << "cycle " << k;
    ASSERT_EQ(a.chi, b.chi) << "cycle " << k;
    ASSERT_EQ(a.qp_iterations, b.qp_iterations) << "cycle " << k;
    in_a.q = a.q_target;
    in_a.qd = a.qd_cmd;
    in_b.q = b.q_target;
    in_b.qd = b.qd_cmd;
  }
  EXPECT_GT(a.chi[0], 0.0);
}

}  // namespace
}  // namespace ramo

namespace ramo {
namespace {
TEST(ControllerRestart, ProbeStateRestore) {
  auto scene = test::makeBinScene(5000);
  auto& c = *scene.controller;
  auto in = scene.start;
  test::SuctionController::Outputs out;
  const double dt = c.config().dt;
  auto cycle = [&](int k) { in.t = k * dt; c.step(in, out); in.q = out.q_target; in.qd = out.qd_cmd; };
  for (int k = 0; k < 60; ++k) cycle(k);
  const auto saved = c.state();
  const auto in_saved = in;
  std::vector<test::SuctionController::VecJ> first;
  std::vector<int> its;
  auto p60 = std::make_unique<test::SuctionController::Problem>();
  for (int k = 60; k < 90; ++k) { cycle(k); first.push_back(out.qd_cmd); its.push_back(out.qp_iterations); if (k == 60) *p60 = c.lastProblem(); }
  c.setState(saved);
  in = in_saved;
  for (int k = 60; k < 90; ++k) {
    cycle(k);
    const auto i = static_cast<std::size_t>(k - 60);
    if (!(out.qd_cmd == first[i])) {
      const auto& P = c.lastProblem();
      Eigen::Index r0 = 0, c0 = 0;
      const double dh = (P.H - p60->H).topLeftCorner(P.n, P.n).cwiseAbs().maxCoeff(&r0, &c0);
      std::printf("PROBE cycle %d it %d/%d n %d/%d m %d/%d dH %g at %ld,%ld dg %g\n", k, out.qp_iterations, its[i], P.n, p60->n, P.m,
                  p60->m, dh, static_cast<long>(r0), static_cast<long>(c0), (P.g - p60->g).head(P.n).cwiseAbs().maxCoeff());
    }
    ASSERT_TRUE(out.qd_cmd == first[i]) << "cycle " << k;
  }
}
}  // namespace
}  // namespace ramo

#include "../support/controller_fixture.hpp"
namespace ramo {
namespace {
TEST(ControllerRestart, ProbeStateRestoreConvex) {
  auto cp = test::makeSuctionController();
  auto& c = *cp;
  const auto q = test::nominalQ();
  const Pose object = test::objectBelowTool(c.chain(), q, Vec3::Zero(), 0.0);
  test::SuctionController::Inputs in;
  in.q = q;
  in.object = object;
  in.object_known = true;
  ASSERT_EQ(c.start(in), ControllerStatus::kOk);
  collision::ConvexObstacle obstacle;
  obstacle.shape = collision::ConvexShape::kSphere;
  obstacle.radius = 0.04;
  in.obstacles = &obstacle;
  in.obstacle_count = std::getenv("PROBE_NO_OBS") ? 0 : 1;
  ChainData<6> kin;
  test::SuctionController::Outputs out;
  const double dt = c.config().dt;
  auto cycle = [&](int k) {
    in.t = k * dt;
    forwardKinematics(c.chain(), kin, in.q);
    obstacle.pose.p = kin.tool.p + kin.tool.R.col(2) * 0.12 + Vec3(0.1 - 0.002 * k, 0.0, 0.0);
    c.step(in, out); in.q = out.q_target; in.qd = out.qd_cmd; };
  for (int k = 0; k < 60; ++k) cycle(k);
  const auto saved = c.state();
  const auto in_saved = in;
  std::vector<test::SuctionController::VecJ> first;
  for (int k = 60; k < 90; ++k) { cycle(k); first.push_back(out.qd_cmd); }
  c.setState(saved);
  in = in_saved;
  for (int k = 60; k < 90; ++k) {
    cycle(k);
    ASSERT_TRUE(out.qd_cmd == first[static_cast<std::size_t>(k - 60)]) << "cycle " << k;
  }
  // A second controller configured alike, never started.
  auto other = test::makeSuctionController();
  other->setState(saved);
  in = in_saved;
  for (int k = 60; k < 90; ++k) {
    in.t = k * dt;
    forwardKinematics(other->chain(), kin, in.q);
    obstacle.pose.p = kin.tool.p + kin.tool.R.col(2) * 0.12 + Vec3(0.1 - 0.002 * k, 0.0, 0.0);
    other->step(in, out); in.q = out.q_target; in.qd = out.qd_cmd;
    ASSERT_TRUE(out.qd_cmd == first[static_cast<std::size_t>(k - 60)]) << "other, cycle " << k;
  }
}
}  // namespace
}  // namespace ramo
