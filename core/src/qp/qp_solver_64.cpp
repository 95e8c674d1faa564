// Explicit instantiation of the QP solver (qp_solver_impl.hpp) for capacity <64, 128>
// (one capacity per translation unit keeps compile times and memory down).
#include "ramo/core/qp/qp_solver_impl.hpp"

namespace ramo::qp {

template class QpSolver<64, 128>;

}  // namespace ramo::qp
