#pragma once
// QpSolver stage 3 of 4: the crash start of a cold solve, a guess of the active set from a
// few sweeps of Hildreth's dual coordinate descent. Part of qp_solver_impl.hpp.

#include "ramo/core/qp/qp_solver_active_set.hpp"

namespace ramo::qp {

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

}  // namespace ramo::qp
