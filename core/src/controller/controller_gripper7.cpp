// Explicit instantiation of the controller for Gripper7Dims (one deployment per translation
// unit keeps the heavy Eigen templates compiling in parallel).
#include "ramo/core/controller/controller_impl.hpp"

namespace ramo {
template class Controller<Gripper7Dims>;
}  // namespace ramo
