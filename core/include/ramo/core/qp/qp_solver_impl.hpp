#pragma once
// Definitions of QpSolver<NMax, MMax>; include in exactly one .cpp per capacity and
// instantiate there (core/src/qp/qp_solver_<N>.cpp do <8,16>, <40,64>, <64,128>).
//
// Goldfarb & Idnani, "A numerically stable dual method for solving strictly convex
// quadratic programs", Math. Programming 27 (1983). Notation: constraint c with sign s
// reads n_c' x >= b_c (s = +1: a' x >= lower; s = -1: -a' x >= -upper); J = L^-T Q,
// J' N = [R; 0] for the active normals N; primal step z = J2 J2' n_p, dual step
// r = R^-1 J1' n_p.

#include <Eigen/Householder>
#include <Eigen/Jacobi>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "ramo/core/qp/qp.hpp"

namespace ramo::qp {

namespace detail {
// Two-wide vectors (GCC vector extension: SSE2 on x86-64, NEON on aarch64), loaded and
// stored unaligned. The kernels below are the solver's inner loops (the reflections of the
// op list, the crash's sweeps, the R solves); written out because at these lengths (10-40)
// Eigen's per-expression alignment set-up and GCC's loop versioning cost as much as the
// arithmetic. The summation order is fixed: the same inputs give the same bits.
using V2 = double __attribute__((vector_size(16)));
inline V2 load2(const double* p) {
  V2 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store2(double* p, V2 x) { std::memcpy(p, &x, sizeof x); }

// sum_{i in [from, to)} a_i b_i (two two-wide accumulators, then the scalar rest).
inline double dotTail(const double* a, const double* b, int from, int to) {
  V2 s0 = {0.0, 0.0};
  V2 s1 = {0.0, 0.0};
  int i = from;
  for (; i + 4 <= to; i += 4) {
    s0 += load2(a + i) * load2(b + i);
    s1 += load2(a + i + 2) * load2(b + i + 2);
  }
  if (i + 2 <= to) {
    s0 += load2(a + i) * load2(b + i);
    i += 2;
  }
  const V2 s = s0 + s1;
  double r = s[0] + s[1];
  if (i < to) r += a[i] * b[i];
  return r;
}

// y_i += alpha x_i for i in [from, to).
inline void axpyTail(double* y, double alpha, const double* x, int from, int to) {
  const V2 av = {alpha, alpha};
  int i = from;
  for (; i + 2 <= to; i += 2) store2(y + i, load2(y + i) + av * load2(x + i));
  if (i < to) y[i] += alpha * x[i];
}
}  // namespace detail

template <int NMax, int MMax>
bool QpSolver<NMax, MMax>::factor(const Problem& p) {
  const int n = n_;
  const int nd = nd_;
  // Right-looking Cholesky of the dense block, column-major, every inner operation a
  // contiguous axpy over the run-time size (lower triangle of H read).
  for (int j = 0; j < nd; ++j) L_.col(j).segment(j, nd - j) = p.H.col(j).segment(j, nd - j);
  for (int j = 0; j < nd; ++j) {
    const double djj = L_(j, j);
    const double hjj = p.H(j, j);
    if (!(djj > 1e-14 * std::abs(hjj)) || !std::isfinite(djj)) return false;
    const double ljj = std::sqrt(djj);
    L_(j, j) = ljj;
    const int rest = nd - j - 1;
    if (rest <= 0) continue;
    L_.col(j).segment(j + 1, rest) *= 1.0 / ljj;
    for (int k = j + 1; k < nd; ++k) {
      const double lkj = L_(k, j);
      if (lkj != 0.0) L_.col(k).segment(k, nd - k) -= lkj * L_.col(j).segment(k, nd - k);
    }
  }
  // Diagonal tail (the slack weights): L(j, j) = sqrt(H(j, j)).
  for (int j = nd; j < n; ++j) {
    const double hjj = p.H(j, j);
    if (!(hjj > 0.0) || !std::isfinite(hjj)) return false;
    L_(j, j) = std::sqrt(hjj);
  }
  return true;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::forwardSolve(VecN& y, int first) const {
  const int n = n_;
  const int nd = nd_;
  // Column-oriented (axpy) substitution as a plain loop: GCC vectorises it, and the
  // segments are too short for Eigen's per-expression alignment handling to pay off.
  double* __restrict yd = y.data();
  for (int j = first; j < nd; ++j) {
    const double* __restrict lc = L_.data() + static_cast<std::ptrdiff_t>(j) * NMax;
    const double yj = yd[j] / lc[j];
    yd[j] = yj;
    if (yj == 0.0) continue;
    for (int i = j + 1; i < nd; ++i) yd[i] -= yj * lc[i];
  }
  for (int j = nd > first ? nd : first; j < n; ++j) y[j] /= L_(j, j);
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::solveRt(VecN& y) const {
  // y(0:q) = R^-T y: row k of R' is column k of R (contiguous): a dot per entry.
  const int q = q_;
  double* __restrict yd = y.data();
  for (int k = 0; k < q; ++k) {
    const double* __restrict rc = R_.data() + static_cast<std::ptrdiff_t>(k) * NMax;
    yd[k] = (yd[k] - detail::dotTail(rc, yd, 0, k)) / rc[k];
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::solveR(VecN& y) const {
  // y(0:q) = R^-1 y: column-oriented back substitution (contiguous axpys).
  const int q = q_;
  double* __restrict yd = y.data();
  for (int k = q - 1; k >= 0; --k) {
    const double* __restrict rc = R_.data() + static_cast<std::ptrdiff_t>(k) * NMax;
    const double yk = yd[k] / rc[k];
    yd[k] = yk;
    if (yk == 0.0) continue;
    for (int i = 0; i < k; ++i) yd[i] -= yk * rc[i];
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::backSolve(VecN& y) const {
  const int n = n_;
  const int nd = nd_;
  for (int j = nd; j < n; ++j) y[j] /= L_(j, j);
  for (int j = nd - 1; j >= 0; --j) {
    double s = y[j];
    if (j + 1 < nd) s -= L_.col(j).segment(j + 1, nd - j - 1).dot(y.segment(j + 1, nd - j - 1));
    y[j] = s / L_(j, j);
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::applyQt(VecN& v) const {
  // t = Q' v with Q = Op_0 ... Op_{T-1}: each op transposed, in order. A reflection
  // H = I - tau w w' (w = [0 (k); 1; P_(k+1.., slot)]) is its own transpose; a rotation G
  // on coordinates (k, k+1) gives t_k' = c t_k - s t_k+1, t_k+1' = s t_k + c t_k+1.
  const int n = n_;
  double* __restrict vd = v.data();
  for (int o = 0; o < n_ops_; ++o) {
    const Op& op = ops_[static_cast<std::size_t>(o)];
    const int k = op.k;
    if (op.slot >= 0) {
      const double tau = op.a;
      if (tau != 0.0) {
        const double* __restrict wd = P_.data() + static_cast<std::ptrdiff_t>(op.slot) * NMax;
        const double ts = tau * (vd[k] + detail::dotTail(wd, vd, k + 1, n));
        vd[k] -= ts;
        detail::axpyTail(vd, -ts, wd, k + 1, n);
      }
      if (op.flip < 0) vd[k] = -vd[k];
    } else {
      const double c = op.a;
      const double sn = op.b;
      const double t0 = vd[k];
      const double t1 = vd[k + 1];
      vd[k] = c * t0 - sn * t1;
      vd[k + 1] = sn * t0 + c * t1;
    }
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::applyQ(VecN& v) const {
  // y = Q v: the ops in reverse order, not transposed (a flip before its reflection).
  const int n = n_;
  double* __restrict vd = v.data();
  for (int o = n_ops_ - 1; o >= 0; --o) {
    const Op& op = ops_[static_cast<std::size_t>(o)];
    const int k = op.k;
    if (op.slot >= 0) {
      if (op.flip < 0) vd[k] = -vd[k];
      const double tau = op.a;
      if (tau == 0.0) continue;
      const double* __restrict wd = P_.data() + static_cast<std::ptrdiff_t>(op.slot) * NMax;
        const double ts = tau * (vd[k] + detail::dotTail(wd, vd, k + 1, n));
      vd[k] -= ts;
      detail::axpyTail(vd, -ts, wd, k + 1, n);
    } else {
      const double c = op.a;
      const double sn = op.b;
      const double y0 = vd[k];
      const double y1 = vd[k + 1];
      vd[k] = c * y0 + sn * y1;
      vd[k + 1] = -sn * y0 + c * y1;
    }
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::rotateJ(int k, double c, double sn) {
  // J(:, k) <- c J(:, k) - s J(:, k+1), J(:, k+1) <- s J(:, k) + c J(:, k+1).
  const int n = n_;
  double* __restrict a = J_.data() + static_cast<std::ptrdiff_t>(k) * NMax;
  double* __restrict b = a + NMax;
  for (int i = 0; i < n; ++i) {
    const double ja = a[i];
    const double jb = b[i];
    a[i] = c * ja - sn * jb;
    b[i] = sn * ja + c * jb;
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::pushRotation(int k, double c, double sn) {
  // J <- J G on columns (k, k+1): J(:, k) <- c J(:, k) - s J(:, k+1), J(:, k+1) <- s J(:, k)
  // + c J(:, k+1). Explicit J: applied at once; implicit: appended to the op list (J is
  // formed first when the list is full).
  if (track_gw_) {
    // gw_ = J' g follows J (the set-up drops need only the multipliers).
    const double g0 = gw_[k];
    const double g1 = gw_[k + 1];
    gw_[k] = c * g0 - sn * g1;
    gw_[k + 1] = sn * g0 + c * g1;
  }
  if (defer_q_) return;  // the crash's set-up drops: Q is rebuilt afterwards (see solve)
  if (!j_ready_ && n_ops_ >= kOpMax) materializeJ();
  if (j_ready_) {
    rotateJ(k, c, sn);
    return;
  }
  Op& op = ops_[static_cast<std::size_t>(n_ops_++)];
  op.a = c;
  op.b = sn;
  op.k = static_cast<std::int16_t>(k);
  op.slot = -1;
  op.flip = 1;
  op_cost_ += 3.0;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::lnormal(const Problem& p, int c, int sign) {
  const int n = n_;
  const int nd = nd_;
  d_.head(n).setZero();
  int first = 0;
  if (c < n) {
    d_[c] = 1.0;
    first = c;
  } else {
    const int i = c - n;
    d_.head(nd) = p.A.row(i).head(nd).transpose();
    const int t = row_tail_[i];
    if (t >= 0) {
      d_[t] = p.A(i, t);
    } else if (t == -2) {
      d_.segment(nd, n - nd) = p.A.row(i).segment(nd, n - nd).transpose();
    }
  }
  forwardSolve(d_, first);
  if (sign < 0) d_.head(n) = -d_.head(n);
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::prepareBlocked() {
  // d_ = L^-1 n on entry; on exit d_ = J' n with J = L^-T Q (what computeNormal gives
  // once J is formed): the op list applied, transposed.
  d_norm_ = d_.head(n_).norm();
  applyQt(d_);
}

template <int NMax, int MMax>
bool QpSolver<NMax, MMax>::commitBlocked(int c, std::int8_t kind) {
  // d_ = J' n (prepareBlocked): a new reflection of the tail and a new column of R, as
  // addActive does to an explicit J (J' N = [R; 0] with J = L^-T Q). With the op list
  // full, J is formed and the add done on it (d_ is the same J' n either way).
  if (n_refl_ >= kReflMax || n_ops_ >= kOpMax) {
    materializeJ();
    return addActive(c, kind);
  }
  const int q = q_;
  const int rest = n_ - q;
  double tau = 0.0;
  double beta = 0.0;
  if (!tailReflection(tau, beta)) return false;
  const int slot = n_refl_++;
  if (rest > 1) P_.col(slot).segment(q + 1, rest - 1) = d_.segment(q + 1, rest - 1);
  Op& op = ops_[static_cast<std::size_t>(n_ops_++)];
  op.a = rest > 1 ? tau : 0.0;
  op.b = 0.0;
  op.k = static_cast<std::int16_t>(q);
  op.slot = static_cast<std::int16_t>(slot);
  op.flip = beta < 0.0 ? std::int8_t{-1} : std::int8_t{1};
  op_cost_ += 2.0 * rest;
  appendActive(c, kind, std::abs(beta));
  return true;
}

template <int NMax, int MMax>
bool QpSolver<NMax, MMax>::tailReflection(double& tau, double& beta) {
  // The Householder reflection that zeroes d_(q+1 ..): false when the new column depends
  // on the active ones. The essential part stays in d_(q+1 ..), beta is the new R(q, q)
  // up to its sign. Shared by the explicit-J add and the blocked (J-free) add.
  const int q = q_;
  const int rest = n_ - q;
  if (rest <= 0) return false;
  const double d2 = d_.segment(q, rest).norm();
  if (!(d2 > settings.dependence_tol * d_norm_)) return false;
  tau = 0.0;
  if (rest > 1) {
    d_.segment(q, rest).makeHouseholderInPlace(tau, beta);
  } else {
    beta = d_[q];
  }
  return true;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::appendActive(int c, std::int8_t kind, double r_qq) {
  const int q = q_;
  R_.col(q).head(q) = d_.head(q);
  R_(q, q) = r_qq;
  active_[q] = c;
  state_[c] = kind;
  ++q_;
}

template <int NMax, int MMax>
bool QpSolver<NMax, MMax>::addBlocked(int c, std::int8_t kind) {
  // Left-looking Householder QR of L^-1 N, one column at a time: the column d_ = L^-1 n_c
  // gets the q stored reflections, then its own (J' N = [R; 0] with J = L^-T Q, as the
  // one-at-a-time update of J would give, without touching J).
  if (n_ - q_ <= 0) return false;
  prepareBlocked();
  return commitBlocked(c, kind);
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::primalBlocked() {
  // z_ = J2 J2' n = L^-T Q [0; d2] (d_ = J' n from prepareBlocked).
  const int n = n_;
  const int q = q_;
  z_.head(q).setZero();
  z_.segment(q, n - q) = d_.segment(q, n - q);
  applyQ(z_);
  backSolve(z_);
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::solveBlocked(const Problem& p) {
  // solveActiveSet with J = L^-T Q applied as products (the op list): gw_ = J' g, then
  // the multipliers and the point.
  gw_.head(n_) = p.g.head(n_);
  forwardSolve(gw_, 0);
  applyQt(gw_);
  blockedMultipliers(p);
  blockedPrimal();
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::blockedMultipliers(const Problem& p) {
  // r = R^-T b (the active constraints hold), u = R^-1 (r + J1' g), from gw_ = J' g.
  const int q = q_;
  for (int k = 0; k < q; ++k) {
    const int c = active_[k];
    const int s = state_[c] == kUpper ? -1 : 1;
    r_[k] = rhs(p, c, s);
  }
  if (q > 0) {
    solveRt(r_);
    u_.head(q) = r_.head(q) + gw_.head(q);
    solveR(u_);
  }
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::blockedPrimal() {
  // x = J [r; -J2' g] = L^-T Q [r; -gw_2] (r from blockedMultipliers).
  const int n = n_;
  const int q = q_;
  x_.head(q) = r_.head(q);
  x_.segment(q, n - q) = -gw_.segment(q, n - q);
  applyQ(x_);
  backSolve(x_);
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::materializeJ() {
  const int n = n_;
  const int nd = nd_;
  // J0 = L^-T: upper triangular, column k by back substitution from row k.
  J_.topLeftCorner(n, n).setZero();
  for (int k = 0; k < nd; ++k) {
    auto col = J_.col(k);
    col[k] = 1.0 / L_(k, k);
    for (int j = k - 1; j >= 0; --j) {
      const int len = k - j;
      col[j] = -L_.col(j).segment(j + 1, len).dot(col.segment(j + 1, len)) / L_(j, j);
    }
  }
  for (int k = nd; k < n; ++k) J_(k, k) = 1.0 / L_(k, k);
  // J = J0 Op_0 ... Op_{T-1} (only J: a recorded rotation has been applied to gw_ already).
  for (int o = 0; o < n_ops_; ++o) {
    const Op& op = ops_[static_cast<std::size_t>(o)];
    const int k = op.k;
    if (op.slot < 0) {
      rotateJ(k, op.a, op.b);
      continue;
    }
    const int rest = n - k;
    if (op.a != 0.0 && rest > 1)
      J_.block(0, k, n, rest).applyHouseholderOnTheRight(P_.col(op.slot).segment(k + 1, rest - 1), op.a, w_.data());
    if (op.flip < 0) J_.col(k).head(n) = -J_.col(k).head(n);
  }
  j_ready_ = true;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::maybeMaterializeJ() {
  // Applying the op list to a vector costs op_cost_ multiply-adds, a product with the
  // explicit J about n * n: past that (the list grows with every add and drop), form J.
  if (!j_ready_ && op_cost_ > kOpCostFactor * n_ * n_) materializeJ();
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::computeNormal(const Problem& p, int c, int sign) {
  const int n = n_;
  const int nd = nd_;
  if (c < n) {
    d_.head(n) = J_.row(c).head(n).transpose();
  } else {
    // J' a over the dense columns of the row, plus its slack entry (if any).
    const int i = c - n;
    d_.head(n).noalias() = J_.topLeftCorner(nd, n).transpose() * p.A.row(i).head(nd).transpose();
    const int t = row_tail_[i];
    if (t >= 0) {
      d_.head(n) += p.A(i, t) * J_.row(t).head(n).transpose();
    } else if (t == -2) {
      d_.head(n).noalias() += J_.block(nd, 0, n - nd, n).transpose() * p.A.row(i).segment(nd, n - nd).transpose();
    }
  }
  if (sign < 0) d_.head(n) = -d_.head(n);
}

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

template <int NMax, int MMax>
int QpSolver<NMax, MMax>::crash(const Problem& p) {
  // Cold-start guess of the active set: a few sweeps of Hildreth's dual coordinate descent
  // (min over lam of the dual of the QP, one multiplier at a time, clipped to its sign) in
  // whitened coordinates v = L' x, where n_c' x = d_c' v with d_c = L^-1 n_c and a change
  // of lam_c moves v by that change times d_c. The constraints with a non-zero multiplier
  // are then added as one left-looking blocked QR (addBlocked; dependent ones skipped).
  // Nothing here decides the answer: solve() continues as after a warm set-up (wrong-signed
  // multipliers dropped one at a time, then the exact dual iteration).
  const int n = n_;
  const int m = m_;
  const int nd = nd_;
  const int nc = n + m;
  // dr_ = L^-1 [I, A'] by row-oriented forward substitution (contiguous rows of length nc).
  // The bound columns L^-1 e_c are zero above row c (and below nd for c < nd, since L is
  // block diagonal), so row j updates only the bound columns c <= j and the row columns.
  dr_.topLeftCorner(n, nc).setZero();
  for (int j = 0; j < n; ++j) dr_(j, j) = 1.0;
  if (m > 0) dr_.block(0, n, n, m) = p.A.topLeftCorner(m, n).transpose();
  for (int j = 0; j < nd; ++j) {
    double* __restrict rj = dr_.data() + static_cast<std::ptrdiff_t>(j) * kCMax;
    const double inv = 1.0 / L_(j, j);
    for (int c = 0; c <= j; ++c) rj[c] *= inv;
    for (int i = j + 1; i < nd; ++i) {
      const double lij = L_(i, j);
      if (lij == 0.0) continue;
      double* __restrict ri = dr_.data() + static_cast<std::ptrdiff_t>(i) * kCMax;
      for (int c = 0; c <= j; ++c) ri[c] -= lij * rj[c];
    }
  }
  // The row columns: left-looking, a panel of W columns held in registers while row i
  // takes the contributions of rows 0 .. i-1 (a load per element and update instead of
  // a load and a store). Panels of 8, then 4, then single columns.
  const auto panel = [this, nd](auto width, int c0) {
    constexpr int kW = decltype(width)::value;
    constexpr std::size_t kWs = kW;
    for (int i = 0; i < nd; ++i) {
      double* __restrict ri = dr_.data() + static_cast<std::ptrdiff_t>(i) * kCMax + c0;
      double acc[kWs];
      for (int t = 0; t < kW; ++t) acc[t] = ri[t];
      for (int j = 0; j < i; ++j) {
        const double lij = L_(i, j);
        const double* __restrict rj = dr_.data() + static_cast<std::ptrdiff_t>(j) * kCMax + c0;
        for (int t = 0; t < kW; ++t) acc[t] -= lij * rj[t];
      }
      const double inv = 1.0 / L_(i, i);
      for (int t = 0; t < kW; ++t) ri[t] = acc[t] * inv;
    }
  };
  int c0 = n;
  for (; c0 + 8 <= nc; c0 += 8) panel(std::integral_constant<int, 8>{}, c0);
  for (; c0 + 4 <= nc; c0 += 4) panel(std::integral_constant<int, 4>{}, c0);
  for (; c0 < nc; ++c0) panel(std::integral_constant<int, 1>{}, c0);
  for (int j = nd; j < n; ++j) dr_.row(j).head(nc) *= 1.0 / L_(j, j);
  dc_.topLeftCorner(n, nc) = dr_.topLeftCorner(n, nc);
  for (int c = 0; c < nc; ++c) {
    lam_[c] = 0.0;
    const double lo = c < n ? p.lb[c] : p.lbA[c - n];
    const double hi = c < n ? p.ub[c] : p.ubA[c - n];
    const bool none = (lo == -kInf && hi == kInf) || (c >= n && !(row_norm_[c - n] > 0.0));
    dn2_[c] = none || state_[c] != kInactive ? 0.0 : dc_.col(c).head(n).squaredNorm();
    // Non-zero pattern of column c: [lo, hi) plus entry t (see above; rows: row_tail_).
    int lo_c = 0;
    int hi_c = nd;
    int t = -1;
    if (c < n) {
      lo_c = c;
      hi_c = c < nd ? nd : c + 1;
    } else if (row_tail_[c - n] == -2) {
      hi_c = n;
    } else {
      t = row_tail_[c - n];
    }
    cpat_(0, c) = lo_c;
    cpat_(1, c) = hi_c;
    cpat_(2, c) = t;
  }
  // Unconstrained minimum: L' x = -L^-1 g.
  v_.head(n) = p.g.head(n);
  forwardSolve(v_, 0);
  v_.head(n) = -v_.head(n);
  for (int sweep = 0; sweep < settings.crash_sweeps; ++sweep) {
    for (int c = 0; c < nc; ++c) {
      const double dn2 = dn2_[c];
      if (!(dn2 > 0.0)) continue;
      const double lo = c < n ? p.lb[c] : p.lbA[c - n];
      const double hi = c < n ? p.ub[c] : p.ubA[c - n];
      const int lo_c = cpat_(0, c);
      const int len = cpat_(1, c) - lo_c;
      const int t = cpat_(2, c);
      const double* dcc = dc_.data() + static_cast<std::ptrdiff_t>(c) * NMax;
      const double nx = detail::dotTail(dcc, v_.data(), lo_c, lo_c + len) + (t >= 0 ? dcc[t] * v_[t] : 0.0);
      const double l0 = lam_[c];
      // Minimiser of the dual along lam_c: the lower side pushes up (lam >= 0), the upper
      // side down (lam <= 0), zero when neither binds (infinite bounds give +-inf: not taken).
      double l1 = l0 + (lo - nx) / dn2;
      if (!(l1 > 0.0)) {
        l1 = l0 + (hi - nx) / dn2;
        if (!(l1 < 0.0)) l1 = 0.0;
      }
      if (l1 != l0) {
        const double dl = l1 - l0;
        double* __restrict vd = v_.data();
        for (int i = lo_c; i < lo_c + len; ++i) vd[i] += dl * dcc[i];
        if (t >= 0) vd[t] += dl * dcc[t];
        lam_[c] = l1;
      }
    }
  }
  if (!v_.head(n).allFinite()) return 0;
  // Each added constraint is an active-set change and counts against the iteration cap:
  // a guess larger than the cap is not used (plain Goldfarb-Idnani then).
  int cnt = 0;
  for (int c = 0; c < nc; ++c) cnt += lam_[c] != 0.0 && std::isfinite(lam_[c]) ? 1 : 0;
  if (cnt > settings.max_iterations) return 0;
  // Most confident first (largest |lam_c| |d_c|: the multiplier scaled to a unit normal),
  // so that the wrong-signed ones, dropped next, tend to sit at the end of R (a drop of
  // column k costs q - 1 - k rotations).
  int cnt2 = 0;
  for (int c = 0; c < nc; ++c) {
    const double lam = lam_[c];
    if (lam == 0.0 || !std::isfinite(lam)) continue;
    const double key = std::abs(lam) * std::sqrt(dn2_[c]);
    int k = cnt2++;
    while (k > 0 && order_key_[k - 1] < key) {
      order_[k] = order_[k - 1];
      order_key_[k] = order_key_[k - 1];
      --k;
    }
    order_[k] = c;
    order_key_[k] = key;
  }
  int guess = 0;
  for (int k = 0; k < cnt2; ++k) {
    const int c = order_[k];
    const double lam = lam_[c];
    if (lam > 0.0) {
      d_.head(n) = dc_.col(c).head(n);
    } else {
      d_.head(n) = -dc_.col(c).head(n);
    }
    if (addBlocked(c, lam > 0.0 ? kLower : kUpper)) ++guess;
  }
  return guess;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::finish(const Problem& p, Solution& sol, const VecN& x) {
  const int n = n_;
  const int m = m_;
  sol.x.head(n) = x.head(n);
  sol.z.head(n).setZero();
  sol.y.head(m).setZero();
  for (int k = 0; k < q_; ++k) {
    const int c = active_[k];
    const double lam = state_[c] == kUpper ? -u_[k] : u_[k];
    if (c < n) {
      sol.z[c] = lam;
    } else {
      sol.y[c - n] = lam;
    }
  }
  const int nd = nd_;
  w_.head(nd).noalias() = p.H.topLeftCorner(nd, nd).template selfadjointView<Eigen::Lower>() * x.head(nd);
  for (int j = nd; j < n; ++j) w_[j] = p.H(j, j) * x[j];
  sol.objective = 0.5 * x.head(n).dot(w_.head(n)) + p.g.head(n).dot(x.head(n));
  sol.active = q_;
}

template <int NMax, int MMax>
void QpSolver<NMax, MMax>::remember() {
  int k = 0;
  for (int a = 0; a < q_; ++a) {
    const int c = active_[a];
    const std::int8_t st = state_[c];
    if (st == kEquality) continue;  // equalities are always added anyway
    warm_id_[k] = c < n_ ? c : NMax + (c - n_);
    warm_sign_[k] = st;
    ++k;
  }
  warm_count_ = k;
}

template <int NMax, int MMax>
QpStatus QpSolver<NMax, MMax>::solve(const Problem& p, Solution& sol) {
  sol.iterations = 0;
  sol.active = 0;
  sol.warm_kept = 0;
  sol.crash_guess = 0;
  sol.explicit_j = false;
  sol.feasible = false;
  sol.max_violation = kInf;
  sol.objective = 0.0;
  if (p.n < 0 || p.n > NMax || p.m < 0 || p.m > MMax) return QpStatus::kInvalidProblem;
  n_ = p.n;
  m_ = p.m;
  const int n = n_;
  const int m = m_;
  sol.x.head(n).setZero();
  sol.z.head(n).setZero();
  sol.y.head(m).setZero();
  q_ = 0;
  const double tol = settings.feasibility_tol;

  // Data checks (NaN anywhere is invalid; a bound may be +-inf on the proper side only).
  // x * 0 is NaN exactly for non-finite x: one vectorised reduction per matrix.
  const auto finite = [](const auto& M) { return !std::isnan((M.array() * 0.0).sum()); };
  if (!finite(p.H.topLeftCorner(n, n)) || !finite(p.g.head(n))) return QpStatus::kInvalidProblem;
  if (m > 0 && !finite(p.A.topLeftCorner(m, n))) return QpStatus::kInvalidProblem;
  nd_ = (p.dense >= 0 && p.dense < n) ? p.dense : n;
  const int nd = nd_;
  bool contradictory = false;
  for (int j = 0; j < n; ++j) {
    const double lo = p.lb[j];
    const double hi = p.ub[j];
    if (std::isnan(lo) || std::isnan(hi) || lo == kInf || hi == -kInf) return QpStatus::kInvalidProblem;
    if (lo > hi + tol * (1.0 + std::abs(hi))) contradictory = true;
    state_[j] = kInactive;
  }
  for (int i = 0; i < m; ++i) {
    const double lo = p.lbA[i];
    const double hi = p.ubA[i];
    if (std::isnan(lo) || std::isnan(hi) || lo == kInf || hi == -kInf) return QpStatus::kInvalidProblem;
    const double rn = p.A.row(i).head(n).norm();
    row_norm_[i] = rn;
    if (lo > hi + tol * (rn + std::abs(hi))) contradictory = true;
    // An all-zero row reads lo <= 0 <= hi.
    if (!(rn > 0.0) && (lo > tol || hi < -tol)) contradictory = true;
    state_[n + i] = kInactive;
    // Structure of the row over the diagonal tail (the builder's slack columns): -1 none,
    // t >= nd the only non-zero there (a v - eps_k), -2 more than one.
    int tail = -1;
    for (int j = nd; j < n; ++j) {
      if (p.A(i, j) == 0.0) continue;
      tail = tail == -1 ? j : -2;
    }
    row_tail_[i] = tail;
  }
  if (contradictory) return QpStatus::kInfeasible;

  if (!factor(p)) return QpStatus::kNotConvex;
  j_ready_ = false;
  n_ops_ = 0;
  n_refl_ = 0;
  op_cost_ = 0.0;
  int iter = 0;

  // Set-up of the working set without J: the equalities (never dropped), then the
  // remembered active set, as a left-looking Householder QR of L^-1 N (addBlocked); x and
  // the multipliers from products with L and the reflections (solveBlocked). J = L^-T Q is
  // formed (materializeJ) only when a constraint has to be dropped (Givens rotations on J);
  // adds before that go through L and the reflections too (prepareBlocked, primalBlocked).
  bool skipped_equality = false;
  for (int c = 0; c < n + m; ++c) {
    const bool eq = c < n ? p.lb[c] >= p.ub[c] : (p.lbA[c - n] >= p.ubA[c - n] && row_norm_[c - n] > 0.0);
    if (!eq) continue;
    lnormal(p, c, 1);
    if (!addBlocked(c, kEquality)) skipped_equality = true;
  }
  if (skipped_equality) {
    // A dependent equality must already hold at the point fixed by the others.
    solveBlocked(p);
    for (int c = 0; c < n + m; ++c) {
      const bool eq = c < n ? p.lb[c] >= p.ub[c] : (p.lbA[c - n] >= p.ubA[c - n] && row_norm_[c - n] > 0.0);
      if (!eq || state_[c] != kInactive) continue;
      const double s = slack(p, c, 1);
      const double scale = c < n ? 1.0 + std::abs(p.lb[c]) : row_norm_[c - n] + std::abs(p.lbA[c - n]);
      if (std::abs(s) > 1e3 * tol * scale) return QpStatus::kInfeasible;
      state_[c] = kEquality;  // redundant: never looked at again
    }
  }
  const int n_eq_active = q_;

  const bool warm_used = settings.warm_start && warm_count_ > 0;
  if (warm_used) {
    for (int k = 0; k < warm_count_; ++k) {
      const int wid = warm_id_[k];
      const int c = wid < NMax ? (wid < n ? wid : -1) : (wid - NMax < m ? n + (wid - NMax) : -1);
      if (c < 0 || state_[c] != kInactive) continue;
      const int s = warm_sign_[k] == kUpper ? -1 : 1;
      if (!std::isfinite(rhs(p, c, s))) continue;
      if (c >= n && !(row_norm_[c - n] > 0.0)) continue;
      lnormal(p, c, s);
      (void)addBlocked(c, s > 0 ? kLower : kUpper);
    }
  } else if (settings.crash_sweeps > 0 && q_ == 0) {
    sol.crash_guess = crash(p);
    // The rebuild after the set-up drops relies on this: op k is the reflection of column k.
    assert(j_ready_ || (n_ops_ == q_ && n_refl_ == q_));
  }
  iter += sol.crash_guess;  // the crash's adds are active-set changes (the warm re-adds are not)
  // J' g and the multipliers of the working set; the point once the drops are done.
  gw_.head(n) = p.g.head(n);
  forwardSolve(gw_, 0);
  applyQt(gw_);
  blockedMultipliers(p);
  // Dual feasibility of the warm set: drop the most negative multiplier until u >= 0. The
  // drops' rotations also turn gw_ = J' g, so only the multipliers are recomputed per
  // drop (O(q^2)) and the point once at the end.
  track_gw_ = true;
  // After a crash the op list is not updated by these drops (R and gw_ are): Q is rebuilt
  // from the stored L^-1 n columns of the survivors afterwards, a shorter op list than
  // the guess's reflections plus every drop's rotations.
  defer_q_ = sol.crash_guess > 0 && !j_ready_;
  bool dropped = false;
  bool setup_capped = false;  // the cap was reached with wrong-signed multipliers left
  int untouched = q_;  // leading columns of R (and reflections) no drop has moved
  while (q_ > n_eq_active) {
    const int worst = mostNegativeMultiplier();
    if (worst < 0) break;
    if (iter >= settings.max_iterations) {
      setup_capped = true;  // a drop is an active-set change: the cap bounds these too
      break;
    }
    if (worst < untouched) untouched = worst;
    dropActive(worst);
    ++iter;
    dropped = true;
    blockedMultipliers(p);
  }
  track_gw_ = false;
  if (defer_q_ && dropped) {
    // Same columns, same order: the same R in exact arithmetic (its diagonal kept > 0),
    // so the multipliers stay >= 0; a column now found dependent is left out. The first
    // `untouched` columns kept their place and their reflections (op k = reflection of
    // column k: the crash's op list holds only those): only the rest is re-added.
    defer_q_ = false;
    const int keep = q_;
    for (int k = untouched; k < keep; ++k) {
      keep_id_[k] = active_[k];
      keep_kind_[k] = state_[active_[k]];
      state_[active_[k]] = kInactive;
    }
    q_ = untouched;
    n_ops_ = untouched;
    n_refl_ = untouched;
    op_cost_ = 0.0;
    for (int k = 0; k < untouched; ++k) op_cost_ += 2.0 * (n - k);
    for (int k = untouched; k < keep; ++k) {
      const int c = keep_id_[k];
      d_.head(n) = dc_.col(c).head(n);
      if (keep_kind_[k] == kUpper) d_.head(n) = -d_.head(n);
      (void)addBlocked(c, keep_kind_[k]);
    }
    solveBlocked(p);
    // Rounding could leave a tiny negative multiplier: the ordinary drops (rarely any).
    while (q_ > n_eq_active) {
      const int worst = mostNegativeMultiplier();
      if (worst < 0) break;
      if (iter >= settings.max_iterations) {
        setup_capped = true;
        break;
      }
      dropActive(worst);
      ++iter;
      if (j_ready_) {
        solveActiveSet(p);
      } else {
        solveBlocked(p);
      }
    }
  } else if (j_ready_) {
    solveActiveSet(p);
  } else {
    blockedPrimal();
  }
  defer_q_ = false;
  for (int k = 0; k < q_; ++k) {
    if (state_[active_[k]] != kEquality) ++sol.warm_kept;
  }

  double best_viol = kInf;
  best_x_.head(n) = x_.head(n);
  QpStatus status = QpStatus::kOptimal;
  for (;;) {
    // Step 1: the most violated constraint.
    double viol = 0.0;
    int sign = 0;
    const int cp = mostViolated(p, viol, sign);
    if (!std::isfinite(viol) || !x_.head(n).allFinite()) {
      status = QpStatus::kNotConvex;
      break;
    }
    if (viol <= best_viol) {  // ties: the later iterate (more constraints hold exactly)
      best_viol = viol;
      best_x_.head(n) = x_.head(n);
    }
    if (cp < 0) {
      // Optimal, unless the cap stopped the set-up drops with a negative multiplier left.
      if (setup_capped) status = QpStatus::kIterationLimit;
      break;
    }
    if (iter >= settings.max_iterations) {
      status = QpStatus::kIterationLimit;
      break;
    }
    const std::int8_t kind = sign > 0 ? kLower : kUpper;  // every equality is active or redundant
    double u_plus = 0.0;
    bool added = false;
    // Step 2: move towards the constraint, dropping blocking ones, until it holds.
    while (!added) {
      if (iter >= settings.max_iterations) {
        status = QpStatus::kIterationLimit;
        break;
      }
      ++iter;
      // Without J the products go through L and the op list.
      maybeMaterializeJ();
      if (j_ready_) {
        computeNormal(p, cp, sign);
        d_norm_ = d_.head(n).norm();
      } else {
        if (sol.crash_guess > 0) {
          // L^-1 n is stored for every constraint after a crash.
          d_.head(n) = dc_.col(cp).head(n);
          if (sign < 0) d_.head(n) = -d_.head(n);
        } else {
          lnormal(p, cp, sign);
        }
        prepareBlocked();
      }
      const int q = q_;
      const double d2sq = d_.segment(q, n - q).squaredNorm();
      const bool dependent = !(std::sqrt(d2sq) > settings.dependence_tol * d_norm_);
      if (!dependent) {
        if (j_ready_) {
          z_.head(n).noalias() = J_.block(0, q, n, n - q) * d_.segment(q, n - q);
        } else {
          primalBlocked();
        }
      }
      if (q > 0) {
        r_.head(q) = d_.head(q);
        solveR(r_);
      }
      // Partial step: largest dual step keeping inequality multipliers >= 0.
      double t1 = kInf;
      int blocking = -1;
      for (int k = 0; k < q; ++k) {
        if (state_[active_[k]] == kEquality) continue;
        if (r_[k] > settings.multiplier_tol) {
          const double t = u_[k] / r_[k];
          if (t < t1) {
            t1 = t;
            blocking = k;
          }
        }
      }
      const double s = slack(p, cp, sign);
      const double t2 = dependent ? kInf : -s / d2sq;
      const double t = t1 < t2 ? t1 : t2;
      if (t == kInf) {
        status = QpStatus::kInfeasible;
        break;
      }
      if (!std::isfinite(t)) {
        status = QpStatus::kNotConvex;
        break;
      }
      if (q > 0) u_.head(q) -= t * r_.head(q);
      u_plus += t;
      if (!dependent) x_.head(n) += t * z_.head(n);
      if (t2 <= t1) {
        u_[q] = u_plus;
        if (!(j_ready_ ? addActive(cp, kind) : commitBlocked(cp, kind))) {
          status = QpStatus::kNotConvex;
          break;
        }
        added = true;
      } else {
        u_[blocking] = 0.0;
        dropActive(blocking);
      }
    }
    if (!added) break;
  }

  sol.iterations = iter;
  sol.explicit_j = j_ready_;
  if (status == QpStatus::kOptimal) {
    finish(p, sol, x_);
    sol.feasible = true;
    sol.max_violation = best_viol;
    remember();
  } else if (status == QpStatus::kIterationLimit) {
    finish(p, sol, best_x_);
    sol.max_violation = best_viol;
    sol.feasible = best_viol <= tol;
    remember();
  } else {
    sol.x.head(n) = x_.head(n);
    warm_count_ = 0;
  }
  return status;
}

}  // namespace ramo::qp
