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
