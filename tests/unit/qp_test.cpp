// QpSolver: status codes, equalities, bounds, two-sided rows, degenerate and duplicated
// rows, infeasible problems, the iteration cap, warm starts.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "ramo/core/qp/qp.hpp"
#include "support/qp_kkt.hpp"
#include "support/qp_sequence.hpp"
#include "support/reduced_work.hpp"

namespace ramo {
namespace {

using qp::kInf;
using qp::QpStatus;
using P8 = qp::QpProblem<8, 16>;
using S8 = qp::QpSolver<8, 16>;
using X8 = qp::QpSolution<8, 16>;

// min 1/2 |x - c|^2 over n variables, no constraints yet.
P8 distanceProblem(std::initializer_list<double> c) {
  P8 p;
  const int n = static_cast<int>(c.size());
  EXPECT_TRUE(p.resize(n, 0));
  p.H.topLeftCorner(n, n).setIdentity();
  int i = 0;
  for (double v : c) p.g[i++] = -v;
  return p;
}

void addRow(P8& p, std::initializer_list<double> a, double lo, double hi) {
  const int i = p.m++;
  p.A.row(i).setZero();
  int j = 0;
  for (double v : a) p.A(i, j++) = v;
  p.lbA[i] = lo;
  p.ubA[i] = hi;
}

void expectKkt(const P8& p, const X8& s, double tol = 1e-12) {
  const test::KktResiduals r = test::kktResiduals(p, s);
  EXPECT_LE(r.max(), tol) << "stationarity " << r.stationarity << " primal " << r.primal << " dual " << r.dual
                          << " complementarity " << r.complementarity;
}

TEST(Qp, StatusStrings) {
  EXPECT_STREQ(qp::toString(QpStatus::kOptimal), "optimal");
  EXPECT_STREQ(qp::toString(QpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(qp::toString(QpStatus::kIterationLimit), "iteration_limit");
  EXPECT_STREQ(qp::toString(QpStatus::kNotConvex), "not_convex");
  EXPECT_TRUE(qp::usable(QpStatus::kIterationLimit));
  EXPECT_FALSE(qp::usable(QpStatus::kInfeasible));
}

TEST(Qp, UnconstrainedMinimumInZeroIterations) {
  P8 p;
  ASSERT_TRUE(p.resize(3, 0));
  p.H.topLeftCorner(3, 3) << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  p.g.head(3) << 1, -2, 3;
  S8 s;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_EQ(x.iterations, 0);
  const Eigen::Vector3d ref = -p.H.topLeftCorner(3, 3).llt().solve(p.g.head(3));
  EXPECT_LE((x.x.head(3) - ref).norm(), 1e-13);
  EXPECT_NEAR(x.objective, 0.5 * ref.dot(p.H.topLeftCorner(3, 3) * ref) + p.g.head(3).dot(ref), 1e-13);
}

TEST(Qp, BoundsAreClampsForSeparableProblems) {
  P8 p = distanceProblem({2.0, -3.0, 0.5, 7.0});
  p.lb.head(4) << -1, -1, -1, -kInf;
  p.ub.head(4) << 1, 1, 1, 5;
  S8 s;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_DOUBLE_EQ(x.x[0], 1.0);
  EXPECT_DOUBLE_EQ(x.x[1], -1.0);
  EXPECT_DOUBLE_EQ(x.x[2], 0.5);
  EXPECT_DOUBLE_EQ(x.x[3], 5.0);
  EXPECT_NEAR(x.z[0], -1.0, 1e-14);  // H x + g = z: at the upper bound z <= 0
  EXPECT_NEAR(x.z[1], 2.0, 1e-14);
  EXPECT_EQ(x.z[2], 0.0);
  EXPECT_EQ(x.active, 3);
  expectKkt(p, x);
}

TEST(Qp, EqualityRowsAndEqualityBounds) {
  P8 p = distanceProblem({0.0, 0.0, 0.0});
  addRow(p, {1, 1, 0}, 1.0, 1.0);  // x0 + x1 = 1
  p.lb[2] = p.ub[2] = 0.25;        // x2 = 0.25 as a bound
  S8 s;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], 0.5, 1e-14);
  EXPECT_NEAR(x.x[1], 0.5, 1e-14);
  EXPECT_NEAR(x.x[2], 0.25, 1e-14);
  EXPECT_NEAR(x.y[0], 0.5, 1e-14);
  EXPECT_NEAR(x.z[2], 0.25, 1e-14);
  expectKkt(p, x);
  // An equality with a negative multiplier stays active (it is never dropped).
  p.lbA[0] = p.ubA[0] = -1.0;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], -0.5, 1e-14);
  EXPECT_NEAR(x.y[0], -0.5, 1e-14);
}

