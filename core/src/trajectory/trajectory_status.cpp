// Names of the trajectory status codes.
#include "ramo/core/trajectory/trajectory_status.hpp"

namespace ramo::traj {

const char* toString(ModelStatus s) {
  switch (s) {
    case ModelStatus::kOk: return "ok";
    case ModelStatus::kSampleCountMismatch: return "the model has a different number of samples K than compiled";
    case ModelStatus::kLatentCountMismatch: return "the model has a different number of latent variables M than compiled";
    case ModelStatus::kBadSamples: return "samples are not strictly increasing from 0 to 1";
    case ModelStatus::kNotFinite: return "the model contains a NaN or Inf";
    case ModelStatus::kBadShape: return "mean is not K x 3 or basis is not 3K x M";
    case ModelStatus::kBadAuxDirection: return "d_aux is zero";
  }
  return "unknown model status";
}

const char* toString(DeformationStatus s) {
  switch (s) {
    case DeformationStatus::kOk: return "ok";
    case DeformationStatus::kBadWidth: return "a bump width is not a positive finite number";
    case DeformationStatus::kBadCentre: return "a bump centre is not finite";
  }
  return "unknown deformation status";
}

}  // namespace ramo::traj
