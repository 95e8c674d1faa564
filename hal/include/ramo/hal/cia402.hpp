#pragma once
/// CiA 402 drive profile in cyclic synchronous position mode (CSP), one driver per joint.
///
/// Per cycle the firmware does, for each bus:
///
///     bus.advanceTo(now_us);
///     while (bus.receive(f) == ReceiveResult::kOk) drive.onFrame(f);   // every drive of the bus
///     const DriveStatus& s = drive.update(cycle, bus.state());         // timeouts, faults
///     ... controller step uses s.position_rad, s.faults ...
///     drive.encode(target_rad, tx);                                    // NMT / SDO / RPDO frames
///     tx.push(canopen::encodeSync());                                  // the bus's SYNC, last
///     for (f : tx) bus.send(f);                                        // kQueueFull: count, do not retry
///
/// (Cia402BusMaster does exactly this for the drives of one bus.) Start-up, after start():
/// NMT reset communication -> wait for the boot-up heartbeat -> one expedited SDO write
/// per exchange (heartbeat producer 0x1017, mode 0x6060 = 8, interpolation period
/// 0x60C2, PDO mapping: RPDO1 = controlword 0x6040 + target position 0x607A, TPDO1 =
/// statusword 0x6041 + position actual 0x6064, TPDO2 = velocity actual 0x606C when
/// configured, transmission type 1) -> NMT start -> enable sequence 0x06 -> 0x07 -> 0x0F,
/// one step per cycle, driven by the statusword the drive reports. Nothing here
/// allocates, throws or blocks.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ramo/hal/can_bus.hpp"
#include "ramo/hal/canopen.hpp"

namespace ramo::hal {

// --- statusword / controlword ------------------------------------------------------------

/// Power state machine states (CiA 402 fig. "state machine").
enum class DriveState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
  kUnknown,  ///< no statusword received yet
};
[[nodiscard]] const char* toString(DriveState s);

namespace statusword {
constexpr std::uint16_t kReadyToSwitchOn = 0x0001;
constexpr std::uint16_t kSwitchedOn = 0x0002;
constexpr std::uint16_t kOperationEnabled = 0x0004;
constexpr std::uint16_t kFault = 0x0008;
constexpr std::uint16_t kVoltageEnabled = 0x0010;
constexpr std::uint16_t kQuickStop = 0x0020;  ///< 0 = quick stop active
constexpr std::uint16_t kSwitchOnDisabled = 0x0040;
constexpr std::uint16_t kWarning = 0x0080;
constexpr std::uint16_t kRemote = 0x0200;
constexpr std::uint16_t kTargetReached = 0x0400;
constexpr std::uint16_t kInternalLimit = 0x0800;
constexpr std::uint16_t kFollowsCommand = 0x1000;  ///< CSP: drive follows the target
constexpr std::uint16_t kFollowingError = 0x2000;  ///< CSP: following error
}  // namespace statusword

namespace controlword {
constexpr std::uint16_t kDisableVoltage = 0x0000;
constexpr std::uint16_t kQuickStop = 0x0002;
constexpr std::uint16_t kShutdown = 0x0006;
constexpr std::uint16_t kSwitchOn = 0x0007;          ///< also "disable operation"
constexpr std::uint16_t kEnableOperation = 0x000F;
constexpr std::uint16_t kFaultReset = 0x0080;        ///< acts on the rising edge of bit 7
}  // namespace controlword

/// The state a statusword reports (masks of CiA 402 table "statusword bits").
[[nodiscard]] DriveState decodeStatusword(std::uint16_t sw);
/// Controlword that moves a drive in `s` one step towards Operation enabled (0x06 from
/// Switch on disabled, 0x07 from Ready to switch on, 0x0F from Switched on / Operation
/// enabled), or towards Switch on disabled when `enable` is false; 0x00 in Fault and the
/// transient states (fault reset is separate: Cia402Drive::faultReset()).
[[nodiscard]] std::uint16_t nextControlword(DriveState s, bool enable);
/// Name of a controlword command ("Shutdown", "Enable operation", "Fault reset", ...).
[[nodiscard]] const char* controlwordText(std::uint16_t cw);

// --- PDO codec (the mapping Cia402Drive configures) --------------------------------------