TEST(Qp, TwoSidedRowIsOneRowActiveOnEitherSide) {
  P8 p = distanceProblem({3.0, 3.0});
  addRow(p, {1, 1}, -1.0, 2.0);
  S8 s;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0] + x.x[1], 2.0, 1e-14);
  EXPECT_LT(x.y[0], 0.0);  // upper side
  expectKkt(p, x);
  p.g.head(2) << 3.0, 3.0;  // pull to (-3, -3)
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0] + x.x[1], -1.0, 1e-14);
  EXPECT_GT(x.y[0], 0.0);  // lower side
  expectKkt(p, x);
  // No bound on either side: the row is ignored.
  p.lbA[0] = -kInf;
  p.ubA[0] = kInf;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], -3.0, 1e-14);
}

TEST(Qp, DuplicatedAndScaledRowsGiveTheSameAnswer) {
  P8 p = distanceProblem({2.0, 1.0, -1.0});
  addRow(p, {1, 1, 1}, -kInf, 1.0);
  addRow(p, {1, -1, 0}, 0.5, kInf);
  S8 s;
  X8 ref;
  ASSERT_EQ(s.solve(p, ref), QpStatus::kOptimal);
  addRow(p, {1, 1, 1}, -kInf, 1.0);    // exact duplicate
  addRow(p, {2, 2, 2}, -kInf, 2.0);    // scaled duplicate
  addRow(p, {1, -1, 0}, 0.5, kInf);    // duplicate of the other
  addRow(p, {0, 2, 1}, -kInf, 0.5);    // row 0 minus row 1: implied, active at the optimum
  for (bool warm : {false, true}) {
    s.settings.warm_start = warm;
    X8 x;
    ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
    EXPECT_LE((x.x.head(3) - ref.x.head(3)).norm(), 1e-13);
    expectKkt(p, x);
    EXPECT_LE(x.iterations, 6);
  }
  // Duplicated equalities, consistent: fine; inconsistent: infeasible.
  P8 e = distanceProblem({1.0, 2.0});
  addRow(e, {1, 1}, 1.0, 1.0);
  addRow(e, {2, 2}, 2.0, 2.0);
  X8 x;
  ASSERT_EQ(s.solve(e, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], 0.0, 1e-14);
  EXPECT_NEAR(x.x[1], 1.0, 1e-14);
  expectKkt(e, x);
  e.lbA[1] = e.ubA[1] = 2.5;
  EXPECT_EQ(s.solve(e, x), QpStatus::kInfeasible);
}

TEST(Qp, DegenerateVertexDoesNotCycle) {
  // Eight constraints through the origin in 2-D, the objective pulls into the corner.
  P8 p = distanceProblem({-1.0, -2.0});
  for (int k = 0; k < 8; ++k) {
    const double a = 0.2 + 0.15 * k;
    addRow(p, {std::cos(a), std::sin(a)}, 0.0, kInf);
  }
  p.lb.head(2).setZero();
  S8 s;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_LE(x.x.head(2).norm(), 1e-14);
  EXPECT_LE(x.iterations, 10);
  expectKkt(p, x);
  // Again, warm-started from its own active set.
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_LE(x.x.head(2).norm(), 1e-14);
  expectKkt(p, x);
}

TEST(Qp, ZeroRows) {
  P8 p = distanceProblem({1.0});
  addRow(p, {0.0}, -1.0, 1.0);  // 0 in [-1, 1]: always holds
  S8 s;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], 1.0, 1e-15);
  p.lbA[0] = 0.5;  // 0 >= 0.5: never holds
  EXPECT_EQ(s.solve(p, x), QpStatus::kInfeasible);
}

