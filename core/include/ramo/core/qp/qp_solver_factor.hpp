#pragma once
// QpSolver stage 1 of 4: the vector kernels, the factorisation H = L L' and everything that
// works on J = L^-T Q: the triangular solves, applying Q and Q' through the op list of
// Householder reflections and Givens rotations (pushRotation/rotateJ, materializeJ when the
// list overflows), the blocked set-up of bound constraints (prepareBlocked ... blockedPrimal)
// and the step normals (computeNormal). Part of qp_solver_impl.hpp, which includes the four
// stages in order; no behaviour of its own.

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

}  // namespace ramo::qp
