#include "ramo/core/collision/cloud_index.hpp"

namespace ramo::collision {

const char* toString(CloudBuildStatus s) {
  switch (s) {
    case CloudBuildStatus::kOk: return "ok";
    case CloudBuildStatus::kOverCapacity: return "more points than the index capacity";
  }
  return "unknown";
}

template class CloudIndex<131072>;

}  // namespace ramo::collision