TEST(Qp, InfeasibleProblems) {
  S8 s;
  X8 x;
  {
    P8 p = distanceProblem({0.0, 0.0});
    addRow(p, {1, 1}, 2.0, kInf);
    addRow(p, {1, 1}, -kInf, 1.0);
    EXPECT_EQ(s.solve(p, x), QpStatus::kInfeasible);
  }
  {
    P8 p = distanceProblem({0.0, 0.0});
    p.ub.head(2).setZero();
    addRow(p, {1, 1}, 1.0, kInf);  // x, y <= 0 but x + y >= 1
    EXPECT_EQ(s.solve(p, x), QpStatus::kInfeasible);
  }
  {
    P8 p = distanceProblem({0.0});
    p.lb[0] = 1.0;
    p.ub[0] = 0.0;
    EXPECT_EQ(s.solve(p, x), QpStatus::kInfeasible);
  }
  {
    P8 p = distanceProblem({0.0, 0.0, 0.0});
    addRow(p, {1, 0, 0}, 1.0, 1.0);
    addRow(p, {0, 1, 0}, 1.0, 1.0);
    addRow(p, {1, 1, 0}, 3.0, 3.0);  // dependent and inconsistent equalities
    EXPECT_EQ(s.solve(p, x), QpStatus::kInfeasible);
  }
  {
    P8 p = distanceProblem({0.0, 0.0, 0.0});
    addRow(p, {1, 1, 1}, 1.0, kInf);
    addRow(p, {-1, 0, 0}, 0.0, kInf);
    addRow(p, {0, -1, 0}, 0.0, kInf);
    addRow(p, {0, 0, -1}, 0.0, kInf);  // x >= 0 ... written as -x >= 0, i.e. x <= 0, and sum >= 1
    EXPECT_EQ(s.solve(p, x), QpStatus::kInfeasible);
  }
  // A solve after an infeasible one starts cold and is fine.
  P8 ok = distanceProblem({1.0});
  ASSERT_EQ(s.solve(ok, x), QpStatus::kOptimal);
}

TEST(Qp, NotConvexAndInvalidProblems) {
  S8 s;
  X8 x;
  P8 p = distanceProblem({1.0, 1.0});
  p.H(1, 1) = -1.0;
  p.H(0, 1) = p.H(1, 0) = 0.0;
  EXPECT_EQ(s.solve(p, x), QpStatus::kNotConvex);
  p.H(1, 1) = 0.0;  // positive semidefinite is not enough
  EXPECT_EQ(s.solve(p, x), QpStatus::kNotConvex);
  p.H(1, 1) = 1.0;
  p.g[0] = std::nan("");
  EXPECT_EQ(s.solve(p, x), QpStatus::kInvalidProblem);
  p.g[0] = 0.0;
  p.lb[0] = kInf;
  EXPECT_EQ(s.solve(p, x), QpStatus::kInvalidProblem);
  p.lb[0] = -kInf;
  p.n = 9;
  EXPECT_EQ(s.solve(p, x), QpStatus::kInvalidProblem);
  p.n = 2;
  p.m = 17;
  EXPECT_EQ(s.solve(p, x), QpStatus::kInvalidProblem);
  p.m = 0;
  EXPECT_EQ(s.solve(p, x), QpStatus::kOptimal);
}

TEST(Qp, IterationCapReturnsTheBestIterate) {
  P8 p = distanceProblem({3.0, 3.0, 3.0, 3.0});
  for (int j = 0; j < 4; ++j) addRow(p, {j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0, j == 3 ? 1.0 : 0.0}, -kInf, 1.0);
  S8 s;
  s.settings.warm_start = false;
  s.settings.crash_sweeps = 0;  // plain Goldfarb-Idnani: one row per iteration
  X8 full;
  ASSERT_EQ(s.solve(p, full), QpStatus::kOptimal);
  EXPECT_EQ(full.iterations, 4);
  s.settings.max_iterations = 2;
  X8 x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kIterationLimit);
  EXPECT_EQ(x.iterations, 2);
  EXPECT_FALSE(x.feasible);
  EXPECT_GT(x.max_violation, 0.0);
  EXPECT_NEAR(x.x[0] + x.x[1] + x.x[2] + x.x[3], 2.0 + 6.0, 1e-13);  // two rows added, two not yet
  // A cap of zero on a problem whose unconstrained minimum is feasible: optimal.
  s.settings.max_iterations = 0;
  P8 easy = distanceProblem({0.5});
  easy.ub[0] = 1.0;
  ASSERT_EQ(s.solve(easy, x), QpStatus::kOptimal);
  // With a warm start the same capped problem is solved within the cap.
  s.settings.max_iterations = 1;
  s.settings.warm_start = true;
  ASSERT_EQ(s.solve(p, full), QpStatus::kIterationLimit);  // cold: nothing remembered yet
  s.settings.max_iterations = 100;
  ASSERT_EQ(s.solve(p, full), QpStatus::kOptimal);
  s.settings.max_iterations = 1;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_EQ(x.iterations, 0);
  EXPECT_EQ(x.warm_kept, 4);
}

