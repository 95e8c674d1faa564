// The QP solver against independent references: an enumeration of active sets (n <= 6)
// that solves the KKT system of every linearly independent working set, and
// Hock-Schittkowski problems 21, 35 and 76 at their published optima
// (Hock & Schittkowski, "Test Examples for Nonlinear Programming Codes", 1981).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "ramo/core/qp/qp.hpp"
#include "support/qp_kkt.hpp"

namespace ramo {
namespace {

using qp::kInf;
using qp::QpStatus;
using P = qp::QpProblem<8, 16>;
using S = qp::QpSolver<8, 16>;
using X = qp::QpSolution<8, 16>;

// One side of one constraint as n' x >= b (or = b for equalities).
struct Side {
  Eigen::VectorXd a;
  double b;
  bool equality;
};

std::vector<Side> sides(const P& p) {
  std::vector<Side> s;
  const int n = p.n;
  for (int j = 0; j < n + p.m; ++j) {
    Eigen::VectorXd a = j < n ? Eigen::VectorXd::Unit(n, j) : Eigen::VectorXd(p.A.row(j - n).head(n).transpose());
    const double lo = j < n ? p.lb[j] : p.lbA[j - n];
    const double hi = j < n ? p.ub[j] : p.ubA[j - n];
    if (lo == hi) {
      s.push_back({a, lo, true});
      continue;
    }
    if (std::isfinite(lo)) s.push_back({a, lo, false});
    if (std::isfinite(hi)) s.push_back({-a, -hi, false});
  }
  return s;
}

// Enumeration: the minimiser over all KKT points of linearly independent working sets
// (strictly convex: the optimum is one of them). false when none is feasible.
bool enumerate(const P& p, Eigen::VectorXd& best) {
  const int n = p.n;
  const Eigen::MatrixXd H = p.H.topLeftCorner(n, n);
  const Eigen::VectorXd g = p.g.head(n);
  const std::vector<Side> all = sides(p);
  const int k = static_cast<int>(all.size());
  std::vector<int> eq, ineq;
  // Equalities: a maximal linearly independent subset is always in the working set (the
  // dependent ones are then only checked for feasibility).
  Eigen::MatrixXd E(n, 0);
  for (int i = 0; i < k; ++i) {
    const Side& s = all[static_cast<std::size_t>(i)];
    if (!s.equality) {
      ineq.push_back(i);
      continue;
    }
    Eigen::MatrixXd E2(n, E.cols() + 1);
    E2 << E, s.a;
    if (Eigen::FullPivLU<Eigen::MatrixXd>(E2).rank() == E2.cols()) {
      E = E2;
      eq.push_back(i);
    }
  }
  double best_f = kInf;
  const auto ni = static_cast<unsigned>(ineq.size());
  for (unsigned mask = 0; mask < (1u << ni); ++mask) {
    std::vector<int> w = eq;
    for (unsigned b = 0; b < ni; ++b)
      if (mask & (1u << b)) w.push_back(ineq[b]);
    const int q = static_cast<int>(w.size());
    if (q > n) continue;
    Eigen::MatrixXd N(n, q);
    Eigen::VectorXd bb(q);
    for (int c = 0; c < q; ++c) {
      N.col(c) = all[static_cast<std::size_t>(w[static_cast<std::size_t>(c)])].a;
      bb[c] = all[static_cast<std::size_t>(w[static_cast<std::size_t>(c)])].b;
    }
    if (q > 0 && Eigen::FullPivLU<Eigen::MatrixXd>(N).rank() < q) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + q, n + q);
    K.topLeftCorner(n, n) = H;
    K.topRightCorner(n, q) = -N;
    K.bottomLeftCorner(q, n) = N.transpose();
    Eigen::VectorXd rhs(n + q);
    rhs << -g, bb;
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    const Eigen::VectorXd u = sol.tail(q);
    bool ok = true;
    for (int c = 0; c < q && ok; ++c)
      if (!all[static_cast<std::size_t>(w[static_cast<std::size_t>(c)])].equality && u[c] < -1e-9) ok = false;
    for (const Side& s : all) {
      const double r = s.a.dot(x) - s.b;
      if (ok && (r < -1e-9 * (1.0 + std::abs(s.b)) || (s.equality && r > 1e-9 * (1.0 + std::abs(s.b))))) ok = false;
    }
    if (!ok) continue;
    const double f = 0.5 * x.dot(H * x) + g.dot(x);
    if (f < best_f) {
      best_f = f;
      best = x;
    }
  }
  return std::isfinite(best_f);
}

void randomSmallProblem(P& p, std::mt19937_64& rng, bool make_feasible) {
  std::uniform_int_distribution<int> nn(1, 6), mm(0, 5);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  const int n = nn(rng);
  int m = mm(rng);
  (void)p.resize(n, m);
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = nd(rng);
  p.H.topLeftCorner(n, n) = B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < n; ++j) p.g[j] = 3.0 * nd(rng);
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) x0[j] = nd(rng);
  int sides_left = 14;  // keep the enumeration small
  for (int j = 0; j < n; ++j) {
    const double c = ud(rng);
    if (c < 0.3 && sides_left >= 2) {
      p.lb[j] = x0[j] - ud(rng);
      p.ub[j] = x0[j] + ud(rng);
      sides_left -= 2;
    } else if (c < 0.5 && sides_left >= 1) {
      p.ub[j] = x0[j] + 0.5 * ud(rng);
      --sides_left;
    } else if (c < 0.55) {
      p.lb[j] = p.ub[j] = x0[j];
    }
  }
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) p.A(i, j) = ud(rng) < 0.7 ? nd(rng) : 0.0;
    if (i > 0 && ud(rng) < 0.2) p.A.row(i) = p.A.row(i - 1) * (ud(rng) < 0.5 ? 1.0 : 2.0);  // duplicated
    const double v = p.A.row(i).head(n).dot(x0);
    const double c = ud(rng);
    if (c < 0.1) {
      p.lbA[i] = p.ubA[i] = v;
    } else if (c < 0.5 || sides_left < 2) {
      p.lbA[i] = v - 0.5 * ud(rng);
      --sides_left;
    } else {
      p.lbA[i] = v - 0.5 * ud(rng);
      p.ubA[i] = v + 0.5 * ud(rng);
      sides_left -= 2;
    }
    if (!make_feasible && ud(rng) < 0.5) {  // push the bounds apart from x0: maybe infeasible
      p.lbA[i] += 2.0 * ud(rng);
      p.ubA[i] = std::max(p.ubA[i], p.lbA[i]);
    }
    if (sides_left <= 0) {
      p.m = i + 1;
      break;
    }
  }
}

