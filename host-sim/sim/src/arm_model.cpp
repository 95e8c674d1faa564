#include "ramo/sim/arm_model.hpp"

#include <cmath>
#include <filesystem>
#include <limits>


namespace ramo::sim {

namespace fs = std::filesystem;

ArmModel loadArmModel(const std::string& urdf, const ChainDescription& chain) {
  ArmModel m;
  const fs::path path = fs::path(urdf).replace_extension(".capsules.yaml");
  if (!fs::exists(path)) return m;
  m.file = path.string();
  m.capsules = config::loadArmCapsules(m.file, chain);
  return m;
}

double capsuleDistance(const PlacedSolid& s, const Vec3& a, const Vec3& b, double r, double skip_above) {
  const double half = 0.5 * (b - a).norm();
  const auto f = [&](double t) { return signedDistance(s, a + t * (b - a)); };
  if (f(0.5) - half - r > skip_above) return std::numeric_limits<double>::infinity();
  // Golden-section search on [0, 1]: 40 steps shrink the bracket to 0.618^40 = 4e-9 of the
  // segment, far below a micrometre for any arm link.
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 40; ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2}) - r;
}

}  // namespace ramo::sim
