#pragma once
/// Dense, statically sized convex QP and its dual active-set (Goldfarb–Idnani) solver.
///
/// The solver under the controller: the eTaSL problem (11) of the paper, built by
/// `QpBuilder` (qp_builder.hpp). Every array has a compile-time capacity (NMax variables,
/// MMax general rows); the run-time sizes n <= NMax, m <= MMax. `QpSolver::solve` never
/// allocates, throws or blocks. See docs/qp.md for the algorithm and the measured figures.
///
/// Explicitly instantiated capacities (core/src/qp/qp_solver_*.cpp): <8, 16>, <40, 64>,
/// <64, 128>. Another capacity: include "ramo/core/qp/qp_solver_impl.hpp" in one .cpp and
/// instantiate `template class ramo::qp::QpSolver<N, M>;` there.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>

#include "ramo/core/qp/qp_status.hpp"

namespace ramo::qp {

/// A bound of +-kInf means "no bound".
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The problem, statically sized:
///
///     min_x  1/2 x' H x + g' x
///     s.t.   lb  <=  x  <= ub        (bounds, handled as bounds)
///            lbA <= A x <= ubA       (general rows, two-sided, kept as one row)
///
/// H symmetric positive definite; only its lower triangle is read. Equalities are rows or
/// bounds with lower == upper; +-kInf means no bound on that side. Only the leading
/// n x n / m x n blocks are read. Structure hint: when `dense` is in [0, n), H is
/// block diagonal `blockdiag(H[0:dense, 0:dense], diag(H[dense:n]))` (the controller's
/// joint/feature block plus diagonal slack weights) and only that block is factorised.
template <int NMax, int MMax>
struct QpProblem {
  static_assert(NMax >= 1 && MMax >= 1);
  static constexpr int kNMax = NMax;
  static constexpr int kMMax = MMax;
  using MatN = Eigen::Matrix<double, NMax, NMax>;
  using VecN = Eigen::Matrix<double, NMax, 1>;
  using MatA = Eigen::Matrix<double, MMax, NMax, (NMax > 1 ? Eigen::RowMajor : Eigen::ColMajor)>;
  using VecM = Eigen::Matrix<double, MMax, 1>;

  int n = 0;       ///< variables, 0 <= n <= NMax
  int m = 0;       ///< general rows, 0 <= m <= MMax
  int dense = -1;  ///< structure hint (see above); -1 = H fully dense
  MatN H;          ///< Hessian (lower triangle read)
  VecN g;          ///< linear term
  VecN lb, ub;     ///< variable bounds (+-kInf = none)
  MatA A;          ///< general rows, row-major
  VecM lbA, ubA;   ///< row bounds (+-kInf = none; lbA == ubA: equality)