TEST(Qp, CrashStartNeverChangesTheAnswer) {
  // Cold solves with the crash guess (default) against plain Goldfarb-Idnani from the
  // unconstrained minimum, on the controller scene with jumps: same x, same objective,
  // and the guess is used.
  using Problem = qp::QpProblem<40, 64>;
  std::mt19937_64 rng(23);
  test::ControllerScene scene(rng);
  auto b = std::make_unique<qp::QpBuilder<40, 64>>();
  auto p = std::make_unique<Problem>();
  auto crash = std::make_unique<qp::QpSolver<40, 64>>();
  auto plain = std::make_unique<qp::QpSolver<40, 64>>();
  crash->settings.warm_start = plain->settings.warm_start = false;
  plain->settings.crash_sweeps = 0;
  crash->settings.max_iterations = plain->settings.max_iterations = 500;
  qp::QpSolution<40, 64> xc, xp;
  int crash_iters = 0, plain_iters = 0;
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(scene.build(*b, *p));
    ASSERT_EQ(crash->solve(*p, xc), QpStatus::kOptimal) << k;
    ASSERT_EQ(plain->solve(*p, xp), QpStatus::kOptimal) << k;
    EXPECT_GT(xc.crash_guess, 0) << k;
    EXPECT_EQ(xp.crash_guess, 0) << k;
    ASSERT_LE((xc.x.head(p->n) - xp.x.head(p->n)).lpNorm<Eigen::Infinity>(), 1e-9) << k;
    ASSERT_NEAR(xc.objective, xp.objective, 1e-9 * (1.0 + std::abs(xp.objective)));
    EXPECT_LE(xc.max_violation, crash->settings.feasibility_tol);
    crash_iters += xc.iterations;
    plain_iters += xp.iterations;
    scene.step(rng, k % 50 == 49 ? 0.3 : 2e-3);
  }
  // The guess is a starting point, not a guarantee: on this scene (another seed than the
  // bench's, with jumps) it saves little; both totals stay finite and bounded.
  EXPECT_LT(crash_iters, 2 * plain_iters);
  // Bit-for-bit determinism of the crash path.
  qp::QpSolution<40, 64> again;
  ASSERT_EQ(crash->solve(*p, again), QpStatus::kOptimal);
  EXPECT_EQ(again.x.head(p->n), xc.x.head(p->n));
}

