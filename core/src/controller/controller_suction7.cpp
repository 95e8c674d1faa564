// Explicit instantiation of the controller for Suction7Dims (one deployment per translation
// unit keeps the heavy Eigen templates compiling in parallel).
#include "ramo/core/controller/controller_impl.hpp"

namespace ramo {
template class Controller<Suction7Dims>;
}  // namespace ramo
