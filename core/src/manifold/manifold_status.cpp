// Names of the manifold status codes.
#include "ramo/core/manifold/manifold_status.hpp"

namespace ramo::manifold {

const char* toString(ManifoldStatus s) {
  switch (s) {
    case ManifoldStatus::kOk: return "ok";
    case ManifoldStatus::kSingularSurface: return "singular surface point (|g_u x g_v| = 0)";
    case ManifoldStatus::kDegenerateFrame: return "degenerate normal frame (x_0 blend vanished)";
    case ManifoldStatus::kNonFinite: return "non-finite input";
  }
  return "unknown";
}

}  // namespace ramo::manifold
