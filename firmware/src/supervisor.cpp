#include "ramo/firmware/supervisor.hpp"

namespace ramo::firmware {

const char* toString(SupervisorState s) {
  switch (s) {
    case SupervisorState::kBoot: return "boot";
    case SupervisorState::kConfigure: return "configure";
    case SupervisorState::kEnable: return "enable";
    case SupervisorState::kReady: return "ready";
    case SupervisorState::kApproach: return "approach";
    case SupervisorState::kHold: return "hold";
    case SupervisorState::kDone: return "done";
    case SupervisorState::kSafeStop: return "safe_stop";
    case SupervisorState::kQuickStop: return "quick_stop";
    case SupervisorState::kStopped: return "stopped";
  }
  return "?";
}

const char* toString(HoldReason r) {
  switch (r) {
    case HoldReason::kNone: return "";
    case HoldReason::kPerceptionStale: return "perception stale";
    case HoldReason::kBlockedTool: return "blocked: obstacle at the tool";
    case HoldReason::kBlockedPath: return "blocked: obstacle on the path ahead";
    case HoldReason::kBlockedSkin: return "blocked: person near the skin";
    case HoldReason::kBlockedJointLimit: return "blocked: joint at its limit";
    case HoldReason::kNoProgress: return "blocked: no progress";
  }
  return "?";
}

const char* fwFaultText(std::uint32_t bit) {
  switch (bit) {
    case fw_fault::kDriveFault: return "drive fault";
    case fw_fault::kEmcy: return "EMCY";
    case fw_fault::kHeartbeat: return "heartbeat/PDO loss";
    case fw_fault::kBusOff: return "bus-off";
    case fw_fault::kPerceptionStale: return "stale perception";
    case fw_fault::kQpFallback: return "QP fallback";
    case fw_fault::kWatchdog: return "loop watchdog";
    case fw_fault::kSignal: return "stop signal";
    case fw_fault::kStartUp: return "drive start-up";
    case fw_fault::kTaskStart: return "task start refused";
    case fw_fault::kJointLimits: return "joint outside its limits at start-up";
    case fw_fault::kBlocked: return "approach blocked";
    default: return "?";
  }
}

}  // namespace ramo::firmware