TEST(QpOracle, MatchesActiveSetEnumeration) {
  std::mt19937_64 rng(42);
  auto solver = std::make_unique<S>();
  int checked = 0, infeasible = 0;
  for (int k = 0; k < 3000; ++k) {
    P p;
    randomSmallProblem(p, rng, k % 3 != 0);
    Eigen::VectorXd ref;
    const bool feasible = enumerate(p, ref);
    X x;
    solver->settings.warm_start = (k % 2 == 0);
    const QpStatus st = solver->solve(p, x);
    if (!feasible) {
      EXPECT_EQ(st, QpStatus::kInfeasible) << "problem " << k;
      ++infeasible;
      continue;
    }
    ASSERT_EQ(st, QpStatus::kOptimal) << "problem " << k;
    EXPECT_LE((x.x.head(p.n) - ref).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + ref.lpNorm<Eigen::Infinity>()))
        << "problem " << k;
    EXPECT_LE(test::kktResiduals(p, x).max(), 1e-10) << "problem " << k;
    ++checked;
  }
  EXPECT_GT(checked, 1500);
  EXPECT_GT(infeasible, 100);  // the infeasible branch is exercised
}

TEST(QpOracle, HockSchittkowski21) {
  // min 0.01 x1^2 + x2^2 - 100  s.t. 10 x1 - x2 >= 10, 2 <= x1 <= 50, -50 <= x2 <= 50.
  // x* = (2, 0), f* = -99.96.
  P p;
  ASSERT_TRUE(p.resize(2, 1));
  p.H(0, 0) = 0.02;
  p.H(1, 1) = 2.0;
  p.A.row(0).head(2) << 10.0, -1.0;
  p.lbA[0] = 10.0;
  p.lb.head(2) << 2.0, -50.0;
  p.ub.head(2) << 50.0, 50.0;
  S s;
  X x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], 2.0, 1e-12);
  EXPECT_NEAR(x.x[1], 0.0, 1e-12);
  EXPECT_NEAR(x.objective - 100.0, -99.96, 1e-12);
}

TEST(QpOracle, HockSchittkowski35) {
  // min 9 - 8x1 - 6x2 - 4x3 + 2x1^2 + 2x2^2 + x3^2 + 2x1x2 + 2x1x3
  // s.t. x1 + x2 + 2x3 <= 3, x >= 0.  x* = (4/3, 7/9, 4/9), f* = 1/9.
  P p;
  ASSERT_TRUE(p.resize(3, 1));
  p.H.topLeftCorner(3, 3) << 4, 2, 2, 2, 4, 0, 2, 0, 2;
  p.g.head(3) << -8, -6, -4;
  p.A.row(0).head(3) << 1, 1, 2;
  p.ubA[0] = 3.0;
  p.lb.head(3).setZero();
  S s;
  X x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(x.x[1], 7.0 / 9.0, 1e-12);
  EXPECT_NEAR(x.x[2], 4.0 / 9.0, 1e-12);
  EXPECT_NEAR(x.objective + 9.0, 1.0 / 9.0, 1e-12);
}

TEST(QpOracle, HockSchittkowski76) {
  // min x1^2 + 0.5x2^2 + x3^2 + 0.5x4^2 - x1x3 + x3x4 - x1 - 3x2 + x3 - x4
  // s.t. x1 + 2x2 + x3 + x4 <= 5, 3x1 + x2 + 2x3 - x4 <= 4, x2 + 4x3 >= 1.5, x >= 0.
  // x* = (3/11, 23/11, 0, 6/11) = (0.2727273, 2.090909, 0, 0.5454545), f* = -103/22 = -4.681818.
  P p;
  ASSERT_TRUE(p.resize(4, 3));
  p.H.topLeftCorner(4, 4) << 2, 0, -1, 0, 0, 1, 0, 0, -1, 0, 2, 1, 0, 0, 1, 1;
  p.g.head(4) << -1, -3, 1, -1;
  p.A.topLeftCorner(3, 4) << 1, 2, 1, 1, 3, 1, 2, -1, 0, 1, 4, 0;
  p.ubA.head(2) << 5.0, 4.0;
  p.lbA[2] = 1.5;
  p.lb.head(4).setZero();
  S s;
  X x;
  ASSERT_EQ(s.solve(p, x), QpStatus::kOptimal);
  const Eigen::Vector4d ref(3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0);
  EXPECT_LE((x.x.head(4) - ref).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_NEAR(x.objective, -103.0 / 22.0, 1e-12);
  EXPECT_NEAR(x.objective, -4.681818181, 1e-9);
  EXPECT_LE(test::kktResiduals(p, x).max(), 1e-14);
}

}  // namespace
}  // namespace ramo
