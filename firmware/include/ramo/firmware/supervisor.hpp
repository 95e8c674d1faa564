#pragma once
/// States and fault reasons of the firmware supervisor (docs/firmware.md).

#include <cstdint>

namespace ramo::firmware {

enum class SupervisorState : std::uint8_t {
  kBoot,       ///< nothing sent yet; the next cycle starts every drive
  kConfigure,  ///< NMT reset, boot-up, SDO configuration, NMT start (Cia402Drive phases)
  kEnable,     ///< CiA 402 enable sequence 0x06 -> 0x07 -> 0x0F
  kReady,      ///< every drive Operation enabled, holding; waiting for perception to start the task
  kApproach,   ///< the RAMo task: Controller::start, then Controller::step every cycle
  kHold,       ///< the approach held: perception stale (the controller's stop) or blocked (still stepping); HoldReason says which
  kDone,       ///< goal reached: holding the last target
  kSafeStop,   ///< decelerating every joint to standstill within its limits
  kQuickStop,  ///< standstill reached: CiA 402 quick stop for a few cycles
  kStopped,    ///< drives disabled; terminal
};
[[nodiscard]] const char* toString(SupervisorState s);

/// Why the supervisor is (or last was) in Hold.
enum class HoldReason : std::uint8_t {
  kNone,             ///< never held
  kPerceptionStale,  ///< no fresh object pose: the controller's hold (standing still)
  kCloudStale,       ///< no fresh point cloud (or none yet): the same hold
  kBlockedTool,      ///< no progress, an obstacle at the tool hull's threshold
  kBlockedLink,      ///< no progress, an obstacle at a link hull sphere's threshold (issue 18)
  kBlockedSelf,      ///< no progress, two of the arm's spheres at the self-collision threshold
  kBlockedPath,      ///< no progress, an obstacle on the path ahead (trajectory hull)
  kBlockedSkin,      ///< no progress, a person near a skin cell
  kBlockedJointLimit,///< no progress, a joint at its limit
  kBlockedSingularity,///< no progress, the arm near a singularity (sigma_min in the damping zone)
  kNoProgress,       ///< no progress and none of the above near (e.g. the goal out of reach)
};
[[nodiscard]] const char* toString(HoldReason r);
/// The holds for stale perception (the controller stands still), as against the blocked ones.
[[nodiscard]] constexpr bool isStale(HoldReason r) {
  return r == HoldReason::kPerceptionStale || r == HoldReason::kCloudStale;
}

/// Why the supervisor went to safe stop (bit set, several may be set).
namespace fw_fault {
constexpr std::uint32_t kDriveFault = 1u << 0;        ///< statusword Fault / fault reaction, following error
constexpr std::uint32_t kEmcy = 1u << 1;              ///< an EMCY with a non-zero error code
constexpr std::uint32_t kHeartbeat = 1u << 2;         ///< heartbeat or TPDO timeout, NMT state lost, unexpected boot
constexpr std::uint32_t kBusOff = 1u << 3;            ///< a bus went bus-off
constexpr std::uint32_t kPerceptionStale = 1u << 4;   ///< object pose or point cloud stale longer than hold_timeout_s
constexpr std::uint32_t kQpFallback = 1u << 5;        ///< the controller fell back (QP infeasible / cap / numerical, non-finite input)
constexpr std::uint32_t kWatchdog = 1u << 6;          ///< a wake-up later than the watchdog threshold
constexpr std::uint32_t kSignal = 1u << 7;            ///< SIGINT / SIGTERM (or a stop request)
constexpr std::uint32_t kStartUp = 1u << 8;           ///< drive start-up failed (boot / SDO / enable timeout, SDO abort)
constexpr std::uint32_t kTaskStart = 1u << 9;         ///< Controller::start refused the measured state
constexpr std::uint32_t kJointLimits = 1u << 10;      ///< a measured joint outside its URDF limits (+ margin) before Ready
constexpr std::uint32_t kBlocked = 1u << 11;          ///< held as blocked longer than FirmwareOptions::blocked_timeout_s
constexpr int kCount = 12;
}  // namespace fw_fault
/// Name of one fw_fault bit.
[[nodiscard]] const char* fwFaultText(std::uint32_t bit);

}  // namespace ramo::firmware
