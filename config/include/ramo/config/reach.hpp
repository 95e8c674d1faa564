#pragma once
/// Reachability of a task at load time (issue 19): every goal pose of the allowable manifold
/// must lie within the arm's outer workspace, a sphere about the first joint's origin whose
/// radius is an upper bound of the tool point's distance from it, from the URDF.
///
/// The bound: a revolute joint's origin lies on its axis, so it is fixed both in the body
/// before and in the body after the joint; the distance between two consecutive joint
/// origins (and from the last one to the tool point) therefore never changes, and the
/// triangle inequality bounds the tool point's distance by their sum. A prismatic joint
/// adds its largest travel. The check is necessary, not sufficient: a goal inside the sphere
/// may still be out of reach (inner workspace, limits), which the controller reports at run
/// time (stall monitor, "blocked"). It catches what a typo makes: a surface radius in mm
/// written as m, an object pose in the wrong frame or units.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "ramo/config/error.hpp"
#include "ramo/core/chain.hpp"
#include "ramo/core/manifold/manifold.hpp"

namespace ramo::config {

/// Upper bound of |tool point - origin of the first joint| over all joint positions.
template <int NJ>
[[nodiscard]] double maxToolReach(const Chain<NJ>& chain) {
  ChainData<NJ> data;
  const typename Chain<NJ>::VecJ zero = Chain<NJ>::VecJ::Zero();
  forwardKinematics(chain, data, zero);
  double reach = 0.0;
  for (int j = 0; j < NJ; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Vec3 next = j + 1 < NJ ? data.origin_world[k + 1] : data.tool.p;
    reach += (next - data.origin_world[k]).norm();
    const JointDescription& jd = chain.description.joints[k];
    if (jd.type == JointType::kPrismatic) {
      reach += std::max(std::abs(chain.lower[j]), std::abs(chain.upper[j]));
    }
  }
  return reach;
}

/// Samples the manifold's goal poses at `object` (the Halton samples of `ramo manifold`) and
/// throws ConfigError(file, line) naming the first one beyond maxToolReach(chain).
template <int NJ, int T>
void checkGoalReach(const Chain<NJ>& chain, const manifold::AllowableManifold<T>& m, const Pose& object,
                    const std::string& file, int line) {
  ChainData<NJ> data;
  const typename Chain<NJ>::VecJ zero = Chain<NJ>::VecJ::Zero();
  forwardKinematics(chain, data, zero);
  const Vec3 shoulder = data.origin_world[0];
  const double reach = maxToolReach(chain);
  typename manifold::AllowableManifold<T>::Chi chi;
  manifold::GoalPose<T> gp;
  constexpr int kSamples = 64;
  int tried = 0;
  for (std::uint64_t i = 0; i < 64000 && tried < kSamples; ++i) {
    if (!manifold::sampleChi(m, i, chi)) continue;
    ++tried;
    if (manifold::goalPose(m, object, chi, gp) != manifold::ManifoldStatus::kOk) continue;
    const double d = (gp.p - shoulder).norm();
    if (!(d <= reach)) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "object: a goal pose of the manifold, at (%.3f, %.3f, %.3f) m, lies %.3f m from the arm's first "
                    "joint; the arm reaches at most %.3f m (URDF %s with the tool offset): check the object pose "
                    "and the surface size (units: m)",
                    gp.p.x(), gp.p.y(), gp.p.z(), d, reach, chain.description.joints[0].name.c_str());
      throw ConfigError(file, line, text);
    }
  }
}

}  // namespace ramo::config
