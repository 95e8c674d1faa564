#include "ramo/core/collision/cloud_index.hpp"

namespace ramo::collision {

template class CloudIndex<131072>;

}  // namespace ramo::collision