  /// Sets the sizes and clears the used blocks: H = 0, g = 0, A = 0, all bounds +-kInf,
  /// dense = -1. Run-time sizes beyond the capacity are clamped (check the return value).
  bool resize(int n_, int m_) {
    const bool ok = n_ >= 0 && n_ <= NMax && m_ >= 0 && m_ <= MMax;
    n = n_ < 0 ? 0 : (n_ > NMax ? NMax : n_);
    m = m_ < 0 ? 0 : (m_ > MMax ? MMax : m_);
    dense = -1;
    H.topLeftCorner(n, n).setZero();
    g.head(n).setZero();
    lb.head(n).setConstant(-kInf);
    ub.head(n).setConstant(kInf);
    A.topLeftCorner(m, n).setZero();
    lbA.head(m).setConstant(-kInf);
    ubA.head(m).setConstant(kInf);
    return ok;
  }
};

/// Tolerances and limits of one solve. Defaults suit the controller's scaling (SI units).
struct QpSettings {
  int max_iterations = 200;         ///< hard cap on active-set changes per solve (adds + drops)
  double feasibility_tol = 1e-10;   ///< a constraint is violated when (b - n'x)/|n| > tol (1 + |b|/|n|)
  double dependence_tol = 1e-10;    ///< new normal linearly dependent when |part outside active span| <= tol |n|_H^-1
  double multiplier_tol = 1e-13;    ///< dual step components r_j <= tol are treated as zero (degeneracy guard)
  bool warm_start = true;           ///< try the previous solve's active set first
  /// Cold solves (no remembered active set, no equalities): sweeps of a dual coordinate
  /// descent (Hildreth) that guess the active set, which is then set up like a warm start
  /// (one blocked QR, wrong-signed multipliers dropped, the exact dual iteration from
  /// there). The guess changes the starting point, never the answer; its adds count as
  /// iterations, and a guess larger than max_iterations is not used. 0 = plain
  /// Goldfarb-Idnani from the unconstrained minimum.
  int crash_sweeps = 3;
};

/// Result of one solve. Multipliers satisfy H x + g = A' y + z, with y_i >= 0 at lbA,
/// y_i <= 0 at ubA, y_i free on equalities (same for z and the bounds); zero when inactive.
template <int NMax, int MMax>
struct QpSolution {
  Eigen::Matrix<double, NMax, 1> x;  ///< primal solution (or best iterate)
  Eigen::Matrix<double, NMax, 1> z;  ///< bound multipliers
  Eigen::Matrix<double, MMax, 1> y;  ///< row multipliers
  double objective = 0.0;            ///< 1/2 x'Hx + g'x at x
  int iterations = 0;                ///< active-set changes (adds + drops) in this solve
  int active = 0;                    ///< size of the final active set
  int warm_kept = 0;                 ///< constraints of the previous active set (or the crash guess) re-added and kept
  int crash_guess = 0;               ///< cold solves: size of the crash guess (0: no crash, see QpSettings)
  bool explicit_j = false;           ///< J = L^-T Q was formed explicitly in this solve (the op list grew past its cost or capacity)
  bool feasible = false;             ///< x satisfies bounds and rows within feasibility_tol
  double max_violation = 0.0;        ///< max scaled violation at x (see QpSettings)
};

/// Goldfarb–Idnani dual active-set solver with all storage inline (a few hundred KB for
/// <64, 128>: construct it once at start-up, not on a small stack).
///
/// solve(): Cholesky H = L L' once (only the dense block when `dense` is set), then adds
/// the most violated constraint each iteration, with a Householder reflection and a new
/// column of the triangular R when a constraint enters and Givens rotations of R when one
/// leaves (never refactorised). The orthogonal factor of J = L^-T Q is kept implicit, as
/// the ordered list of those reflections and rotations (applied to vectors with L), and
/// J is formed explicitly only when that list has grown more expensive to apply than a
/// dense J (or its fixed capacity is full). Warm start: the previous active set is
/// re-added first (dependent ones skipped), the equality-constrained point and its
/// multipliers are computed, constraints with negative multipliers are dropped one by one,
/// and the ordinary dual iteration continues from that dual-feasible point. Cold start:
/// the same from a crash guess of the active set (QpSettings::crash_sweeps).
template <int NMax, int MMax>
class QpSolver {
 public:
  using Problem = QpProblem<NMax, MMax>;
  using Solution = QpSolution<NMax, MMax>;
  static constexpr int kNMax = NMax;
  static constexpr int kMMax = MMax;

  QpSolver() = default;

  /// Solves `p` into `sol`. Uses (and then replaces) the remembered active set when
  /// settings.warm_start is set. Allocation-free.
  QpStatus solve(const Problem& p, Solution& sol);

  /// Forget the remembered active set (the next solve is cold).
  void resetWarmStart() { warm_count_ = 0; }
  /// Size of the remembered active set.
  [[nodiscard]] int warmStartSize() const { return warm_count_; }
  struct WarmStart {
    Eigen::Matrix<int, NMax, 1> id = Eigen::Matrix<int, NMax, 1>::Zero();
    Eigen::Matrix<std::int8_t, NMax, 1> sign = Eigen::Matrix<std::int8_t, NMax, 1>::Zero();
    int count = 0;
  };
  [[nodiscard]] WarmStart warmStart() const { return {warm_id_, warm_sign_, warm_count_}; }
  void setWarmStart(const WarmStart& w) { warm_id_ = w.id; warm_sign_ = w.sign; warm_count_ = w.count; }

  QpSettings settings;

 private:
  using MatN = Eigen::Matrix<double, NMax, NMax>;
  using VecN = Eigen::Matrix<double, NMax, 1>;
  using VecM = Eigen::Matrix<double, MMax, 1>;
  static constexpr int kCMax = NMax + MMax;

  enum : std::int8_t { kInactive = 0, kLower = 1, kUpper = -1, kEquality = 2 };

