// Explicit instantiations of the controller's QP builder (qp_builder_impl.hpp).
#include "ramo/core/qp/qp_builder_impl.hpp"

namespace ramo::qp {

template class QpBuilder<40, 64>;
template class QpBuilder<64, 128>;

}  // namespace ramo::qp