TEST(Qp, CrashStartOnRandomDegenerateProblems) {
  // The crash path (cold, no equalities) on random controller-like problems with duplicated
  // and linearly combined rows: optimal, KKT residuals <= 1e-9, the same x as plain
  // Goldfarb-Idnani, bit-for-bit repeatable.
  using Problem = qp::QpProblem<64, 128>;
  auto p = std::make_unique<Problem>();
  auto crash = std::make_unique<qp::QpSolver<64, 128>>();
  auto plain = std::make_unique<qp::QpSolver<64, 128>>();
  crash->settings.warm_start = plain->settings.warm_start = false;
  crash->settings.max_iterations = plain->settings.max_iterations = 1000;
  plain->settings.crash_sweeps = 0;
  auto xc = std::make_unique<qp::QpSolution<64, 128>>();
  auto xp = std::make_unique<qp::QpSolution<64, 128>>();
  auto again = std::make_unique<qp::QpSolution<64, 128>>();
  std::mt19937_64 rng(5150);
  int used = 0;
  double worst = 0.0;
  // Under asan / qemu (test::kReducedWork) the first 500 problems of the same seeded
  // sequence (the same crash, plain and repeat solves, every check live); the release
  // build still checks all 2 000.
  constexpr int kProblems = test::fullOrReduced(2000, 500);
  for (int k = 0; k < kProblems; ++k) {
    test::RandomQpShape shape;
    shape.n_dense = std::uniform_int_distribution<int>(12, 40)(rng);
    shape.n_slack = std::uniform_int_distribution<int>(std::max(0, 20 - shape.n_dense), 20)(rng);
    shape.m_hard = std::uniform_int_distribution<int>(std::max(20, shape.n_slack + 8), 100)(rng) - shape.n_slack;
    shape.n_eq = 0;
    shape.n_duplicate = std::uniform_int_distribution<int>(0, 6)(rng);
    shape.n_combination = std::uniform_int_distribution<int>(0, 3)(rng);
    shape.g_scale = std::uniform_real_distribution<double>(0.5, 5.0)(rng);
    test::randomControllerProblem(*p, shape, rng);
    ASSERT_EQ(crash->solve(*p, *xc), QpStatus::kOptimal) << k;
    ASSERT_EQ(plain->solve(*p, *xp), QpStatus::kOptimal) << k;
    if (xc->crash_guess > 0) ++used;
    const test::KktResiduals r = test::kktResiduals(*p, *xc);
    worst = std::max(worst, r.max());
    ASSERT_LE(r.max(), 1e-9) << k;
    ASSERT_LE((xc->x.head(p->n) - xp->x.head(p->n)).lpNorm<Eigen::Infinity>(),
              1e-7 * (1.0 + xp->x.head(p->n).lpNorm<Eigen::Infinity>()))
        << k;
    ASSERT_EQ(crash->solve(*p, *again), QpStatus::kOptimal);
    ASSERT_EQ(again->x.head(p->n), xc->x.head(p->n)) << k;
    ASSERT_EQ(again->iterations, xc->iterations) << k;
  }
  EXPECT_GT(used, kProblems / 2);  // the path under test is really taken
  std::printf("crash used in %d of %d, worst scaled KKT residual %.3g\n", used, kProblems, worst);
}

// A warm set of 40 bounds whose multipliers all turn negative: the set-up drops them one
// by one and their rotations overflow the op list (6 NMax ops) mid-way, so J is formed
// explicitly while the drops go on (QpSolution::explicit_j). The answer must be the cold
// one, with KKT residuals at rounding level.
// The cap bounds every active-set change: the crash's adds and the set-up drops of wrong-
// signed multipliers (warm or crash) too. Caps from 1 to past the need, on the bench's
// controller sequence, cold and warm: never more iterations than the cap, and whatever the
// cap, the status is usable (optimal with a KKT point, or the iteration limit).
TEST(Qp, IterationCapBoundsTheSetUpDropsToo) {
  using P40 = qp::QpProblem<40, 64>;
  using S40 = qp::QpSolver<40, 64>;
  using X40 = qp::QpSolution<40, 64>;
  std::vector<P40> seq;
  ASSERT_TRUE(test::controllerSequence(40, test::kBenchSequenceSeed, seq));
  auto solver = std::make_unique<S40>();
  auto sol = std::make_unique<X40>();
  int capped_with_drops = 0;
  for (const bool warm : {false, true}) {
    for (int cap = 1; cap <= 64; cap += 3) {
      solver->settings.max_iterations = cap;
      solver->settings.warm_start = warm;
      solver->resetWarmStart();
      for (std::size_t k = 0; k < seq.size(); ++k) {
        // Warm runs: jump over 8 problems so the remembered set is stale and gets drops.
        const P40& p = seq[warm ? (k * 9) % seq.size() : k];
        const QpStatus st = solver->solve(p, *sol);
        ASSERT_TRUE(qp::usable(st)) << "cap " << cap << " problem " << k;
        ASSERT_LE(sol->iterations, cap) << "cap " << cap << " problem " << k << (warm ? " warm" : " cold");
        if (st == QpStatus::kOptimal) {
          EXPECT_LE(test::kktResiduals(p, *sol).max(), 1e-9) << "cap " << cap << " problem " << k;
        } else if (sol->crash_guess > 0 && sol->crash_guess < cap) {
          ++capped_with_drops;  // the cap fell inside the set-up drops or the dual iteration
        }
      }
    }
  }
  EXPECT_GT(capped_with_drops, 0);
}