  bool factor(const Problem& p);                           // H = L L' (dense block + diagonal tail)
  void forwardSolve(VecN& y, int first) const;             // y = L^-1 y (y zero above `first`)
  void backSolve(VecN& y) const;                           // y = L^-T y
  void solveRt(VecN& y) const;                             // y(0:q) = R^-T y(0:q)
  void solveR(VecN& y) const;                              // y(0:q) = R^-1 y(0:q)
  // The implicit orthogonal factor: J = L^-T Op_0 Op_1 ... Op_{T-1} (see Op).
  struct Op {
    double a = 0.0;       // reflection: tau; rotation: c
    double b = 0.0;       // rotation: s
    std::int16_t k = 0;   // first coordinate touched (reflection: k..n-1; rotation: k, k+1)
    std::int16_t slot = -1;  // reflection: column of P_ holding w(k+1..n-1); -1: a rotation
    std::int8_t flip = 1;    // reflection: -1 negates coordinate k after it (R(k, k) > 0)
  };
  static constexpr int kReflMax = 2 * NMax;             // reflections kept implicit per solve
  static constexpr int kOpMax = kReflMax + 4 * NMax;    // reflections + rotations
  static constexpr double kOpCostFactor = 3.0;          // J formed when op_cost_ > this * n^2
  void applyQt(VecN& v) const;                             // v = Q' v (ops in order, transposed)
  void applyQ(VecN& v) const;                              // v = Q v (ops in reverse order)
  void pushRotation(int k, double c, double s);            // a drop's rotation: J <- J G
  void rotateJ(int k, double c, double s);                 // J <- J G on the explicit J
  void lnormal(const Problem& p, int c, int sign);         // d_ = L^-1 n_c (no J needed)
  bool addBlocked(int c, std::int8_t kind);                // QR column from d_; false if dependent
  void prepareBlocked();                                   // d_ = L^-1 n -> J' n (J not formed)
  bool commitBlocked(int c, std::int8_t kind);             // new reflection + R column from J' n
  bool tailReflection(double& tau, double& beta);          // reflection of d_'s tail; false if dependent
  void appendActive(int c, std::int8_t kind, double r_qq); // R column from d_, constraint c active
  void primalBlocked();                                    // z_ = J2 J2' n from d_ = J' n
  void solveBlocked(const Problem& p);                     // gw_, x_, u_ from L, the op list, R
  void blockedMultipliers(const Problem& p);               // r_, u_ from R and gw_ = J' g
  void blockedPrimal();                                    // x_ from r_ and gw_
  void materializeJ();                                     // J = L^-T Q (Q = the op list)
  void maybeMaterializeJ();                                // ... when the op list costs more than J
  void computeNormal(const Problem& p, int c, int sign);  // d_ = J' n_c
  [[nodiscard]] double slack(const Problem& p, int c, int sign) const;
  [[nodiscard]] double rhs(const Problem& p, int c, int sign) const;
  bool addActive(int c, std::int8_t kind);                 // uses d_; false if dependent
  void dropActive(int pos);
  void solveActiveSet(const Problem& p);                   // x_, u_ from J, R, active set
  [[nodiscard]] int mostViolated(const Problem& p, double& viol, int& sign);
  [[nodiscard]] int mostNegativeMultiplier() const;       // set-up drops: position, -1 if none
  int crash(const Problem& p);                             // cold-start guess as a blocked QR; its size
  void finish(const Problem& p, Solution& sol, const VecN& x);
  void remember();

  MatN L_, J_, R_;
  Eigen::Matrix<double, NMax, kReflMax> P_;  // reflection vectors of the op list (column = slot)
  std::array<Op, static_cast<std::size_t>(kOpMax)> ops_{};
  VecN x_, d_, z_, r_, u_, w_, best_x_, gw_;
  VecM ax_, row_norm_;
  Eigen::Matrix<int, MMax, 1> row_tail_;             // slack-column structure of row i (see solve)
  Eigen::Matrix<int, NMax, 1> active_;               // constraint ids (bound j -> j, row i -> n + i)
  Eigen::Matrix<std::int8_t, kCMax, 1> state_;     // kInactive / kLower / kUpper / kEquality
  Eigen::Matrix<int, NMax, 1> warm_id_;              // remembered: bound j -> j, row i -> NMax + i
  Eigen::Matrix<std::int8_t, NMax, 1> warm_sign_;
  Eigen::Matrix<int, NMax, 1> keep_id_;            // crash set-up: survivors of the drops
  Eigen::Matrix<std::int8_t, NMax, 1> keep_kind_;
  // Crash (cold start): L^-1 n_c of every constraint, first row-major (forward
  // substitution over all constraints at once), then one contiguous column per constraint.
  Eigen::Matrix<double, NMax, kCMax, (kCMax > 1 ? Eigen::RowMajor : Eigen::ColMajor)> dr_;
  Eigen::Matrix<double, NMax, kCMax> dc_;
  Eigen::Matrix<double, kCMax, 1> lam_, dn2_;  // crash multipliers, |L^-1 n_c|^2
  Eigen::Matrix<int, kCMax, 1> order_;          // crash: the guess, most confident first
  Eigen::Matrix<double, kCMax, 1> order_key_;
  Eigen::Matrix<int, 3, kCMax> cpat_;           // crash: non-zeros of column c: [lo, hi) and entry t
  VecN v_;                                      // crash point in whitened coordinates L' x
  int warm_count_ = 0;
  int n_ = 0, m_ = 0, q_ = 0, nd_ = 0;
  int n_ops_ = 0, n_refl_ = 0;  // op list length, reflections in it
  double op_cost_ = 0.0;        // multiply-adds to apply the op list to one vector
  bool track_gw_ = false;  // rotations of a drop also turn gw_ (set-up drops)
  bool defer_q_ = false;   // rotations of a drop leave Q alone (crash set-up; rebuilt after)
  bool j_ready_ = false;  // J_ holds L^-T Q for the current active set (the op list is then unused)
  double d_norm_ = 0.0;
};

extern template class QpSolver<8, 16>;
extern template class QpSolver<40, 64>;
extern template class QpSolver<64, 128>;

}  // namespace ramo::qp
