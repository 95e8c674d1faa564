// Explicit instantiations of the QP solver (qp_solver_impl.hpp) for the shipped capacities.
#include "ramo/core/qp/qp_solver_impl.hpp"

namespace ramo::qp {

const char* toString(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kNotConvex: return "not_convex";
    case QpStatus::kInvalidProblem: return "invalid_problem";
  }
  return "unknown";
}

template class QpSolver<8, 16>;
template class QpSolver<40, 64>;
template class QpSolver<64, 128>;

}  // namespace ramo::qp
