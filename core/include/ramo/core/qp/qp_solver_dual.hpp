#pragma once
// QpSolver stage 4 of 4: the dual iteration (Goldfarb-Idnani) in solve(): warm or crash
// set-up, then add the most violated constraint with the primal/dual step, dropping the
// blocking one, until feasible or at the cap; finish() (multipliers, objective) and
// remember() (the warm start of the next solve). solve() is ~310 lines kept as one function:
// splitting its loop would move the exact order of the floating-point work the replay
// goldens pin. Part of qp_solver_impl.hpp.

#include "ramo/core/qp/qp_solver_crash.hpp"

namespace ramo::qp {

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
