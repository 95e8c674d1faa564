// The QP builder's per-cycle path and QpSolver::solve (warm, cold, infeasible, capped)
// allocate nothing.
#include <gtest/gtest.h>

#include <memory>

#include "alloc_guard.hpp"
#include "ramo/core/qp/qp.hpp"
#include "ramo/core/qp/qp_builder.hpp"
#include "support/qp_kkt.hpp"
#include "support/qp_sequence.hpp"

namespace ramo {
namespace {

#ifdef RAMO_ALLOC_CHECK
struct EigenNoMalloc {
  EigenNoMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~EigenNoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
};
#else
struct EigenNoMalloc {
  EigenNoMalloc() {}  // user-provided: no unused-variable warning
};
#endif

TEST(AllocQp, BuilderAndSolveAllocateNothing) {
  std::mt19937_64 rng(3);
  test::ControllerScene scene(rng);
  std::mt19937_64 drift(4);
  auto b = std::make_unique<qp::QpBuilder<40, 64>>();
  auto p = std::make_unique<qp::QpProblem<40, 64>>();
  auto warm = std::make_unique<qp::QpSolver<40, 64>>();
  auto cold = std::make_unique<qp::QpSolver<40, 64>>();
  cold->settings.warm_start = false;
  auto x = std::make_unique<qp::QpSolution<40, 64>>();
  int optimal = 0;
  long iterations = 0;
  {
    test::AllocGuard g;
    EigenNoMalloc no_eigen_malloc;
    for (int k = 0; k < 50; ++k) {
      const bool built = scene.build(*b, *p);
      EXPECT_TRUE(built);
      if (warm->solve(*p, *x) == qp::QpStatus::kOptimal) ++optimal;
      iterations += x->iterations;
      if (cold->solve(*p, *x) == qp::QpStatus::kOptimal) ++optimal;
      iterations += x->iterations;
      scene.step(drift);
    }
    EXPECT_EQ(g.allocations(), 0);
  }
  EXPECT_EQ(optimal, 100);
  EXPECT_GT(iterations, 500);  // the solver really worked inside the guard
}

TEST(AllocQp, LargestCapacityAndFailurePathsAllocateNothing) {
  std::mt19937_64 rng(5);
  auto p = std::make_unique<qp::QpProblem<64, 128>>();
  auto s = std::make_unique<qp::QpSolver<64, 128>>();
  auto x = std::make_unique<qp::QpSolution<64, 128>>();
  test::RandomQpShape shape;
  shape.n_dense = 40;
  shape.n_slack = 20;
  shape.m_hard = 80;
  test::randomControllerProblem(*p, shape, rng);
  s->settings.max_iterations = 1000;
  test::AllocGuard g;
  EigenNoMalloc no_eigen_malloc;
  EXPECT_EQ(s->solve(*p, *x), qp::QpStatus::kOptimal);
  EXPECT_EQ(s->solve(*p, *x), qp::QpStatus::kOptimal);  // warm
  s->settings.max_iterations = 3;
  s->resetWarmStart();
  EXPECT_EQ(s->solve(*p, *x), qp::QpStatus::kIterationLimit);
  p->lbA[20] = p->ubA[20] + 1.0;  // contradictory row
  EXPECT_EQ(s->solve(*p, *x), qp::QpStatus::kInfeasible);
  EXPECT_EQ(g.allocations(), 0);
}

}  // namespace
}  // namespace ramo
