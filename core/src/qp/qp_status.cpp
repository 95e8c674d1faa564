// Names of the QP status codes (the CLI prints them).
#include "ramo/core/qp/qp_status.hpp"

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

}  // namespace ramo::qp
