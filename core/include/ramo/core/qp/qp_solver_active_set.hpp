#pragma once
// QpSolver stage 2 of 4: the working set. Constraint values (rhs, slack), adding and
// dropping an active constraint (the R update), solving on the current active set, and the
// choice of the next constraint (mostViolated) or multiplier (mostNegativeMultiplier).
// Part of qp_solver_impl.hpp.

#include "ramo/core/qp/qp_solver_factor.hpp"

namespace ramo::qp {

template <int NMax, int MMax>
double QpSolver<NMax, MMax>::rhs(const Problem& p, int c, int sign) const {
  if (c < n_) return sign > 0 ? p.lb[c] : -p.ub[c];
  return sign > 0 ? p.lbA[c - n_] : -p.ubA[c - n_];
}

template <int NMax, int MMax>
double QpSolver<NMax, MMax>::slack(const Problem& p, int c, int sign) const {
  const double v = c < n_ ? x_[c] : p.A.row(c - n_).head(n_).dot(x_.head(n_));
  return sign > 0 ? v - rhs(p, c, sign) : -v - rhs(p, c, sign);
}

template <int NMax, int MMax>
bool QpSolver<NMax, MMax>::addActive(int c, std::int8_t kind) {
  const int n = n_;
  const int q = q_;
  const int rest = n - q;
  double tau = 0.0;
  double beta = 0.0;
  if (!tailReflection(tau, beta)) return false;
  if (rest > 1) J_.block(0, q, n, rest).applyHouseholderOnTheRight(d_.segment(q + 1, rest - 1), tau, w_.data());
  if (beta < 0.0) {
    J_.col(q).head(n) = -J_.col(q).head(n);
    beta = -beta;
  }
  appendActive(c, kind, beta);
  return true;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::dropActive(int pos) {
  const int q = q_;
  state_[active_[pos]] = kInactive;
  for (int k = pos; k < q - 1; ++k) {
    R_.col(k).head(k + 2) = R_.col(k + 1).head(k + 2);
    active_[k] = active_[k + 1];
    u_[k] = u_[k + 1];
  }
  // R is now upper Hessenberg from column pos on; Givens rotations restore it and go to
  // the matching columns of J, explicit or as ops (J' N stays [R; 0]).
  for (int k = pos; k < q - 1; ++k) {
    // G zeroes R(k+1, k): rows (k, k+1) of R <- (c r_k - s r_k+1, s r_k + c r_k+1).
    const double a = R_(k, k);
    const double b = R_(k + 1, k);
    const double h = std::hypot(a, b);
    const double c = h > 0.0 ? a / h : 1.0;
    const double sn = h > 0.0 ? -b / h : 0.0;
    R_(k, k) = h;
    R_(k + 1, k) = 0.0;
    for (int j = k + 1; j < q - 1; ++j) {
      const double r0 = R_(k, j);
      const double r1 = R_(k + 1, j);
      R_(k, j) = c * r0 - sn * r1;
      R_(k + 1, j) = sn * r0 + c * r1;
    }
    pushRotation(k, c, sn);
  }
  --q_;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::solveActiveSet(const Problem& p) {
  // y = J^-1 x: y1 = R^-T b (active constraints hold), y2 = -J2' g (stationarity);
  // multipliers u = R^-1 (y1 + J1' g).
  const int n = n_;
  const int q = q_;
  w_.head(n).noalias() = J_.topLeftCorner(n, n).transpose() * p.g.head(n);
  for (int k = 0; k < q; ++k) {
    const int c = active_[k];
    const int s = state_[c] == kUpper ? -1 : 1;
    r_[k] = rhs(p, c, s);
  }
  if (q > 0) solveRt(r_);
  z_.head(q) = r_.head(q);
  z_.segment(q, n - q) = -w_.segment(q, n - q);
  x_.head(n).noalias() = J_.topLeftCorner(n, n) * z_.head(n);
  if (q > 0) {
    u_.head(q) = r_.head(q) + w_.head(q);
    solveR(u_);
  }
}

template <int NMax, int MMax>
int QpSolver<NMax, MMax>::mostViolated(const Problem& p, double& viol, int& sign) {
  const int n = n_;
  const int m = m_;
  const double tol = settings.feasibility_tol;
  int best = -1;
  double worst = 0.0;  // max scaled violation over all constraints (also inactive ones below tol)
  double best_v = 0.0;
  for (int j = 0; j < n; ++j) {
    const std::int8_t st = state_[j];
    const double xj = x_[j];
    double v = 0.0;
    int s = 0;
    if (xj < p.lb[j]) {
      v = p.lb[j] - xj;
      s = 1;
    } else if (xj > p.ub[j]) {
      v = xj - p.ub[j];
      s = -1;
    } else {
      continue;
    }
    const double scaled = v / (1.0 + std::abs(s > 0 ? p.lb[j] : p.ub[j]));
    if (scaled > worst) worst = scaled;
    if (st != kInactive) continue;
    if (scaled > tol && v > best_v) {
      best_v = v;
      best = j;
      sign = s;
    }
  }
  if (m > 0) {
    // A x over the dense columns, plus the slack entries (row_tail_, see solve).
    const int nd = nd_;
    ax_.head(m).noalias() = p.A.topLeftCorner(m, nd) * x_.head(nd);
    if (nd < n) {
      for (int i = 0; i < m; ++i) {
        const int t = row_tail_[i];
        if (t >= 0) {
          ax_[i] += p.A(i, t) * x_[t];
        } else if (t == -2) {
          ax_[i] += p.A.row(i).segment(nd, n - nd).dot(x_.segment(nd, n - nd));
        }
      }
    }
  }
  for (int i = 0; i < m; ++i) {
    const double rn = row_norm_[i];
    if (!(rn > 0.0)) continue;
    const double ai = ax_[i];
    double v = 0.0;
    int s = 0;
    if (ai < p.lbA[i]) {
      v = (p.lbA[i] - ai) / rn;
      s = 1;
    } else if (ai > p.ubA[i]) {
      v = (ai - p.ubA[i]) / rn;
      s = -1;
    } else {
      continue;
    }
    const double scaled = v / (1.0 + std::abs(s > 0 ? p.lbA[i] : p.ubA[i]) / rn);
    if (scaled > worst) worst = scaled;
    if (state_[n + i] != kInactive) continue;
    if (scaled > tol && v > best_v) {
      best_v = v;
      best = n + i;
      sign = s;
    }
  }
  viol = worst;
  return best;
}

template <int NMax, int MMax>
int QpSolver<NMax, MMax>::mostNegativeMultiplier() const {
  // Position of the most negative inequality multiplier in the working set; -1 if none.
  int worst = -1;
  double umin = 0.0;
  for (int k = 0; k < q_; ++k) {
    if (state_[active_[k]] == kEquality) continue;
    if (u_[k] < umin) {
      umin = u_[k];
      worst = k;
    }
  }
  return worst;
}

}  // namespace ramo::qp
