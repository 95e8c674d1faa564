#pragma once
/// Result of CloudIndex::build(), in a header of its own (no includes).

namespace ramo::collision {

/// Result of CloudIndex::build(); negative values are errors.
enum class CloudBuildStatus : int {
  kOk = 0,
  kOverCapacity = -1,  ///< more finite points than Capacity: the index is left empty
};

[[nodiscard]] const char* toString(CloudBuildStatus s);

}  // namespace ramo::collision
