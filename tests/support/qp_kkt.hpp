#pragma once
// Test helpers for the QP solver: scaled KKT residuals of a solution and seeded random
// problems of the controller's structure.
#include <algorithm>
#include <cmath>
#include <random>

#include "ramo/core/qp/qp.hpp"

namespace ramo::test {

/// Scaled KKT residuals (all dimensionless; the property test asks each <= 1e-9).
struct KktResiduals {
  double stationarity = 0.0;     ///< |Hx + g - A'y - z|_inf / (1 + max of the terms' norms)
  double primal = 0.0;           ///< max violation / max(1, |bound|, |a|_inf |x|_inf)
  double dual = 0.0;             ///< wrong-signed multiplier on a side without a bound, / (1 + |y|_inf)
  double complementarity = 0.0;  ///< |y| |a'x - bound| scaled, on the side the sign of y selects
  [[nodiscard]] double max() const { return std::max({stationarity, primal, dual, complementarity}); }
};

template <int N, int M>
KktResiduals kktResiduals(const qp::QpProblem<N, M>& p, const qp::QpSolution<N, M>& s) {
  const int n = p.n;
  const int m = p.m;
  KktResiduals k;
  const Eigen::VectorXd x = s.x.head(n);
  const Eigen::MatrixXd H = p.H.topLeftCorner(n, n).template selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd A = p.A.topLeftCorner(m, n);
  const Eigen::VectorXd y = s.y.head(m);
  const Eigen::VectorXd z = s.z.head(n);
  const Eigen::VectorXd Hx = H * x;
  const Eigen::VectorXd Aty = A.transpose() * y;
  const Eigen::VectorXd res = Hx + p.g.head(n) - Aty - z;
  const double scale = 1.0 + std::max({Hx.lpNorm<Eigen::Infinity>(), p.g.head(n).template lpNorm<Eigen::Infinity>(),
                                       Aty.lpNorm<Eigen::Infinity>(), z.lpNorm<Eigen::Infinity>()});
  k.stationarity = res.lpNorm<Eigen::Infinity>() / scale;
  const double ymax = 1.0 + std::max(y.size() ? y.lpNorm<Eigen::Infinity>() : 0.0, z.lpNorm<Eigen::Infinity>());
  const double xmax = x.lpNorm<Eigen::Infinity>();
  auto side = [&](double v, double lo, double hi, double lam, double anorm) {
    const double sc = std::max({1.0, anorm * xmax, std::isfinite(lo) ? std::abs(lo) : 0.0, std::isfinite(hi) ? std::abs(hi) : 0.0});
    const double viol = std::max({0.0, lo - v, v - hi});
    k.primal = std::max(k.primal, viol / sc);
    if (lam > 0.0) {
      if (!std::isfinite(lo)) k.dual = std::max(k.dual, lam / ymax);
      else k.complementarity = std::max(k.complementarity, lam * std::abs(v - lo) / (ymax * sc));
    } else if (lam < 0.0) {
      if (!std::isfinite(hi)) k.dual = std::max(k.dual, -lam / ymax);
      else k.complementarity = std::max(k.complementarity, -lam * std::abs(hi - v) / (ymax * sc));
    }
  };
  for (int j = 0; j < n; ++j) side(x[j], p.lb[j], p.ub[j], z[j], 1.0);
  const Eigen::VectorXd ax = A * x;
  for (int i = 0; i < m; ++i) side(ax[i], p.lbA[i], p.ubA[i], y[i], A.row(i).lpNorm<Eigen::Infinity>());
  return k;
}

/// Options of a random controller-like problem (see randomControllerProblem).
struct RandomQpShape {
  int n_dense = 25;       ///< joint + feature velocities
  int n_slack = 15;       ///< soft inequality rows with a slack each
  int m_hard = 45;        ///< hard general rows over the dense block
  int n_eq = 4;           ///< of the hard rows, equalities
  int n_duplicate = 4;    ///< rows copied (same or scaled) from earlier rows
  int n_combination = 2;  ///< rows that are linear combinations of earlier rows
  double g_scale = 3.0;   ///< size of the pull of the objective out of the feasible set
};

/// A feasible problem of the controller's structure: H = blockdiag(J'WJ + mu I, diag(w)),
/// soft inequality rows [a, -e_slack], hard rows (one-sided, two-sided, equalities),
/// duplicated and dependent rows, joint velocity bounds. A point x0 satisfies everything.
template <int N, int M>
void randomControllerProblem(qp::QpProblem<N, M>& p, const RandomQpShape& s, std::mt19937_64& rng) {
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  const int nd_ = s.n_dense;
  const int n = s.n_dense + s.n_slack;
  const int m = s.n_slack + s.m_hard;
  (void)p.resize(n, m);
  p.dense = nd_;
  // Objective: soft equality rows w |Jx - r|^2 over the dense block + mu I.
  const int ne = nd_ / 2;
  Eigen::MatrixXd Js(ne, nd_);
  for (int i = 0; i < ne; ++i)
    for (int j = 0; j < nd_; ++j) Js(i, j) = nd(rng);
  Eigen::VectorXd w(ne), r(ne);
  for (int i = 0; i < ne; ++i) {
    w[i] = std::pow(10.0, 2.0 * ud(rng) - 1.0);
    r[i] = s.g_scale * nd(rng);
  }
  p.H.topLeftCorner(nd_, nd_) = Js.transpose() * w.asDiagonal() * Js;
  p.H.topLeftCorner(nd_, nd_).diagonal().array() += 1e-2;
  p.g.head(nd_) = -(Js.transpose() * (w.asDiagonal() * r));
  for (int k = 0; k < s.n_slack; ++k) p.H(nd_ + k, nd_ + k) = std::pow(10.0, 3.0 * ud(rng));
  // A feasible point.
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < nd_; ++j) x0[j] = 0.3 * nd(rng);
  for (int j = 0; j < nd_; ++j) {
    const double lo = x0[j] - 0.2 - ud(rng), hi = x0[j] + 0.2 + ud(rng);
    const double c = ud(rng);
    if (c < 0.8) { p.lb[j] = lo; p.ub[j] = hi; }
    else if (c < 0.9) p.lb[j] = lo;
  }
  auto setRow = [&](int i, const Eigen::RowVectorXd& a) { p.A.row(i).head(n) = a; };
  int i = 0;
  for (int k = 0; k < s.n_slack; ++k, ++i) {
    Eigen::RowVectorXd a = Eigen::RowVectorXd::Zero(n);
    for (int j = 0; j < nd_; ++j) a[j] = nd(rng);
    a[nd_ + k] = -1.0;
    setRow(i, a);
    const double v = a.dot(x0);
    const double c = ud(rng);
    if (c < 0.5) p.lbA[i] = v - 0.5 * ud(rng);
    else if (c < 0.8) p.ubA[i] = v + 0.5 * ud(rng);
    else { p.lbA[i] = v - 0.5 * ud(rng); p.ubA[i] = v + 0.5 * ud(rng); }
  }
  const int first_hard = i;
  const int plain = s.m_hard - s.n_duplicate - s.n_combination;
  for (int k = 0; k < plain; ++k, ++i) {
    Eigen::RowVectorXd a = Eigen::RowVectorXd::Zero(n);
    for (int j = 0; j < nd_; ++j) a[j] = ud(rng) < 0.6 ? nd(rng) : 0.0;
    a[static_cast<Eigen::Index>(rng() % static_cast<unsigned>(nd_))] += 1.0;
    setRow(i, a);
    const double v = a.dot(x0);
    if (k < s.n_eq) { p.lbA[i] = v; p.ubA[i] = v; continue; }
    const double c = ud(rng);
    if (c < 0.4) p.lbA[i] = v - 0.3 * ud(rng);
    else if (c < 0.7) p.ubA[i] = v + 0.3 * ud(rng);
    else { p.lbA[i] = v - 0.3 * ud(rng); p.ubA[i] = v + 0.3 * ud(rng); }
  }
  const int made = i;
  for (int k = 0; k < s.n_duplicate; ++k, ++i) {
    const int src = first_hard + static_cast<int>(rng() % static_cast<unsigned>(made - first_hard));
    const double f = (k % 2 == 0) ? 1.0 : 0.5 + 2.0 * ud(rng);
    p.A.row(i) = f * p.A.row(src);
    p.lbA[i] = f * p.lbA[src];
    p.ubA[i] = f * p.ubA[src];
  }
  for (int k = 0; k < s.n_combination; ++k, ++i) {
    const int a1 = first_hard + static_cast<int>(rng() % static_cast<unsigned>(made - first_hard));
    const int a2 = first_hard + static_cast<int>(rng() % static_cast<unsigned>(made - first_hard));
    p.A.row(i) = p.A.row(a1) + p.A.row(a2);
    const double v = p.A.row(i).head(n).dot(x0);
    p.lbA[i] = v - 0.1 * ud(rng);  // weakly redundant: often active together with its parents
  }
}

}  // namespace ramo::test