/// RPDO1 (0x200 + node), 6 bytes: controlword u16, target position i32 (counts).
struct Rpdo1 {
  std::uint16_t controlword = 0;
  std::int32_t target_counts = 0;
};
/// TPDO1 (0x180 + node), 6 bytes: statusword u16, position actual value i32 (counts).
struct Tpdo1 {
  std::uint16_t statusword = 0;
  std::int32_t position_counts = 0;
};
/// TPDO2 (0x280 + node), 4 bytes: velocity actual value i32 (counts/s).
struct Tpdo2 {
  std::int32_t velocity_counts_s = 0;
};
[[nodiscard]] CanFrame encodeRpdo1(std::uint8_t node, const Rpdo1& p);
[[nodiscard]] CanFrame encodeTpdo1(std::uint8_t node, const Tpdo1& p);
[[nodiscard]] CanFrame encodeTpdo2(std::uint8_t node, const Tpdo2& p);
[[nodiscard]] canopen::DecodeResult decodeRpdo1(const CanFrame& f, std::uint8_t node, Rpdo1& p);
[[nodiscard]] canopen::DecodeResult decodeTpdo1(const CanFrame& f, std::uint8_t node, Tpdo1& p);
[[nodiscard]] canopen::DecodeResult decodeTpdo2(const CanFrame& f, std::uint8_t node, Tpdo2& p);

// --- units ------------------------------------------------------------------------------

/// Joint angle <-> drive counts: q = direction * counts / counts_per_rad + offset_rad.
struct JointScale {
  double counts_per_rad = 1.0;  ///< counts per radian of joint motion, > 0
  int direction = 1;            ///< +1 or -1
  double offset_rad = 0.0;      ///< joint angle at counts = 0, rad

  [[nodiscard]] double toRad(std::int32_t counts) const;
  [[nodiscard]] double toRadPerS(std::int32_t counts_s) const;
  /// Rounded to the nearest count and saturated to the int32 range.
  [[nodiscard]] std::int32_t toCounts(double rad) const;
};

// --- the per-joint driver ---------------------------------------------------------------

/// Fault bits of DriveStatus::faults. Latched until faultReset() / start().
namespace drive_fault {
constexpr std::uint32_t kHeartbeatTimeout = 1u << 0;  ///< no heartbeat for heartbeat_timeout_cycles
constexpr std::uint32_t kEmcy = 1u << 1;              ///< EMCY with a non-zero error code
constexpr std::uint32_t kDriveFault = 1u << 2;        ///< statusword: Fault or Fault reaction active
constexpr std::uint32_t kFollowingError = 1u << 3;    ///< statusword bit 13 while Operation enabled
constexpr std::uint32_t kSdoAbort = 1u << 4;          ///< drive aborted a start-up SDO write
constexpr std::uint32_t kSdoTimeout = 1u << 5;        ///< no SDO answer in sdo_timeout_cycles
constexpr std::uint32_t kBootTimeout = 1u << 6;       ///< no boot-up / operational in boot_timeout_cycles
constexpr std::uint32_t kPdoTimeout = 1u << 7;        ///< no TPDO1 for pdo_timeout_cycles while running
constexpr std::uint32_t kBusOff = 1u << 8;            ///< the bus went bus-off
constexpr std::uint32_t kUnexpectedBoot = 1u << 9;    ///< boot-up message while running (drive reset)
constexpr std::uint32_t kNmtStateLost = 1u << 10;     ///< heartbeat not operational while running
constexpr std::uint32_t kEnableTimeout = 1u << 11;    ///< not Operation enabled in enable_timeout_cycles
constexpr std::uint32_t kLeftOperation = 1u << 12;    ///< left Operation enabled without being asked
constexpr int kCount = 13;
}  // namespace drive_fault
/// Name of one fault bit ("heartbeat timeout", ...).
[[nodiscard]] const char* driveFaultText(std::uint32_t bit);

/// One drive's configuration (from bus.yaml; all timeouts in cycles of the bus).
struct DriveConfig {
  std::uint8_t node_id = 1;  ///< 1..127
  JointScale scale;
  std::uint32_t cycle_period_us = 1000;    ///< SYNC / interpolation period (0x60C2), µs
  std::uint16_t heartbeat_producer_ms = 20;  ///< written to 0x1017; 0 = no heartbeat expected
  std::uint32_t heartbeat_timeout_cycles = 50;  ///< fault when no heartbeat for this long (0 = off)
  std::uint32_t sdo_timeout_cycles = 50;        ///< per SDO exchange
  std::uint32_t boot_timeout_cycles = 1000;     ///< boot-up after reset, operational after NMT start
  std::uint32_t pdo_timeout_cycles = 5;         ///< TPDO1 missing while running (0 = off)
  std::uint32_t enable_timeout_cycles = 200;    ///< enable() to Operation enabled
  bool tpdo_velocity = false;                   ///< map velocity actual value on TPDO2
  bool reset_on_start = true;                   ///< NMT reset communication before configuring
};

