#include "ramo/core/controller/faults.hpp"

namespace ramo {

const char* toString(Fault f) {
  switch (f) {
    case Fault::kNone: return "none";
    case Fault::kNonFiniteInput: return "non-finite input";
    case Fault::kQpInfeasible: return "QP infeasible";
    case Fault::kQpIterationLimit: return "QP iteration limit";
    case Fault::kQpNumerical: return "QP numerical failure";
    case Fault::kObjectUnknown: return "object pose unknown or stale";
    case Fault::kSkinStale: return "skin cell stale or out of range";
    case Fault::kClearance: return "clearance below threshold";
    case Fault::kJointLimit: return "joint at position limit";
    case Fault::kStalled: return "approach stalled";
    case Fault::kNotStarted: return "controller not started";
    case Fault::kBadTask: return "non-finite goal or refused constraint row";
  }
  return "unknown fault";
}

}  // namespace ramo
