// Names of the controller status codes; only the status header, not controller.hpp.
#include "ramo/core/controller/controller_status.hpp"

namespace ramo {

const char* toString(ControllerStatus s) {
  switch (s) {
    case ControllerStatus::kOk: return "ok";
    case ControllerStatus::kBadConfig:
      return "bad controller configuration (dt, gains, weights, profile, thresholds, accelerations, hulls or instance s)";
    case ControllerStatus::kBadSkinCell: return "a skin cell is on a body outside the chain or has a bad distance";
    case ControllerStatus::kNotConfigured: return "controller not configured";
    case ControllerStatus::kNonFiniteStart: return "start() got a non-finite joint position or object pose";
    case ControllerStatus::kBadGoal: return "start(): the goal pose on the manifold is not finite";
    case ControllerStatus::kSelfCollision:
      return "start(): two spheres of the arm that must keep apart overlap at the start posture (self-collision; "
             "a pair the robot's geometry keeps apart belongs in its sphere file's self_collision.ignore)";
  }
  return "unknown controller status";
}

}  // namespace ramo
