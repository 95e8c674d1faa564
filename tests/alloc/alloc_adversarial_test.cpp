// Controller::step allocates nothing under the adversarial inputs (issue 11,
// tests/support/adversarial.hpp): crowded 50 000-point tube, grazing obstacles, goal at a
// bound and all of them with 16 skin cells, warm and cold started QP, guard around every step.
#include <gtest/gtest.h>

#include "../support/adversarial.hpp"
#include "alloc_guard.hpp"

namespace ramo {
namespace {

namespace adv = test::adversarial;

void expectNoAllocation(bool cold) {
  for (adv::Case c : adv::kAllCases) {
    adv::Options opt;
    opt.cold_qp = cold;
    auto sc = adv::makeScenario(c, test::suctionConfig(), opt);
    adv::Outputs out;
    long allocations = 0;
    int rows = 0;
    for (int k = 0; k < 1000; ++k) {
      adv::prepareCycle(*sc, k);
      {
        test::AllocGuard g;
        sc->controller->step(sc->inputs, out);
        allocations += g.allocations();
      }
      rows = std::max(rows, out.distance_rows);
      adv::advance(*sc, out);
    }
    EXPECT_EQ(allocations, 0) << adv::caseName(c);
    if (c != adv::Case::kGoalAtBound) {
      EXPECT_GT(rows, 0) << adv::caseName(c) << " must exercise the distance rows";
    }
  }
}

TEST(AllocAdversarial, StepAllocatesNothingWarm) { expectNoAllocation(false); }
TEST(AllocAdversarial, StepAllocatesNothingCold) { expectNoAllocation(true); }

}  // namespace
}  // namespace ramo
