#pragma once
/// Builder of the controller's QP: the eTaSL problem (11)-(13) of the paper.
///
/// Unknowns x = [qdot (nq) | chidot (nchi) | eps (one slack per soft inequality row)].
/// The objective built is
///
///     1/2 sum_soft-eq  w_i (a_i v - r_i)^2  +  1/2 sum_soft-ineq  w_k eps_k^2  +  1/2 mu |v|^2,
///
/// v = [qdot; chidot], so H = blockdiag(sum w_i a_i'a_i + mu I,  diag(w_k)) and
/// g = [-sum w_i r_i a_i'; 0]: positive definite for mu > 0, and the problem's structure
/// hint `dense = nq + nchi` lets the solver factor only the dense block.
///
/// Rows, each a coefficient row a over v (length nq + nchi) plus bounds [lower, upper]:
/// - soft equality (lower == upper = r): objective term only, no slack, no row in A
///   (eq. 12/13 with the slack eliminated);
/// - soft inequality: one row of A, `lower <= a v - eps_k <= upper`, weight w_k on eps_k^2.
///   Sign convention of eq. (12)/(13): `a v = rhs + eps`, so eps_k > 0 means a v exceeds
///   its upper bound by eps_k, eps_k < 0 means it is below its lower bound;
/// - hard (equality lower == upper, or inequality): one row of A, `lower <= a v <= upper`;
/// - simple bounds on v (joint / feature velocity limits): bounds of the QP (setBounds).
/// +-kInf means no bound; a row with no bound on either side is ignored.
///
/// Per cycle: begin() -> setBounds()/addRow() ... -> finish() -> QpSolver::solve().
/// Nothing here allocates (addRow copies the coefficients into an inline buffer, so any
/// Eigen expression may be passed); cost: O(nv) per constrained row, O(nv^2) per soft
/// equality row (a rank-1 update of the lower triangle), O(nv^2 + m * n_slack) in finish.

#include <cstdint>

#include "ramo/core/qp/qp.hpp"

namespace ramo::qp {

/// Result of a builder call; the row or bound is not added unless kOk.
enum class [[nodiscard]] BuildStatus : int {
  kOk = 0,
  kCapacityExceeded = -1,  ///< more rows than MMax, or nq + nchi + slacks > NMax
  kInvalidRow = -2,        ///< wrong length, non-finite coefficients, lower > upper, NaN, weight <= 0
  kNotStarted = -3,        ///< begin() not called (or failed)
};

/// Hard rows are constraints of the QP; soft rows are weighted in the objective.
enum class RowKind : std::uint8_t { kHard, kSoft };

template <int NMax, int MMax>
class QpBuilder {
 public:
  using Problem = QpProblem<NMax, MMax>;
  using RowVec = Eigen::Matrix<double, 1, NMax>;

  /// Starts a cycle into `p`: nq joint and nchi feature velocities, regularisation
  /// mu > 0 (1/s^2-consistent with the weights; eTaSL uses ~1e-4..1e-2). Clears p.
  BuildStatus begin(Problem& p, int nq, int nchi, double mu);

  /// Bounds on variable `var` of v (0 <= var < nq + nchi), e.g. joint velocity limits, rad/s.
  BuildStatus setBounds(int var, double lower, double upper);

  /// Adds a row (see the header comment). `coeffs` has nq + nchi entries (any Eigen
  /// expression; it is copied). `weight` is used for soft rows only. The row's index in A,
  /// if it gets one, is rows() before the call; a soft inequality's slack is variable
  /// nq + nchi + slacks() before the call.
  template <class Derived>
  BuildStatus addRow(const Eigen::MatrixBase<Derived>& coeffs, double lower, double upper, double weight,
                     RowKind kind) {
    if (p_ == nullptr) return BuildStatus::kNotStarted;
    if (coeffs.size() != nv_) return BuildStatus::kInvalidRow;
    for (Eigen::Index j = 0; j < nv_; ++j) row_[j] = coeffs.derived().coeff(j);
    return commitRow(lower, upper, weight, kind);
  }
  /// Shorthands of addRow.
  template <class Derived>
  BuildStatus addSoftEquality(const Eigen::MatrixBase<Derived>& a, double target, double weight) {
    return addRow(a, target, target, weight, RowKind::kSoft);
  }
  template <class Derived>
  BuildStatus addSoftInequality(const Eigen::MatrixBase<Derived>& a, double lower, double upper, double weight) {
    return addRow(a, lower, upper, weight, RowKind::kSoft);
  }
  template <class Derived>
  BuildStatus addHardEquality(const Eigen::MatrixBase<Derived>& a, double target) {
    return addRow(a, target, target, 1.0, RowKind::kHard);
  }
  template <class Derived>
  BuildStatus addHardInequality(const Eigen::MatrixBase<Derived>& a, double lower, double upper) {
    return addRow(a, lower, upper, 1.0, RowKind::kHard);
  }

  /// Completes the problem: n = nq + nchi + slacks, m = rows(), slack columns and
  /// weights, symmetric H, dense = nq + nchi. The problem is then ready for solve().
  BuildStatus finish();

  [[nodiscard]] int variables() const { return nv_; }  ///< nq + nchi
  [[nodiscard]] int slacks() const { return ns_; }     ///< soft inequality rows so far
  [[nodiscard]] int rows() const { return m_; }        ///< rows of A so far
  [[nodiscard]] int softEqualities() const { return n_soft_eq_; }
  /// Row of A holding soft inequality k (0 <= k < slacks()).
  [[nodiscard]] int slackRow(int k) const { return slack_row_[k]; }

 private:
  BuildStatus commitRow(double lower, double upper, double weight, RowKind kind);

  Problem* p_ = nullptr;
  RowVec row_;
  Eigen::Matrix<double, NMax, 1> slack_weight_;
  Eigen::Matrix<int, NMax, 1> slack_row_;
  int nv_ = 0, ns_ = 0, m_ = 0, n_soft_eq_ = 0;
  double mu_ = 0.0;
};

extern template class QpBuilder<40, 64>;
extern template class QpBuilder<64, 128>;

}  // namespace ramo::qp
