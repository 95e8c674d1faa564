// 10 000+ seeded random controller-like QPs (n 20-60, m 20-100, equalities, duplicated
// and dependent rows): scaled KKT residuals <= 1e-9, and the warm start from the previous
// problem's active set gives the same answer.
#include <gtest/gtest.h>

#include <memory>

#include "ramo/core/qp/qp.hpp"
#include "support/qp_kkt.hpp"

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
  constexpr int kProblems = 10000;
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
    const test::KktResiduals r = test::kktResiduals(*p, *s);
    worst = std::max(worst, r.max());
    ASSERT_LE(r.max(), 1e-9) << "problem " << k << " st " << r.stationarity << " pr " << r.primal << " du " << r.dual
                             << " co " << r.complementarity;
    const double diff = (s->x.head(p->n) - sc->x.head(p->n)).lpNorm<Eigen::Infinity>() /
                        (1.0 + sc->x.head(p->n).lpNorm<Eigen::Infinity>());
    worst_diff = std::max(worst_diff, diff);
    ASSERT_LE(diff, 1e-7) << "problem " << k;
  }
  EXPECT_EQ(optimal, kProblems);
  RecordProperty("worst_kkt", std::to_string(worst));
  std::printf("worst scaled KKT residual %.3g, worst warm/cold difference %.3g, mean cold iterations %.1f\n", worst,
              worst_diff, static_cast<double>(total_iter) / kProblems);
}

}  // namespace
}  // namespace ramo
