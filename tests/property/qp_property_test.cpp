// 10 000+ seeded random controller-like QPs (n 20-60, m 20-100, equalities, duplicated
// and dependent rows): scaled KKT residuals <= 1e-9, and the warm start from the previous
// problem's active set gives the same answer.
#include <gtest/gtest.h>

#include <memory>

#include "ramo/core/qp/qp.hpp"
#include "support/qp_kkt.hpp"
#include "support/reduced_work.hpp"

namespace ramo {
namespace {

using Problem = qp::QpProblem<64, 128>;
using Solver = qp::QpSolver<64, 128>;
using Solution = qp::QpSolution<64, 128>;

test::RandomQpShape randomShape(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> nd(12, 40);
  test::RandomQpShape s;
  s.n_dense = nd(rng);
  const int n_max = std::min(60, 64) - s.n_dense;
  s.n_slack = std::uniform_int_distribution<int>(std::max(0, 20 - s.n_dense), std::min(n_max, 20))(rng);
  const int m = std::uniform_int_distribution<int>(std::max(20, s.n_slack + 8), 100)(rng);
  s.m_hard = m - s.n_slack;
  s.n_eq = std::uniform_int_distribution<int>(0, std::min(6, s.n_dense / 3))(rng);
  s.n_duplicate = std::uniform_int_distribution<int>(0, 4)(rng);
  s.n_combination = std::uniform_int_distribution<int>(0, 2)(rng);
  s.g_scale = std::uniform_real_distribution<double>(0.5, 5.0)(rng);
  return s;
}

TEST(QpProperty, KktResidualsOnTenThousandControllerLikeProblems) {
  auto p = std::make_unique<Problem>();
  auto solver = std::make_unique<Solver>();
  auto cold = std::make_unique<Solver>();
  auto s = std::make_unique<Solution>();
  auto sc = std::make_unique<Solution>();
  solver->settings.max_iterations = 1000;
  cold->settings.max_iterations = 1000;
  cold->settings.warm_start = false;
  std::mt19937_64 rng(20261213);
  int optimal = 0;
  double worst = 0.0;
  double worst_diff = 0.0;
  long total_iter = 0;
  int explicit_j = 0;  // solves that formed J = L^-T Q explicitly (the op list's fallback)
  // Under asan / qemu (test::kReducedWork) the first 2 000 problems of the same seeded
  // sequence: each problem re-runs the same solver paths (warm and cold, op list and explicit
  // J, both checked below), and there a solve costs ~10-30x its release time. The release
  // build still solves and checks all 10 000.
  constexpr int kProblems = test::fullOrReduced(10000, 2000);
  for (int k = 0; k < kProblems; ++k) {
    const test::RandomQpShape shape = randomShape(rng);
    ASSERT_GE(shape.n_dense + shape.n_slack, 20);
    ASSERT_LE(shape.n_dense + shape.n_slack, 60);
    test::randomControllerProblem(*p, shape, rng);
    // Warm-started from the previous (unrelated) problem's active set, and cold.
    const qp::QpStatus st = solver->solve(*p, *s);
    const qp::QpStatus stc = cold->solve(*p, *sc);
    ASSERT_EQ(st, qp::QpStatus::kOptimal) << "problem " << k << " n=" << p->n << " m=" << p->m;
    ASSERT_EQ(stc, qp::QpStatus::kOptimal) << "problem " << k;
    ++optimal;
    total_iter += sc->iterations;
    explicit_j += (s->explicit_j ? 1 : 0) + (sc->explicit_j ? 1 : 0);
    const test::KktResiduals r = test::kktResiduals(*p, *s);
    worst = std::max(worst, r.max());
    ASSERT_LE(r.max(), 1e-9) << "problem " << k << " st " << r.stationarity << " pr " << r.primal << " du " << r.dual
                             << " co " << r.complementarity;
    const test::KktResiduals rc = test::kktResiduals(*p, *sc);
    worst = std::max(worst, rc.max());
    ASSERT_LE(rc.max(), 1e-9) << "cold problem " << k << " st " << rc.stationarity << " pr " << rc.primal << " du "
                              << rc.dual << " co " << rc.complementarity;
    const double diff = (s->x.head(p->n) - sc->x.head(p->n)).lpNorm<Eigen::Infinity>() /
                        (1.0 + sc->x.head(p->n).lpNorm<Eigen::Infinity>());
    worst_diff = std::max(worst_diff, diff);
    ASSERT_LE(diff, 1e-7) << "problem " << k;
  }
  EXPECT_EQ(optimal, kProblems);
  // Both representations of J are exercised: the implicit op list (most solves) and the
  // explicit J it falls back to when the list grows past its cost or capacity.
  EXPECT_GT(explicit_j, 0);
  EXPECT_LT(explicit_j, 2 * kProblems);
  RecordProperty("worst_kkt", std::to_string(worst));
  std::printf(
      "worst scaled KKT residual %.3g, worst warm/cold difference %.3g, mean cold iterations %.1f, explicit J in %d "
      "of %d solves\n",
      worst, worst_diff, static_cast<double>(total_iter) / kProblems, explicit_j, 2 * kProblems);
}

}  // namespace
}  // namespace ramo