TEST(Qp, WarmDropsPastTheOpListCapacityFormJAndKeepTheAnswer) {
  using P40 = qp::QpProblem<40, 64>;
  using S40 = qp::QpSolver<40, 64>;
  using X40 = qp::QpSolution<40, 64>;
  auto p = std::make_unique<P40>();
  auto warm = std::make_unique<S40>();
  auto cold = std::make_unique<S40>();
  auto sw = std::make_unique<X40>();
  auto sc = std::make_unique<X40>();
  cold->settings.warm_start = false;
  constexpr int kN = 40;
  ASSERT_TRUE(p->resize(kN, 0));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::Matrix<double, kN, kN> B;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) B(i, j) = nd(rng);
  p->H.topLeftCorner(kN, kN) = Eigen::Matrix<double, kN, kN>::Identity() + (0.1 / kN) * B * B.transpose();
  p->lb.head(kN).setZero();
  // First problem: the gradient pushes every coordinate below 0, all 40 bounds active.
  p->g.head(kN).setConstant(1.0);
  ASSERT_EQ(warm->solve(*p, *sw), QpStatus::kOptimal);
  ASSERT_EQ(sw->active, kN);
  // Second: the unconstrained minimum is inside, x* = 0.5 + (40 - j) / 40 > 0.
  Eigen::Matrix<double, kN, 1> xs;
  for (int j = 0; j < kN; ++j) xs[j] = 0.5 + (kN - j) / static_cast<double>(kN);
  p->g.head(kN) = -(p->H.topLeftCorner(kN, kN) * xs);
  ASSERT_EQ(warm->solve(*p, *sw), QpStatus::kOptimal);
  ASSERT_EQ(cold->solve(*p, *sc), QpStatus::kOptimal);
  EXPECT_TRUE(sw->explicit_j) << "the drops' rotations did not overflow the op list: the test lost its point";
  EXPECT_EQ(sw->active, 0);
  EXPECT_LE((sw->x.head(kN) - xs).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LE((sw->x.head(kN) - sc->x.head(kN)).lpNorm<Eigen::Infinity>(), 1e-12);
  const test::KktResiduals r = test::kktResiduals(*p, *sw);
  EXPECT_LE(r.max(), 1e-12);
}

TEST(Qp, WarmStartNeverChangesTheAnswer) {
  using Problem = qp::QpProblem<40, 64>;
  std::mt19937_64 rng(11);
  test::ControllerScene scene(rng);
  auto b = std::make_unique<qp::QpBuilder<40, 64>>();
  auto p = std::make_unique<Problem>();
  auto warm = std::make_unique<qp::QpSolver<40, 64>>();
  auto cold = std::make_unique<qp::QpSolver<40, 64>>();
  cold->settings.warm_start = false;
  warm->settings.max_iterations = cold->settings.max_iterations = 500;
  qp::QpSolution<40, 64> xw, xc;
  int warm_iters = 0, cold_iters = 0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(scene.build(*b, *p));
    ASSERT_EQ(warm->solve(*p, xw), QpStatus::kOptimal);
    ASSERT_EQ(cold->solve(*p, xc), QpStatus::kOptimal);
    ASSERT_LE((xw.x.head(p->n) - xc.x.head(p->n)).lpNorm<Eigen::Infinity>(), 1e-9) << k;
    ASSERT_NEAR(xw.objective, xc.objective, 1e-9 * (1.0 + std::abs(xc.objective)));
    warm_iters += xw.iterations;
    cold_iters += xc.iterations;
    // Every 50 cycles a jump (a new obstacle): the stale active set must not matter.
    scene.step(rng, k % 50 == 49 ? 0.3 : 2e-3);
  }
  EXPECT_LT(warm_iters * 5, cold_iters);  // and it is what makes the warm start worth it
  // Changing sizes between solves: remembered constraints beyond the new sizes are ignored.
  auto small = std::make_unique<Problem>();
  ASSERT_TRUE(small->resize(3, 1));
  small->H.topLeftCorner(3, 3).setIdentity();
  small->g.head(3) << -5, -5, -5;
  small->ub.head(3).setOnes();
  small->A.row(0).head(3) << 1, 1, 1;
  small->ubA[0] = 2.0;
  ASSERT_EQ(warm->solve(*small, xw), QpStatus::kOptimal);
  ASSERT_EQ(cold->solve(*small, xc), QpStatus::kOptimal);
  EXPECT_LE((xw.x.head(3) - xc.x.head(3)).norm(), 1e-14);
}

}  // namespace
}  // namespace ramo
