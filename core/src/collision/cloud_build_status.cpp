// Names of the cloud index build status codes.
#include "ramo/core/collision/cloud_build_status.hpp"

namespace ramo::collision {

const char* toString(CloudBuildStatus s) {
  switch (s) {
    case CloudBuildStatus::kOk: return "ok";
    case CloudBuildStatus::kOverCapacity: return "more points than the index capacity";
    case CloudBuildStatus::kDropped: return "dropped by the self-filter (no joint state or object pose at its stamp)";
  }
  return "unknown";
}

}  // namespace ramo::collision
