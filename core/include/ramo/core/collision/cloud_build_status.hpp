#pragma once
/// Result of CloudIndex::build(), in a header of its own (no includes).

namespace ramo::collision {

/// Result of CloudIndex::build(); negative values are errors.
enum class CloudBuildStatus : int {
  kOk = 0,
  kOverCapacity = -1,  ///< more finite points than Capacity: the index is left empty
  /// The perception side dropped the frame before any build (firmware's self-filter: no
  /// joint state or no object pose at the frame's stamp); the last published index stays.
  kDropped = -2,
};

[[nodiscard]] const char* toString(CloudBuildStatus s);

}  // namespace ramo::collision
