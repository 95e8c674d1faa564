#pragma once
// The scripted scene of a run at any instant: what the camera can see and the skin can
// touch (internal to ramo::sim).

#include <vector>

#include "ramo/sim/scenario.hpp"
#include "ramo/sim/scene.hpp"

namespace ramo::sim {

/// The scene at one instant: every solid that can be seen or touched.
struct SceneNow {
  std::vector<PlacedSolid> solids;  ///< static + visible moving + hand (hand last when present)
  bool hand_present = false;
  Vec3 hand = Vec3::Zero();
};

class World {
 public:
  World(const Scenario& s, const Pose& object0, const Shape& object_shape, const Pose& object_local)
      : s_(s), object0_(object0), object_shape_(object_shape), object_local_(object_local) {}

  [[nodiscard]] Pose object(double t) const { return objectPoseAt(object0_, s_.object_moves, t); }
  [[nodiscard]] PlacedSolid objectSolid(double t) const {
    return {object_shape_, object(t) * object_local_, s_.cloud.include_object, false};
  }

  void at(double t, SceneNow& out) const {
    out.solids.clear();
    for (const SceneSolid& so : s_.solids) out.solids.push_back({so.shape, so.pose, so.in_cloud, false});
    for (const MovingSolid& m : s_.obstacles) {
      if (!visibleAt(m, t)) continue;
      out.solids.push_back({m.shape, Pose{m.R, pathPosition(m.path, t)}, m.in_cloud, m.on_skin});
    }
    out.hand_present = false;
    // A hand that keeps off the arm depends on the arm: the run's loop places it.
    if (s_.hand && s_.hand->keep_off <= 0.0 && visibleAt(*s_.hand, t)) {
      out.hand = pathPosition(s_.hand->path, t);
      out.hand_present = true;
      out.solids.push_back({s_.hand->shape, Pose{Mat3::Identity(), out.hand}, s_.hand->in_cloud, true});
    }
  }

 private:
  const Scenario& s_;
  Pose object0_;
  Shape object_shape_;
  Pose object_local_;
};

}  // namespace ramo::sim
