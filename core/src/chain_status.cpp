// Names of the chain status codes.
#include "ramo/core/chain_status.hpp"

namespace ramo {

const char* toString(ChainStatus s) {
  switch (s) {
    case ChainStatus::kOk: return "ok";
    case ChainStatus::kJointCountMismatch: return "the chain's movable joint count differs from the compiled joint count";
    case ChainStatus::kBadAxis: return "a joint axis is zero or not finite";
    case ChainStatus::kBadLimits: return "a joint has lower > upper, a non-positive velocity limit or a non-finite limit";
  }
  return "unknown chain status";
}

}  // namespace ramo