/// Where the driver is in its start-up.
enum class DrivePhase : std::uint8_t {
  kIdle,          ///< before start(), or after stop()
  kBooting,       ///< NMT reset communication sent, waiting for the boot-up heartbeat
  kConfiguring,   ///< SDO writes, one exchange at a time
  kStarting,      ///< NMT start sent, waiting for operational (heartbeat or first TPDO)
  kRunning,       ///< NMT operational: RPDO1 every cycle, enable sequence when enabled
  kFailed,        ///< start-up failed (see faults, last_sdo_abort); start() again to retry
};
[[nodiscard]] const char* toString(DrivePhase p);

/// What onFrame() did with a frame.
enum class FrameResult : int {
  kAccepted = 0,      ///< this drive's object, decoded
  kNotMine = 1,       ///< another node's or function's frame (ignore; count if nobody takes it)
  kWrongLength = -1,  ///< this drive's COB-ID with the wrong length: rejected, counted
  kWrongKind = -2,    ///< this drive's COB-ID as RTR / FD / extended: rejected, counted
  kUnexpected = -3,   ///< this drive's SDO answer when none is outstanding, or for another object
};
[[nodiscard]] const char* toString(FrameResult r);

struct DriveStatus {
  DrivePhase phase = DrivePhase::kIdle;
  DriveState state = DriveState::kUnknown;  ///< from the last statusword
  std::uint16_t statusword = 0;
  std::uint16_t controlword = 0;            ///< last sent
  canopen::NmtState nmt = canopen::NmtState::kUnknown;  ///< from the last heartbeat
  double position_rad = 0.0;                ///< last actual position, rad
  double velocity_rad_s = 0.0;              ///< last actual velocity (TPDO2), rad/s
  std::int32_t position_counts = 0;
  bool position_valid = false;              ///< a TPDO1 has been received since start()
  bool following_error = false;             ///< statusword bit 13 in the last TPDO1
  bool warning = false;                     ///< statusword bit 7
  std::uint32_t faults = 0;                 ///< drive_fault bits, latched
  canopen::Emcy last_emcy;                  ///< last EMCY received
  std::uint32_t last_sdo_abort = 0;         ///< abort code of the failed SDO write (0 = none)
  std::uint16_t last_sdo_index = 0;         ///< object of the last SDO step
  std::uint8_t last_sdo_subindex = 0;
  std::uint64_t tpdo_count = 0, heartbeat_count = 0, emcy_count = 0;
  std::uint64_t wrong_length = 0, wrong_kind = 0, unexpected = 0;  ///< rejected frames

  [[nodiscard]] bool operational() const { return phase == DrivePhase::kRunning && state == DriveState::kOperationEnabled; }
  [[nodiscard]] bool hasFault(std::uint32_t bit) const { return (faults & bit) != 0; }
};

/// Fixed-capacity list of frames to send this cycle.
struct TxBatch {
  static constexpr std::size_t kCapacity = 32;
  std::array<CanFrame, kCapacity> frames{};
  std::size_t size = 0;
  std::uint64_t overflow = 0;  ///< pushes refused because the batch was full
  bool push(const CanFrame& f) {
    if (size == kCapacity) {
      ++overflow;
      return false;
    }
    frames[size++] = f;
    return true;
  }
  void clear() { size = 0; }
  [[nodiscard]] const CanFrame* begin() const { return frames.data(); }
  [[nodiscard]] const CanFrame* end() const { return frames.data() + size; }
};

/// One start-up SDO write.
struct SdoWrite {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t size = 0;  ///< 1, 2 or 4 bytes
  std::uint32_t value = 0;
};

class Cia402Drive {
 public:
  static constexpr std::size_t kMaxSdoWrites = 40;

  Cia402Drive() : Cia402Drive(DriveConfig{}) {}
  explicit Cia402Drive(const DriveConfig& config);

  /// Begins (or restarts) the start-up sequence; clears the faults.
  void start();
  /// Requests Operation enabled (the enable sequence runs once the node is operational).
  void enable() { want_enable_ = true; quick_stop_ = false; }
  /// Requests Switch on disabled (controlword 0x06 then 0x00 steps down the states).
  void disable() {
    want_enable_ = false;
    quick_stop_ = false;
  }
  /// Quick stop (controlword 0x02) until enable() or disable().
  void quickStop() { quick_stop_ = true; }
  /// Fault reset: clears the latched faults and, when the drive is in Fault, sends the
  /// rising edge of controlword bit 7 (0x00 one cycle, then 0x80).
  void faultReset();
  /// NMT stop, then idle (RPDOs stop).
  void stop();

