#pragma once
/// Results of the trajectory model's set-up calls, in a header of their own (no includes).

namespace ramo::traj {

/// Result of MotionModel::load().
enum class ModelStatus : int {
  kOk = 0,
  kSampleCountMismatch = -1,  ///< the data has a different K than the compiled model
  kLatentCountMismatch = -2,  ///< the data has a different M than the compiled model
  kBadSamples = -3,           ///< samples not strictly increasing, or not spanning [0, 1]
  kNotFinite = -4,            ///< a NaN or Inf in mean, basis, sigma2 or d_aux
  kBadShape = -5,             ///< mean is not K x 3 or basis not 3K x M
  kBadAuxDirection = -6,      ///< d_aux is (nearly) zero
};
[[nodiscard]] const char* toString(ModelStatus s);

/// Result of LocalDeformation::configure().
enum class DeformationStatus : int {
  kOk = 0,
  kBadWidth = -1,   ///< a width is not finite or not > 0
  kBadCentre = -2,  ///< a centre is not finite
};
[[nodiscard]] const char* toString(DeformationStatus s);

}  // namespace ramo::traj
