#pragma once
/// Result of the QP solver, in a header of its own (no includes) so any file can name a
/// status without parsing the solver's Eigen types.

namespace ramo::qp {

/// Result of `QpSolver::solve`. Non-negative values leave a usable `x` in the solution.
enum class [[nodiscard]] QpStatus : int {
  kOptimal = 0,          ///< KKT point within the tolerances
  kIterationLimit = 1,   ///< cap reached: x = best iterate seen (least violation); see QpSolution::feasible
  kInfeasible = -1,      ///< the constraints contradict each other (dual unbounded certificate, or lb > ub)
  kNotConvex = -2,       ///< H not (numerically) positive definite, or a numerical breakdown
  kInvalidProblem = -3,  ///< n, m outside the capacity, or non-finite data
};

/// "optimal", "iteration_limit", "infeasible", "not_convex", "invalid_problem".
[[nodiscard]] const char* toString(QpStatus s);
/// True when the status leaves a usable iterate (optimal or iteration limit).
[[nodiscard]] constexpr bool usable(QpStatus s) { return static_cast<int>(s) >= 0; }

}  // namespace ramo::qp