  /// Decodes a frame of this drive (TPDO1/2, EMCY, heartbeat, SDO answer).
  [[nodiscard]] FrameResult onFrame(const CanFrame& f);
  /// Advances timeouts and the start-up sequence to `cycle` (monotonic, one per SYNC) and
  /// raises faults; `bus` is the state of the drive's bus (kBusOff raises kBusOff).
  const DriveStatus& update(std::uint64_t cycle, BusState bus = BusState::kErrorActive);
  /// Appends this cycle's frames: during start-up the NMT/SDO request, once running the
  /// RPDO1 (controlword + target). Until the drive is Operation enabled the target sent
  /// is the actual position, so enabling never jumps. `target_rad` in rad.
  void encode(double target_rad, TxBatch& out);

  [[nodiscard]] const DriveStatus& status() const { return status_; }
  [[nodiscard]] const DriveConfig& config() const { return config_; }
  /// The start-up SDO writes this configuration produces (in order).
  [[nodiscard]] std::size_t sdoWrites(const SdoWrite*& writes) const {
    writes = sdo_.data();
    return sdo_count_;
  }

 private:
  void raise(std::uint32_t bit) { status_.faults |= bit; }
  void onTpdo1(const Tpdo1& p);
  void enterPhase(DrivePhase p);
  DriveConfig config_;
  DriveStatus status_;
  std::array<SdoWrite, kMaxSdoWrites> sdo_{};
  std::size_t sdo_count_ = 0;
  std::size_t sdo_step_ = 0;
  bool sdo_pending_ = false;    ///< request sent, answer outstanding
  bool sdo_send_ = false;       ///< request to be sent by the next encode()
  bool sdo_done_ = false;       ///< current step confirmed
  bool nmt_send_ = false;
  canopen::NmtCommand nmt_cmd_ = canopen::NmtCommand::kStart;
  bool want_enable_ = false;
  bool quick_stop_ = false;
  int fault_reset_step_ = 0;    ///< 2: send 0x00, 1: send 0x80, 0: none
  bool booted_ = false;         ///< boot-up seen in kBooting after our reset
  bool reset_sent_ = false;     ///< the NMT reset of kBooting went out
  int fault_reset_grace_ = 0;   ///< TPDOs during which Fault is the reset in progress, not a new fault
  bool operational_seen_ = false;
  bool was_enabled_ = false;
  std::uint64_t cycle_ = 0;
  std::uint64_t phase_since_ = 0;
  std::uint64_t sdo_since_ = 0;
  std::uint64_t last_heartbeat_ = 0;
  std::uint64_t last_tpdo_ = 0;
  std::uint64_t enable_since_ = 0;
  bool heartbeat_armed_ = false;
  bool enable_timing_ = false;
};

/// The drives of one bus (up to kMaxDrives) and the bus's SYNC.
class Cia402BusMaster {
 public:
  static constexpr std::size_t kMaxDrives = 8;
  /// Adds a drive (start-up); false when full or the node id is taken.
  bool addDrive(const DriveConfig& config);
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] Cia402Drive& drive(std::size_t i) { return drives_[i]; }
  [[nodiscard]] const Cia402Drive& drive(std::size_t i) const { return drives_[i]; }
  void startAll();
  void enableAll();

  /// Drains `bus` (bounded by `max_frames`) into the drives; counts frames nobody claimed.
  void drain(CanBus& bus, std::size_t max_frames = 256);
  /// Offers one frame to every drive; kNotMine when no drive took it (counted as unknown).
  FrameResult dispatch(const CanFrame& f);
  /// update() of every drive.
  void update(std::uint64_t cycle, BusState bus);
  /// encode() of every drive (targets[i] for drive i, rad), then SYNC when `produce_sync`.
  void encode(const double* targets, std::size_t n, TxBatch& out, bool produce_sync = true);
  /// Sends a batch: counts kQueueFull and other refusals, never retries.
  void send(CanBus& bus, const TxBatch& batch);

  [[nodiscard]] bool allOperational() const;
  [[nodiscard]] std::uint64_t unknownFrames() const { return unknown_; }
  [[nodiscard]] std::uint64_t rejectedFrames() const { return rejected_; }
  [[nodiscard]] std::uint64_t sendFailures() const { return send_failures_; }

 private:
  std::array<Cia402Drive, kMaxDrives> drives_{};
  std::size_t count_ = 0;
  std::uint64_t unknown_ = 0, rejected_ = 0, send_failures_ = 0;
};

}  // namespace ramo::hal
