// Controller::step allocates nothing: a full approach through the bin scene (50 000-point
// cloud, 3 convex obstacles, both hulls) with the allocation guard around every step.
#include <gtest/gtest.h>

#include "../support/controller_scene.hpp"
#include "alloc_guard.hpp"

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

}  // namespace
}  // namespace ramo
